// The contract between a piecewise-smooth system and the integrators, stated once.
//
// A system has a smooth right-hand side per branch (mode) and guard functions whose zeros are the branch
// switches. The mode is a bit mask over the guards: bit j is set exactly when guard j is on its positive
// side, so crossing guard j flips bit j (model/mode_bits.hpp names these operations). A terminal guard ends the
// trajectory when crossed (the rotor on the pole face). Steppers need only the right-hand side (OdeSystem); the hybrid
// integrator, the variational extension and the analyses need the whole contract (HybridSystem).
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>

#include "model/mode_bits.hpp"

namespace whirl {

// What a Runge–Kutta stepper integrates: y' = f(t, y) on a branch `mode` held fixed through the step.
template <class S>
concept OdeSystem = requires(const S& system, double t, const typename S::Vector& y, typename S::Mode mode) {
  typename S::Vector;
  typename S::Mode;
  { system.derivative(t, y, mode) } -> std::convertible_to<typename S::Vector>;
};

template <class S>
concept HybridSystem = OdeSystem<S> && requires(const S& system, double t, const typename S::Vector& y,
                                                typename S::Guards& g, const typename S::Guards& g0, int guard) {
  requires std::unsigned_integral<typename S::Mode>;  // one bit per guard
  { S::dim } -> std::convertible_to<int>;
  { S::guard_count } -> std::convertible_to<int>;
  typename S::Guards;                                          // an array of guard_count values
  system.guards(t, y, g);                                      // g_j(t, y) for every guard
  { system.mode_at(t, y) } -> std::same_as<typename S::Mode>;  // the branch the state itself selects
  { S::is_terminal(guard) } -> std::same_as<bool>;             // crossing it ends the trajectory
  // Whether a step from y0 to (y, over h) that crossed no guard at its ends may have grazed one inside.
  { S::may_graze(g0, g0, y, y, t) } -> std::same_as<bool>;
};

// A hybrid system with the Jacobian ∂f/∂y of each branch, for the variational equations.
template <class S>
concept DifferentiableHybridSystem = HybridSystem<S> &&
    requires(const S& system, double t, const typename S::Vector& y, typename S::Mode mode) {
  system.jacobian(t, y, mode);
};

// The time itself, for systems whose stage times are plain doubles (a system with richer stage times
// provides its own tau_of).
inline double tau_of(double t) { return t; }

// The time t in the form the system evaluates fastest: a plain double, or — for a system with its own
// time_at, the forced rotor — a time that carries what would otherwise be recomputed at every stage (its
// forcing phase).
template <class System>
auto time_at(const System& system, double t) {
  if constexpr (requires { system.time_at(t); })
    return system.time_at(t);
  else
    return t;
}

// The times t0 + c_i h of a step's stages (nodes c_i) from the step's start, in the same form.
template <class System, class Time, std::size_t N>
auto stage_times(const System& system, const Time& start, double h, const std::array<double, N>& nodes) {
  if constexpr (requires { system.stage_times(start, h, nodes); }) {
    return system.stage_times(start, h, nodes);
  } else {
    std::array<double, N> times;
    for (std::size_t i = 0; i < N; ++i) times[i] = start + nodes[i] * h;
    return times;
  }
}

// A system with no guards at all (one smooth branch): the hybrid part of the contract, trivially.
template <class Vector>
struct GuardFree {
  using Mode = std::uint32_t;
  static constexpr int guard_count = 0;
  using Guards = std::array<double, 0>;
  void guards(double, const Vector&, Guards&) const {}
  Mode mode_at(double, const Vector&) const { return 0; }
  static bool is_terminal(int) { return false; }
  static bool may_graze(const Guards&, const Guards&, const Vector&, const Vector&, double) { return false; }
};

}  // namespace whirl
