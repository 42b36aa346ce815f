// summary.md: the report's digest for a CI step summary or a pull request comment — the overall status,
// the ranked findings (when summary.json has them), every check against the paper's claims with its
// numbers, and the onsets — as Markdown tables, in well under 60 lines. Built from the summary.json
// object alone, so it says exactly what the machine-readable summary says.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

namespace whirl {

std::string summary_markdown(const nlohmann::json& summary);

// Text safe inside a Markdown table cell: pipes escaped, line breaks folded to spaces.
std::string markdown_cell(const std::string& text);

}  // namespace whirl
