// Attractors across Ω (docs/numerics.md, "Attractor census"): the censuses of neighbouring speeds matched into
// branches — a stable orbit continues as the orbit of the same period nearest it at the next speed, a
// non-periodic attractor as the cloud whose mean is nearest, an absorbing outcome (struck-stator, …) as
// itself — each with its basin-fraction curve, born and dying at stated speeds; and the operating envelope's
// bands: consecutive speeds with the same verdict.
#pragma once

#include <string>
#include <vector>

#include "analysis/attractor_census.hpp"

namespace whirl {

struct AttractorBranchPoint {
  int speed = 0;      // index into the censuses
  int attractor = 0;  // index into that census's attractors
  BasinInterval basin;
};

struct AttractorBranch {   // filled by analysis/attractor_continuation.cpp
  int id = 0;              // in order of birth (speed, then the attractor's index there)
  ResponseClass response;  // at birth (a branch keeps its class: a period change starts a new branch)
  bool absorbing = false;
  std::vector<AttractorBranchPoint> points;  // consecutive speeds
  double born = 0.0, died = 0.0;             // first and last speed
};

// Branches over censuses at ascending speeds. Greedy by distance: the closest pair of attractors at two
// neighbouring speeds is joined first; periodic orbits only to the same period within branch_tol (∞-norm,
// cyclic shift), clouds only to clouds with means within 2 · branch_tol.
std::vector<AttractorBranch> continue_attractors(const std::vector<SpeedCensus>& censuses,
                                                 const CensusSettings& settings);

struct EnvelopeBand {
  double from = 0.0, to = 0.0;  // census speeds, inclusive
  EnvelopeVerdict verdict = EnvelopeVerdict::safe;
  BasinInterval worst_unsafe;  // the speed of the band whose unsafe fraction is largest (with its interval)
  double worst_unsafe_omega = 0.0;
  int speeds = 0;
};

// Consecutive census speeds with the same verdict.
std::vector<EnvelopeBand> envelope_bands(const std::vector<SpeedCensus>& censuses, const SafetyLimits& limits);

}  // namespace whirl
