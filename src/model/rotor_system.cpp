#include "model/rotor_system.hpp"

namespace whirl {

void RotorSystem::guards(double tau, const Vector& s, Guards& g) const {
  g[contact_guard] = penetration(rotor_, s);
  if (rotor_.saturation.enabled) {
    const auto coils = coil_currents(control_currents(gains_, Omega_, tau, s));
    for (int k = 0; k < 4; ++k) {
      g[coil_low_guard(k)] = coils[k];
      g[coil_high_guard(k)] = rotor_.saturation.i_max - coils[k];
    }
  } else {
    for (int k = 0; k < 4; ++k) g[coil_low_guard(k)] = g[coil_high_guard(k)] = 1.0;  // never crossed
  }
  g[pole_guard(0)] = pole_face_limit - s[0];
  g[pole_guard(1)] = pole_face_limit + s[0];
  g[pole_guard(2)] = pole_face_limit - s[1];
  g[pole_guard(3)] = pole_face_limit + s[1];
}

RotorSystem::Mode RotorSystem::mode_at(double tau, const Vector& s) const {
  Guards g;
  guards(tau, s, g);
  return mode_of_guards<Mode>(g);
}

ForceMode RotorSystem::force_mode(Mode mode) const {
  ForceMode m;
  m.contact = in_contact(mode);
  if (!rotor_.saturation.enabled) return m;  // the coil guards are never crossed: no coil is clipped
  for (int k = 0; k < 4; ++k) {
    const bool above_low = positive_side(mode, coil_low_guard(k));
    const bool below_high = positive_side(mode, coil_high_guard(k));
    m.coil[k] = !above_low ? CoilClip::low : (!below_high ? CoilClip::high : CoilClip::none);
  }
  return m;
}

}  // namespace whirl
