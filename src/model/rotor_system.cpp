#include "model/rotor_system.hpp"

namespace whirl {

RotorSystem::Mode RotorSystem::mode_at(double tau, const Vector& s) const {
  Guards g;
  guards(tau, s, g);
  return mode_of_guards<Mode>(g);
}

}  // namespace whirl
