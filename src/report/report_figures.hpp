// The report's figures: analysis results into the figure layer's inputs, built, rendered and written as
// docs/interfaces.md names them (figures/<controller>-<kind>[-<Ω>].<ext>, figures/compare-<kind>.<ext>), with the
// series each plots as data/<id>.csv. Also what the HTML page and the handout embed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "figure/figure.hpp"
#include "render/renderer3d.hpp"
#include "report/comparison.hpp"
#include "report/runs.hpp"
#include "study/study.hpp"

namespace whirl {

struct ReportFigure {            // filled by report/report_figures.cpp
  std::string id;                // file stem: "pd-bifurcation-x", "tvs-orbit-0.55", "compare-regimes"
  std::string section;           // a controller name, or "compare"
  std::optional<double> omega;   // the detail speed, if any
  std::string caption;           // what is plotted, at which parameters
  std::string svg;               // inline markup for the page (2D figures)
  std::string png;               // PNG bytes (3D figures; also 2D when PNG is a requested format)
  std::string csv;               // the plotted series
  std::optional<Figure> figure;  // the 2D description (for the handout's vector pages)
  bool handout = false;          // a key figure: a candidate for the handout
  std::string number;            // "R1", "R2", …: in page order, never to be confused with the paper's
};

struct MissingFigure {
  std::string file;    // e.g. "pd-cascade.png"
  std::string reason;  // why it could not be drawn (no OSMesa context, …)
};

struct FigureSet {
  std::vector<ReportFigure> figures;  // report order
  std::vector<MissingFigure> missing;
  std::vector<std::string> notes;  // e.g. "PD at Ω = 0.55 struck the stator: no steady orbit to draw"
};

// Every section point of one sweep (data/<controller>-sweep-<dir>.csv); `whirl sweep --format csv` prints
// the same rows, so the two never disagree. Ω and the points with 10 significant digits.
std::string sweep_table_csv(const ChainResult& chain, bool header = true);

// The stability pass's continued branches (data/<controller>-branch.csv): one row per arc point, in arc
// order — branch (0 the period-1 branch, 1, 2, … the period-2 branches off its period doublings), period,
// omega, x, y (the section point), max_multiplier (largest |Floquet multiplier| of the period-n map),
// stable (1 or 0). 10 significant digits.
std::string branch_table_csv(const StabilityPass& pass);

// Number the figures "R1", "R2", … in the order the page shows them: the comparison first, then the maps,
// then each controller's sweep figures and its detail speeds in study order.
void number_figures(FigureSet& set, const Study& study);

// Build and render every figure the study asks for; writes figure files into out/figures and CSVs into
// out/data (both created). Throws std::runtime_error if a file cannot be written.
FigureSet make_figures(const Study& study, const StudyResults& results, const std::filesystem::path& out,
                       Renderer3D& renderer3d);

}  // namespace whirl
