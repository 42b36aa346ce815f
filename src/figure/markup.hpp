// A small text markup for axis labels: "ω_n" and "P_1" lower the next character, "10^3" raises it;
// braces group ("x_{max}", "10^{−3}"); a backslash escapes the next character ("a\_b").
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace whirl {

struct TextRun {
  std::string text;
  int level = 0;  // −1 subscript, 0 baseline, +1 superscript
};

// Runs in order, adjacent runs of the same level merged; never empty runs.
std::vector<TextRun> parse_markup(std::string_view markup);

// The text without markup ("ω/ω_n" → "ω/ωn"), as a reader or an SVG text search sees it.
std::string markup_plain(std::string_view markup);

// Number of UTF-8 code points.
std::size_t utf8_length(std::string_view s);

}  // namespace whirl
