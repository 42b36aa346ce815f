// The bound every bracket-halving loop in whirl carries (the onset, the Mathieu chart's P2 limit, the
// arclength events and stability crossings): at most max_halvings halvings, and none once the midpoint is an
// end of the bracket (adjacent doubles), so a tolerance below the doubles' spacing, or 0, ends the loop with
// the narrowest bracket there is instead of hanging it. From any bracket of doubles to adjacent ones takes
// fewer than 2100 halvings; from a unit bracket to 1e-16 about 53.
#pragma once

namespace whirl {

inline constexpr int max_halvings = 200;

// The midpoint of [lo, hi] lies strictly inside it.
inline bool can_halve(double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  return mid != lo && mid != hi;
}

// Another halving of [lo, hi] after `done` of them: the bracket is wider than tol and can still shrink.
inline bool keep_halving(double lo, double hi, double tol, int done) {
  return done < max_halvings && hi - lo > tol && can_halve(lo, hi);
}

}  // namespace whirl
