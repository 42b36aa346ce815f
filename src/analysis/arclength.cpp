#include "analysis/arclength.hpp"

#include "model/rotor_system.hpp"

namespace whirl {

const char* to_string(ArcStop stop) {
  switch (stop) {
    case ArcStop::reached_end: return "reached-end";
    case ArcStop::step_too_small: return "step-too-small";
    case ArcStop::max_points: return "max-points";
    case ArcStop::multiplier_limit: return "multiplier-limit";
  }
  return "?";
}

RotorArcBranch continue_rotor_branch(const RotorParams& rotor, const ControllerGains& gains, double Omega0,
                                     const State& guess, int n, bool upward, double Omega_min, double Omega_max,
                                     const SolverSettings& solver, const ArclengthSettings& settings) {
  const auto make = [&](double Omega) { return RotorSystem(rotor, gains, Omega); };
  const auto period = [](double Omega) { return forcing_period(Omega); };
  return continue_arclength(make, period, Omega0, guess, n, upward, Omega_min, Omega_max, solver, settings);
}

}  // namespace whirl
