// Figure file names as DESIGN §4 fixes them: <controller>-<kind>[-<Ω>].<ext> and compare-<kind>.<ext>.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace whirl {

enum class FigureKind {
  bifurcation_x, bifurcation_y, orbit, spectrum, full_spectrum, poincare, cascade, contact, mathieu,
  multipliers,
  regimes,   // regime strip (a comparison figure: compare-regimes)
  orbit_3d,  // the whirl orbit unrolled along τ (3D)
};

std::string_view kind_name(FigureKind kind);  // "bifurcation-x", "full-spectrum", "orbit-3d", …

// Ω in its shortest exact decimal form, no trailing zeros: 0.55 → "0.55", 0.475 → "0.475", 1.0 → "1";
// values within 1e-9 of a shorter decimal take it (0.30000000000000004 → "0.3").
std::string format_omega(double omega);

// "pd-orbit-0.55.svg", "tvs-cascade.png"; ext without the dot.
std::string figure_filename(std::string_view controller, FigureKind kind, std::optional<double> omega,
                            std::string_view ext);
std::string compare_filename(std::string_view kind, std::string_view ext);
std::string compare_filename(FigureKind kind, std::string_view ext);

}  // namespace whirl
