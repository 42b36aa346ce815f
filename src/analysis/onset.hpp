// Where the response stops being synchronous (docs/numerics.md): the onset of bifurcation on the sweep grid,
// refined by bisection; and the regime intervals (Ω ranges of one class) the report tabulates.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "analysis/sweep.hpp"

namespace whirl {

struct Onset {                    // filled by analysis/onset.cpp
  bool found = false;             // false: synchronous over the whole grid
  double last_synchronous = 0.0;  // highest grid speed of the low-Ω synchronous range
  double first_grid = 0.0;        // the grid speed just above it: the first non-synchronous one
  double refined = 0.0;           // the bisected onset (= first_grid when the grid starts unsynchronous)
  ResponseClass after;            // the class found at first_grid
  int bisection_steps = 0;
};

// First non-synchronous speed scanning up from the lowest Ω of a chain.
Onset onset_on_grid(const ChainResult& chain);

// Bisect [synchronous_omega, unsynchronous_omega] until narrower than tol; `synchronous(Ω)` decides each
// midpoint. Returns the lower end of the final bracket's upper half: the first speed seen unsynchronous.
double bisect_onset(double synchronous_omega, double unsynchronous_omega, double tol,
                    const std::function<bool(double)>& synchronous, int* steps = nullptr);

// Grid onset, then bisection with the real model: each midpoint starts from the attractor on the side the
// chain came from (the synchronous orbit for an up sweep, the upper speed's attractor for a down sweep).
Onset find_onset(const RotorParams& rotor, const ChainResult& chain, const SweepSettings& settings, double tol);

struct RegimeInterval {
  double from = 0.0, to = 0.0;  // first and last grid speeds of the run
  ResponseClass response;
};
std::vector<RegimeInterval> regime_intervals(const ChainResult& chain);

}  // namespace whirl
