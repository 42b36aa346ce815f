// Located bifurcations in words, made in one place from the typed facts (analysis/stability.hpp): the name a
// reader sees, the direction clause and the note that summary.json, the page and the comparison carry.
#pragma once

#include <string>

#include "analysis/stability.hpp"

namespace whirl {

// "Neimark–Sacker", "period doubling", "fold": a BifurcationType for people.
std::string bifurcation_type_name(BifurcationType type);

// "loses stability" / "regains stability"; "stays unstable" for a fold or period doubling on the unstable part.
std::string bifurcation_direction(const Bifurcation& b);

// The direction, then for Neimark–Sacker the rotation number and a nearby strong resonance, for a real
// crossing a complex pair that reached the axis just before it, on the unstable part what happens there:
// clauses joined by "; ".
std::string bifurcation_note(const Bifurcation& b);

}  // namespace whirl
