// The study's run-ups and drop ([[runup]], [drop]; docs/interfaces.md) and the checks `whirl runup` and
// `whirl drop` share with the study loader, so that a bad rate or speed is refused with the same words
// wherever it comes from.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace whirl {

// One [[runup]] table: a controller driven from `from` to `to` (from > to: a coast-down) at each rate.
struct RunupSpec {
  std::string controller;
  double from = 0.1, to = 2.0;
  std::vector<double> rates;    // |dΩ/dτ|, each > 0
  int samples_per_period = 16;  // history rows per forcing period
  int branch_speeds = 0;        // steady-state speeds to compare the ramp with (0: none)
};

// The [drop] table.
struct DropSpec {
  std::string controller;     // default: the study's first
  double omega = 0.5;         // spin at the drop
  double tau = 50.0;          // τ_d, after the settled state
  double duration = 400.0;    // τ simulated after the drop
  bool bias_on = false;       // bias = "on": only the control current is cut
  double deceleration = 0.0;  // −dΩ/dτ after the drop
  int samples_per_period = 16;
  // Gravity during the drop (and the settle before it) when it differs from model.W: a study of a vertical
  // shaft (W = 0) drops the same machine laid horizontal. None: model.W.
  std::optional<double> W;
};

// What is wrong with a ramp from `from` to `to` at `rate` under `step_budget`, as the requirement the
// rate (or `to`) must meet — empty when nothing is. `rate_key` / `to_key` name them in the message.
std::optional<std::string> ramp_rate_problem(double from, double to, double rate, std::int64_t step_budget);
std::optional<std::string> ramp_ends_problem(double from, double to);
// A drop needs gravity: the requirement on model.W, empty when W > 0.
std::optional<std::string> drop_gravity_problem(double W);
// Ω must stay > 0 while the rotor coasts after the drop: the requirement on drop.deceleration.
std::optional<std::string> drop_coast_problem(double omega, double deceleration, double duration);

}  // namespace whirl
