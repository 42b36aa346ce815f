// The golden cases of tests/golden: an independent implementation's classes,
// multipliers and section points for docs/calibration.md's parameters.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl::golden {

struct Case {
  std::string controller;
  double Omega;
  std::string cls;
  int transient_periods;
  double max_multiplier;  // NaN for struck-stator
};

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

inline std::vector<Case> cases() {
  std::ifstream in(std::string(WHIRL_SOURCE_DIR) + "/tests/golden/cases.csv");
  std::vector<Case> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    rows.push_back({f[0], std::stod(f[1]), f[2], std::stoi(f[3]), f[4].empty() ? NAN : std::stod(f[4])});
  }
  return rows;
}

// The section points of one case, in the reference's time order.
inline std::vector<State> points(const std::string& controller, double Omega) {
  std::ifstream in(std::string(WHIRL_SOURCE_DIR) + "/tests/golden/section-points.csv");
  std::vector<State> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f[0] != controller || std::abs(std::stod(f[1]) - Omega) > 1e-9) continue;
    rows.push_back(State(std::stod(f[5]), std::stod(f[6]), std::stod(f[7]), std::stod(f[8])));
  }
  return rows;
}

inline ControllerGains gains(const std::string& controller) {
  if (controller == "pd") return ControllerGains{};
  return ControllerGains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};
}

// Largest distance between two period-n orbits after the best cyclic alignment (the two implementations
// may start their record at different section times).
inline double cyclic_distance(const std::vector<State>& a, const std::vector<State>& b) {
  if (a.size() != b.size() || a.empty()) return INFINITY;
  double best = INFINITY;
  for (std::size_t shift = 0; shift < a.size(); ++shift) {
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
      worst = std::max(worst, (a[(k + shift) % a.size()] - b[k]).cwiseAbs().maxCoeff());
    best = std::min(best, worst);
  }
  return best;
}

}  // namespace whirl::golden
