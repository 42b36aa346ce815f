// handout.pdf: a design-review handout drawn with Cairo's PDF surface — a title page with the summary
// table and verdicts, then one page per key figure (vector pages, fonts embedded; 3D figures as images).
#pragma once

#include <filesystem>

#include "report/comparison.hpp"
#include "report/report_figures.hpp"
#include "report/study.hpp"

namespace whirl {

// Writes the handout; returns its page count. Throws std::runtime_error if it cannot be written.
int write_handout(const std::filesystem::path& path, const Study& study, const Comparison& comparison,
                  const FigureSet& figures, const std::string& date);

}  // namespace whirl
