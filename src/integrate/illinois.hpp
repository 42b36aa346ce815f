// Illinois regula falsi: the root finder both the event locator and the contact statistics run on a step's
// dense output. Secant steps on a bracket, halving the value kept at an end that stays put twice, so that
// the bracket closes from both sides.
#pragma once

namespace whirl {

// The iteration bounds of its callers: an event time on a step, and a turning point of the radius.
inline constexpr int event_root_iterations = 100;
inline constexpr int turning_point_iterations = 60;

// The root of value(θ) in [a, b], where a is before it and b across it (across(value(b)) holds, across(value(a))
// does not; fa, fb are the values there). Stops when b − a ≤ tol, after max_iterations, or when a and b are
// adjacent doubles (no point lies between them: a tol of 0 ends), and returns b: the first point known to be
// across.
template <class Value, class Across>
double illinois_root(double a, double b, double fa, double fb, double tol, int max_iterations, Value value,
                     Across across) {
  int side = 0;
  for (int iteration = 0; iteration < max_iterations && b - a > tol; ++iteration) {
    double m = (fa != fb) ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
    if (!(m > a && m < b)) m = 0.5 * (a + b);
    if (!(m > a && m < b)) break;  // adjacent doubles: the bracket cannot shrink
    const double fm = value(m);
    if (!across(fm)) {
      a = m;
      fa = fm;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = m;
      fb = fm;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return b;
}

}  // namespace whirl
