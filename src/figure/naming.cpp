#include "figure/naming.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace whirl {

std::string_view kind_name(FigureKind kind) {
  switch (kind) {
    case FigureKind::bifurcation_x: return "bifurcation-x";
    case FigureKind::bifurcation_y: return "bifurcation-y";
    case FigureKind::orbit: return "orbit";
    case FigureKind::spectrum: return "spectrum";
    case FigureKind::full_spectrum: return "full-spectrum";
    case FigureKind::poincare: return "poincare";
    case FigureKind::cascade: return "cascade";
    case FigureKind::contact: return "contact";
    case FigureKind::mathieu: return "mathieu";
    case FigureKind::multipliers: return "multipliers";
    case FigureKind::regimes: return "regimes";
    case FigureKind::orbit_3d: return "orbit-3d";
  }
  return "figure";
}

std::string format_omega(double omega) {
  char buf[64];
  for (int decimals = 0; decimals <= 12; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, omega);
    if (std::fabs(std::strtod(buf, nullptr) - omega) <= 1e-9 * std::max(1.0, std::fabs(omega))) break;
  }
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

std::string figure_filename(std::string_view controller, FigureKind kind, std::optional<double> omega,
                            std::string_view ext) {
  std::string name(controller);
  name += '-';
  name += kind_name(kind);
  if (omega) {
    name += '-';
    name += format_omega(*omega);
  }
  name += '.';
  name += ext;
  return name;
}

std::string compare_filename(std::string_view kind, std::string_view ext) {
  return "compare-" + std::string(kind) + "." + std::string(ext);
}

std::string compare_filename(FigureKind kind, std::string_view ext) { return compare_filename(kind_name(kind), ext); }

}  // namespace whirl
