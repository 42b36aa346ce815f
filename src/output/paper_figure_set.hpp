// The paper figure set (figures.paper_set): figures/paper/ holds, for each of the paper's figures ([[paper.figures]]),
// the journal-column (3.5 in) and journal-page (7.16 in) counterparts of the report's figures that answer it
// (report/paper_figures.hpp), as PDF (fonts embedded) and PNG (≥ 300 dpi), named after the paper's figure:
// fig3a-pd-bifurcation-x.pdf (column), fig3a-pd-bifurcation-x-page.pdf (page). The bifurcation diagrams and the
// regime strip show the study's first zoom window (figures.windows[0], the onset region).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "output/figure_writer.hpp"
#include "pipeline/runs.hpp"
#include "render/renderer3d.hpp"
#include "report/paper_figures.hpp"
#include "study/study.hpp"

namespace whirl {

// The stems of the set's files, in paper-figure order: per paper figure its answering figures (figure_ids, then
// also_ids), with the controller's multipliers after a bifurcation figure and its waterfall after a spectrum,
// lettered a, b, … when there are several ("3a–c" → fig3a-…, fig3b-…). Only ids `drawn` has are kept.
std::vector<PaperSetFile> paper_set_files(const std::vector<PaperFigureAnswer>& answers,
                                          const std::vector<std::string>& drawn);

// Build (output/report_figures.hpp's journal_figures, both journal presets) and write the set into out/figures/paper
// on up to `threads` workers (the bytes never depend on the count); returns what it wrote. Nothing when the study
// does not ask for it. Throws std::runtime_error if a file cannot be written.
std::vector<PaperSetFile> write_paper_figure_set(const Study& study, const StudyResults& results,
                                                 const std::vector<PaperFigureAnswer>& answers,
                                                 const std::filesystem::path& out, Renderer3D& renderer3d, int threads);

}  // namespace whirl
