// The struck-rotor case: where a detail speed has no steady orbit because the rotor reaches the pole face,
// show how it gets there — the orbit from the initial state up to the strike, with the auxiliary-bearing
// clearance and the pole face, and the radius r(τ) against the clearance and the strike test 0.98.
#pragma once

#include <string>
#include <vector>

#include "figure/figure.hpp"

namespace whirl {

struct StrikeInput {
  ControllerLook controller;
  double omega = 0.0;
  double clearance = 0.5;
  double pole_face = 1.0;         // the magnet pole face |r| = 1
  double strike_level = 0.98;     // the strike test: |x| or |y| reaches this
  double strike_tau = 0.0;        // τ at which the run met the strike test
  std::vector<double> tau, x, y;  // the trajectory from the initial state up to the strike
  std::string title;              // empty: default; "-": none
};

// y against x from the initial state to the strike; the last point marked.
Figure strike_orbit_figure(const StrikeInput& in, Preset preset = Preset::screen);
// r(τ) and max(|x|, |y|)(τ) against τ, the clearance and the strike level dashed, the strike time marked.
Figure strike_radius_figure(const StrikeInput& in, Preset preset = Preset::screen);

}  // namespace whirl
