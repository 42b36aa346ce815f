#include "report/bifurcation_text.hpp"

#include <sstream>

namespace whirl {

std::string bifurcation_type_name(BifurcationType type) {
  switch (type) {
    case BifurcationType::neimark_sacker: return "Neimark–Sacker";
    case BifurcationType::period_doubling: return "period doubling";
    case BifurcationType::fold: return "fold";
  }
  return "fold";
}

std::string bifurcation_direction(const Bifurcation& b) {
  if (b.on_unstable_part) return "stays unstable";
  return b.losing_stability ? "loses stability" : "regains stability";
}

std::string bifurcation_note(const Bifurcation& b) {
  std::ostringstream note;
  note.precision(4);
  note << bifurcation_direction(b);
  if (b.on_unstable_part)
    return note.str() +
           (b.type == BifurcationType::fold ? "; the branch turns back in Ω" : "; a further real multiplier passes −1");
  if (b.type == BifurcationType::neimark_sacker) {
    note << "; rotation number " << b.rotation_number();
    if (const int q = b.strong_resonance)
      note << "; near the 1:" << q << " strong resonance (multiplier ≈ "
           << (q == 2   ? "−1"
               : q == 3 ? "e^{±2πi/3}"
                        : "±i")
           << ")";
  } else if (b.pair_met_on_axis) {
    note << "; a complex pair met on the real axis just before crossing";
  }
  return note.str();
}

}  // namespace whirl
