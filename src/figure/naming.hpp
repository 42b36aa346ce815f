// Figure file names (docs/interfaces.md): <controller>-<kind>[-<Ω>].<ext> and compare-<kind>.<ext>. Every
// figure id, file and HTML anchor is built here, so that one check (figure_name_collision) covers them all.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "figure/figure_kinds.hpp"  // FigureKind, FigureSection

namespace whirl {

// Every kind, in the order of figure/figure_kinds.hpp's table.
std::vector<FigureKind> all_figure_kinds();

std::string_view kind_name(FigureKind kind);  // "bifurcation-x", "full-spectrum", "orbit-3d", …
// The kind kind_name gives this name, if any.
std::optional<FigureKind> figure_kind_named(std::string_view name);

// A speed Ω in figure names, labels and anchors: decimal_text (base/number_text.hpp), the shortest plain
// decimal, so 0.55 → "0.55", 1.0 → "1", 0.30000000000000004 → "0.3". Other numbers use decimal_text.
std::string format_omega(double omega);

// A figure's id: "pd-orbit-0.55", "tvs-cascade", "compare-regimes". It names the HTML anchor and every file of
// the figure: figures/<id>.<ext> in each format, data/<id>.csv.
std::string figure_stem(std::string_view controller, FigureKind kind, std::optional<double> omega = std::nullopt);
std::string compare_stem(FigureKind kind);
// A two-parameter map's id, "tvs-map-P2": param is the mapped key's field (MapParameter::field).
std::string map_stem(std::string_view controller, std::string_view param);
// The sweep table data/<controller>-sweep-<direction>.csv without the extension.
std::string sweep_table_stem(std::string_view controller, std::string_view direction);
// The continued branches of the stability pass, data/<controller>-branch.csv, without the extension.
std::string branch_table_stem(std::string_view controller);

// Two controller names whose figure or data names coincide: "pd" with full-spectrum and "pd-full" with
// spectrum both give "pd-full-spectrum-<Ω>". The comparison prefix "compare" and the sweep tables
// (<controller>-sweep-up/down) count as names too.
struct NameCollision {
  std::string first, second;  // controller names in the given order ("compare" for comparison figures)
  std::string stem;           // the name both produce, e.g. "pd-full-spectrum"
};
// The first collision among these controller names, or nullopt when every name is unambiguous.
std::optional<NameCollision> figure_name_collision(const std::vector<std::string>& controllers);

}  // namespace whirl
