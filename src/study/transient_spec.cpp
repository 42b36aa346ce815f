#include "study/transient_spec.hpp"

#include <cmath>

#include "analysis/runup.hpp"
#include "base/number_text.hpp"

namespace whirl {

namespace {

// A count for a message: digit groups while it is an integer a long long holds, else the number itself.
std::string count_text(double value) {
  return value < 1e15 ? digit_groups(static_cast<long long>(std::ceil(value))) : round_trip_text(value);
}

}  // namespace

std::optional<std::string> ramp_rate_problem(double from, double to, double rate, std::int64_t step_budget) {
  if (!(rate > 0.0)) return std::string("> 0 (a ramp needs a rate; the steady state at one speed is `whirl orbit`)");
  const double steps = ramp_periods(from, to, rate) * ramp_steps_per_period;
  if (steps > static_cast<double>(step_budget))
    return "large enough that the ramp fits simulation.step_budget = " + count_text(static_cast<double>(step_budget)) +
           " steps (" + count_text(ramp_periods(from, to, rate)) + " forcing periods × " +
           round_trip_text(ramp_steps_per_period) + " steps each ≈ " + count_text(steps) +
           " steps; raise the rate or simulation.step_budget)";
  return std::nullopt;
}

std::optional<std::string> ramp_ends_problem(double from, double to) {
  if (from == to) return "different from the start speed " + round_trip_text(from) + " (a ramp must change the speed)";
  return std::nullopt;
}

std::optional<std::string> drop_gravity_problem(double W) {
  if (!(W > 0.0)) return std::string("> 0 for a drop (the rotor falls onto the auxiliary bearing under gravity W)");
  return std::nullopt;
}

std::optional<std::string> drop_coast_problem(double omega, double deceleration, double duration) {
  if (!(omega - deceleration * duration > 0.0))
    return "< drop.omega / drop.duration = " + round_trip_text(omega / duration) +
           " (the spin must stay > 0 while the rotor coasts)";
  return std::nullopt;
}

}  // namespace whirl
