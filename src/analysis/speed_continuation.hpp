// Continuation where the attractor is periodic: along a sweep chain, the orbit at the next speed is
// predicted from the last two confirmed orbits (secant), corrected by Newton shooting, and accepted without
// a transient when it converges, is stable, and the previous attractor lies in its basin (the recorded
// approach obeys the orbit's own linearised map, the check classify uses). A confirmed period-n orbit then
// needs no recorded periods either: its section points are the orbit's. When any test fails the speed is
// simulated as before, so the classes a sweep reports do not depend on this shortcut.
#pragma once

#include <optional>
#include <vector>

#include "analysis/sweep.hpp"

namespace whirl {

// Predict the section point of the continued orbit at Ω: the secant through the last two anchors when they
// share a period, else the last anchor's point. `anchors` holds at most two, newest last, non-empty.
State predict_orbit_point(const std::vector<PeriodicAnchor>& anchors, double Omega);

// The continuation in its two parts, so that a sweep can confirm one speed while it already shoots the
// next (analysis/sweep.cpp): the Newton correction of the prediction, which alone fixes the orbit the next
// speed is predicted from; and the confirmation (basin check and the orbit's own cycle) that decides
// whether the speed is accepted. continue_periodic_speed() is shoot_continued_orbit() then
// confirm_continued_orbit().
struct ContinuedShot {
  bool usable = false;     // converged, stable, and at a section phase the chain can restart from
  PeriodicOrbit orbit;     // shot with its minimal period
  IntegrationStats spent;  // the shooting's integration
};
ContinuedShot shoot_continued_orbit(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                    const std::vector<PeriodicAnchor>& anchors, const SweepSettings& settings);

// The anchor the speed hands on if its shot is confirmed.
PeriodicAnchor anchor_of(double Omega, const ContinuedShot& shot);

// `spent` holds the shot's integration on entry; what the confirmation spends is added to it.
std::optional<SpeedResult> confirm_continued_orbit(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                                   const State& previous, double previous_Omega,
                                                   const ContinuedShot& shot, const SweepSettings& settings,
                                                   IntegrationStats& spent);

// Try to settle speed Ω of a chain from its anchors. `previous` is the state the simulation would start
// from (the last attractor's section point, at τ = 0). Returns the speed when accepted, else nothing; the
// integration spent either way is added to `spent`.
std::optional<SpeedResult> continue_periodic_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                                   const State& previous, const std::vector<PeriodicAnchor>& anchors,
                                                   const SweepSettings& settings, IntegrationStats& spent);

}  // namespace whirl
