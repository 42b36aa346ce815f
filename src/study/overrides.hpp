// `--set KEY=VALUE` overrides of a study: parsed as TOML values and put into the parsed file before the
// schema reads it, so that a bad overridden value is reported like a bad value in the file, at "--set …".
#pragma once

#include <toml++/toml.h>

#include <string>

namespace whirl {

// Put one `dotted.key=VALUE` into `root`, creating tables as needed. VALUE is a TOML value; a bare word
// (no TOML punctuation) is taken as a string. Throws StudyError naming the override.
void apply_override(toml::table& root, const std::string& text);

}  // namespace whirl
