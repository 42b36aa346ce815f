// Drop onto the auxiliary bearing (docs/numerics.md, "Run-up, coast-down and drop"): the rotor settled on its
// attractor at Ω under gravity W, then at τ_d the control current is cut (and the bias too with bias off), and
// it falls onto the auxiliary bearing while spinning at Ω, constant or coasting down at a stated rate. The
// outcome: first impact (speed and force), the largest contact force, the bounces before sustained contact,
// and the settled motion — whirl direction from the orbit's angular momentum x·y' − y·x', whirl frequency
// from the full spectrum of x + i·y, and its state (bouncing, rolling, full backward or forward whirl).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "analysis/sweep.hpp"
#include "analysis/transient_record.hpp"
#include "model/params.hpp"
#include "model/ramp_system.hpp"

namespace whirl {

struct DropSettings {
  SweepSettings sweep;                      // the settle at Ω before the drop, and the solver
  double Omega = 0.5;                       // spin at the drop
  double tau_drop = 0.0;                    // τ_d after the settled state (≥ 0)
  double duration = 400.0;                  // τ simulated after the drop (> 0)
  MagnetSupply supply = MagnetSupply::off;  // after the drop: bias_only (drop.bias = "on") or off
  double deceleration = 0.0;                // −dΩ/dτ after the drop (≥ 0); Ω stays > 0 over the duration
  int samples_per_period = 16;              // history rows per forcing period at Ω
  double settle_fraction = 0.25;            // the settled motion is judged over this last part of the drop
  bool keep_history = true;
};

struct DropOutcome {
  double Omega = 0.0, tau_drop = 0.0, duration = 0.0, deceleration = 0.0;
  std::string supply;  // "bias-only" or "off"
  Outcome outcome = Outcome::running;
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double first_impact_tau = nan;    // the first contact onset after τ_d
  double first_impact_speed = nan;  // radial speed r' there
  double first_impact_force = nan;  // the largest normal force of that first contact
  double max_contact_force = 0.0, max_contact_force_tau = nan;
  int bounces = 0;                     // contact intervals that ended before sustained contact (or all, if none)
  double sustained_contact_tau = nan;  // onset of the contact the rotor kept to the end (NaN: it never did)
  double end_tau = nan;                // where the run ended: τ_d + duration, or the strike
  // The settled window is the last settle_fraction of [τ_d, end_tau]: after a strike, the motion before it.
  double contact_fraction = 0.0;  // over the settled window
  double angular_momentum = 0.0;  // mean x·y' − y·x' over the settled window (> 0 forward)
  std::string whirl_direction;    // "forward", "backward" or "none"
  double whirl_frequency = nan;   // the strongest line of the full spectrum of x + i·y (signed: < 0 backward)
  double mean_whirl_rate = nan;   // mean dψ/dτ over the window (the same, from the unwrapped angle)
  double window_turns = 0.0;      // full turns of the angle ψ over the window (signed)
  // "bouncing", "rolling" (sustained contact without a full turn), "full backward whirl", "full forward whirl",
  // "struck-stator", "diverged" or "unresolved"
  std::string settled_state;
  double max_radius = 0.0;
  std::vector<ContactInterval> contacts;  // every contact after the drop, in time order
  ResponseClass start_class;              // the attractor at Ω before the drop
  std::vector<HistorySample> history;
  IntegrationStats stats;
  double seconds = 0.0;
};

DropOutcome run_drop(const RotorParams& rotor, const ControllerGains& gains, const DropSettings& settings);

}  // namespace whirl
