// The report's figures: analysis results into the figure layer's inputs, built, rendered and written as
// docs/interfaces.md names them (figures/<controller>-<kind>[-<Ω>].<ext>, figures/compare-<kind>.<ext>), with the
// series each plots as data/<id>.csv. Also what the HTML page and the handout embed.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include <filesystem>

#include "output/figure_writer.hpp"
#include "pipeline/runs.hpp"
#include "render/renderer3d.hpp"
#include "report/comparison.hpp"
#include "study/study.hpp"

namespace whirl {

struct MachineReport;

// The stages of make_figures, in the page's order; each builder of a figure kind runs at one of them.
enum class FigureStage {
  sweep,          // per controller, before its detail speeds: the figures of its sweep
  detail,         // per controller and detail result: one speed's orbit, spectra, Poincaré map
  detail_speed,   // per controller and [detail] speed, after its detail results (the basin slices)
  after_details,  // per controller, after its detail speeds (cascade, waterfall, 3D orbit)
  comparison,     // once: every controller in one figure
  machine,        // once, with the machine report (output/machine.hpp)
  transients,     // once: the run-ups and the drop
};

struct FigureInputs;  // what a builder draws from (output/report_figures.cpp)
struct FigureBuilder {
  FigureKind kind;  // the kind it draws; figures.include decides whether it runs
  FigureStage stage;
  void (*add)(const FigureInputs& in, FigureWriter& writer, FigureSet& set);
};
// Every builder make_figures runs, in its order. A kind may have more than one (bifurcation-x and multipliers also
// draw the comparison's figure); every kind of figure/figure_kinds.hpp's table has at least one.
std::span<const FigureBuilder> figure_builders();

// Build and render every figure the study asks for, rendering on up to `threads` workers (the files are the
// same for any count); writes figure files into out/figures and CSVs into out/data (both created). Throws
// std::runtime_error if a file cannot be written.
// With `machine` (output/machine.hpp) the sensitivity, loads and coil-current figures are added too.
FigureSet make_figures(const Study& study, const StudyResults& results, const std::filesystem::path& out,
                       Renderer3D& renderer3d, int threads = 1, const MachineReport* machine = nullptr);

// A controller's own zoom window: the narrowest of the study's figures.windows that holds its onset (each controller's
// onset region gets its window: PD's 0.425 and TVS's 0.728 need not share one); none when no window holds it.
std::optional<Extent> onset_window(const std::vector<std::array<double, 2>>& windows, std::optional<double> onset);

// The figures the paper figure set draws (output/paper_figure_set.hpp), described by the same builders at a journal
// preset and not rendered: each controller's bifurcation diagrams zoomed to its onset window (onset_window, else
// `zoom`; one panel), its multipliers, detail figures (2D) and waterfall, and the regime strip over `zoom`. Ids as
// make_figures gives them.
FigureSet journal_figures(const Study& study, const StudyResults& results, const std::filesystem::path& out,
                          Renderer3D& renderer3d, Preset preset, Extent zoom);

}  // namespace whirl
