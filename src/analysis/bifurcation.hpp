// A located bifurcation as typed facts: what crossed the unit circle, where, in which direction, and how
// well it was located. Filled by analysis/stability.hpp (multiplier crossings along a branch) and
// analysis/arclength.hpp (folds and period doublings along an arc); put into words by
// report/bifurcation_text.hpp.
#pragma once

#include <complex>
#include <numbers>

namespace whirl {

enum class BifurcationType { period_doubling, neimark_sacker, fold };

// "period-doubling" | "neimark-sacker" | "fold": the machine-readable name (summary.json, data/).
constexpr const char* to_string(BifurcationType type) {
  switch (type) {
    case BifurcationType::period_doubling: return "period-doubling";
    case BifurcationType::neimark_sacker: return "neimark-sacker";
    case BifurcationType::fold: return "fold";
  }
  return "fold";
}

struct Bifurcation {   // filled by analysis/stability.cpp
  double Omega = 0.0;  // the crossing (the bifurcation parameter, whatever it is)
  BifurcationType type = BifurcationType::fold;
  std::complex<double> multiplier;  // the crossing multiplier at Omega (Im ≥ 0 of a pair)
  double angle = 0.0;               // arg of the crossing multiplier: for NS the rotation per period
  bool losing_stability = true;     // walking the branch in its order, the orbit loses (not regains) stability
  int strong_resonance = 0;         // NS: q when the multiplier is near a q-th root of unity (q ≤ 4), else 0
  bool pair_met_on_axis = false;    // real crossing whose stable-side multiplier was still a complex pair
  bool on_unstable_part = false;    // a fold or period doubling where the orbit is already unstable (|μ|max
                                    // stays > 1 through it): no change of stability
  double bracket = 0.0;             // width of the final bisection bracket
  int bisection_steps = 0;
  double rotation_number() const { return angle / (2.0 * std::numbers::pi); }
};

}  // namespace whirl
