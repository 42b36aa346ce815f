// Every figure kind of the report, declared once. One row of WHIRL_FIGURE_KINDS gives a kind its enumerator, its
// name (in file names and in a study's figures.include), the kind a study names to get it, the page sections it is
// filed in and whether it is a 2D figure or a 3D scene. From the table come the FigureKind enum, kind_name and
// figure_kind_named (figure/naming.hpp), the kinds a study may ask for (requestable_figure_kinds) and the checks that
// every kind has a builder (output/report_figures.cpp), a caption and a sample figure (FigureKinds.* in
// tests/output/report_figures_test.cpp and tests/figure/figure_kinds_test.cpp). docs/architecture.md, "Adding a
// figure kind", says what else a new kind needs.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace whirl {

// The sections of the report's page a figure is filed in: a controller's own, or one the controllers share.
enum class FigureSection { controller, compare, maps, transients };
// "compare", "maps", "transients": the shared sections' names ("compare" is also the prefix of the comparison's figure
// ids, and no controller may take it); "controller" for a controller's own section, which the controller names.
constexpr std::string_view section_name(FigureSection section) {
  switch (section) {
    case FigureSection::controller: return "controller";
    case FigureSection::compare: return "compare";
    case FigureSection::maps: return "maps";
    case FigureSection::transients: return "transients";
  }
  return "controller";
}

// The sections a kind's figures go to, as bits (1 << FigureSection).
inline constexpr unsigned in_controller = 1u << static_cast<int>(FigureSection::controller);
inline constexpr unsigned in_compare = 1u << static_cast<int>(FigureSection::compare);
inline constexpr unsigned in_transients = 1u << static_cast<int>(FigureSection::transients);

// How a kind is drawn: a 2D Figure (PNG, SVG, PDF) or a 3D Scene3D (an OSMesa raster, PNG only).
enum class FigureDrawing { plot, scene };

// X(enumerator, name, requested_by, sections, drawing), in the report's order: requested_by is the kind a study's
// figures.include names to get this one (itself, or the kind it comes with: the 3D orbit and the strike's r(τ) come
// with the orbit). Names are lowercase words joined by '-', none ending in a number (figure_name_collision relies on
// it).
#define WHIRL_FIGURE_KINDS(X)                                                                             \
  X(bifurcation_x, "bifurcation-x", bifurcation_x, in_controller | in_compare, plot)                      \
  X(bifurcation_y, "bifurcation-y", bifurcation_y, in_controller, plot)                                   \
  X(orbit, "orbit", orbit, in_controller, plot)                                                           \
  X(orbit_3d, "orbit-3d", orbit, in_controller, scene) /* the orbit unrolled along τ */                  \
  X(radius, "radius", orbit, in_controller, plot)      /* r(τ) up to a strike */                         \
  X(spectrum, "spectrum", spectrum, in_controller, plot)                                                  \
  X(full_spectrum, "full-spectrum", full_spectrum, in_controller, plot)                                   \
  X(poincare, "poincare", poincare, in_controller, plot)                                                  \
  X(cascade, "cascade", cascade, in_controller, scene)                                                    \
  X(waterfall, "waterfall", waterfall, in_controller, plot) /* the cascade as a colour map */             \
  X(contact, "contact", contact, in_compare, plot)                                                        \
  X(mathieu, "mathieu", mathieu, in_controller, plot)                                                     \
  X(multipliers, "multipliers", multipliers, in_controller | in_compare, plot)                            \
  X(regimes, "regimes", regimes, in_compare, plot)                                                        \
  X(basins, "basins", basins, in_controller, plot)                /* needs [attractors] */                \
  X(basin_slice, "basin-slice", basin_slice, in_controller, plot) /* needs [attractors] */                \
  X(sensitivity, "sensitivity", sensitivity, in_compare, plot)    /* ISO 14839-3 */                       \
  X(loads, "loads", loads, in_compare, plot)                                                              \
  X(currents, "currents", currents, in_controller, plot)                                                  \
  X(runup, "runup", runup, in_transients, plot)                                     /* needs [[runup]] */ \
  X(runup_spectrogram, "runup-spectrogram", runup_spectrogram, in_transients, plot) /* ditto */           \
  X(drop_orbit, "drop-orbit", drop_orbit, in_transients, plot)                      /* needs [drop] */    \
  X(drop_time, "drop-time", drop_time, in_transients, plot)                         /* needs [drop] */

enum class FigureKind {
#define WHIRL_FIGURE_KIND_ENUMERATOR(kind, name, requested_by, sections, drawing) kind,
  WHIRL_FIGURE_KINDS(WHIRL_FIGURE_KIND_ENUMERATOR)
#undef WHIRL_FIGURE_KIND_ENUMERATOR
};

struct FigureKindInfo {
  FigureKind kind;
  std::string_view name;    // "bifurcation-x", "full-spectrum", "orbit-3d", …
  FigureKind requested_by;  // the kind figures.include names to draw it
  unsigned sections;        // in_controller | in_compare | in_transients
  FigureDrawing drawing;

  constexpr bool requestable() const { return requested_by == kind; }
  constexpr bool filed_in(FigureSection section) const { return (sections & (1u << static_cast<int>(section))) != 0; }
};

inline constexpr std::array figure_kind_table{
#define WHIRL_FIGURE_KIND_ROW(kind, name, requested_by, sections, drawing) \
  FigureKindInfo{FigureKind::kind, name, FigureKind::requested_by, sections, FigureDrawing::drawing},
    WHIRL_FIGURE_KINDS(WHIRL_FIGURE_KIND_ROW)
#undef WHIRL_FIGURE_KIND_ROW
};

inline constexpr std::size_t figure_kind_count = figure_kind_table.size();

// The row of a kind (the table is in enumerator order).
constexpr const FigureKindInfo& figure_kind_info(FigureKind kind) {
  return figure_kind_table[static_cast<std::size_t>(kind)];
}

// The kinds a study may ask for in figures.include (those that are their own requested_by), in the table's order.
inline constexpr auto requestable_figure_kinds = [] {
  constexpr std::size_t n = [] {
    std::size_t count = 0;
    for (const FigureKindInfo& row : figure_kind_table) count += row.requestable() ? 1 : 0;
    return count;
  }();
  std::array<FigureKind, n> kinds{};
  std::size_t i = 0;
  for (const FigureKindInfo& row : figure_kind_table)
    if (row.requestable()) kinds[i++] = row.kind;
  return kinds;
}();

// What the table must hold for the lookups above and for the study's figures.include to work.
constexpr bool figure_kind_table_is_consistent() {
  for (std::size_t i = 0; i < figure_kind_count; ++i) {
    const FigureKindInfo& row = figure_kind_table[i];
    if (static_cast<std::size_t>(row.kind) != i || row.name.empty() || row.sections == 0) return false;
    if (!figure_kind_info(row.requested_by).requestable()) return false;  // a companion of a companion
    for (std::size_t j = 0; j < i; ++j)
      if (figure_kind_table[j].name == row.name) return false;
  }
  return true;
}
static_assert(figure_kind_table_is_consistent(), "WHIRL_FIGURE_KINDS: distinct names, a section, a requestable kind");

}  // namespace whirl
