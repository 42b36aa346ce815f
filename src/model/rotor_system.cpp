#include "model/rotor_system.hpp"

namespace whirl {

void RotorSystem::guards(double tau, const Vector& s, Guards& g) const {
  g[contact_guard] = penetration(rotor_, s);
  if (rotor_.saturation.enabled) {
    const auto coils = coil_currents(control_currents(gains_, Omega_, tau, s));
    for (int k = 0; k < 4; ++k) {
      g[1 + 2 * k] = coils[k];
      g[2 + 2 * k] = rotor_.saturation.i_max - coils[k];
    }
  } else {
    for (int k = 1; k < first_pole_guard; ++k) g[k] = 1.0;  // never crossed
  }
  g[first_pole_guard + 0] = pole_face_limit - s[0];
  g[first_pole_guard + 1] = pole_face_limit + s[0];
  g[first_pole_guard + 2] = pole_face_limit - s[1];
  g[first_pole_guard + 3] = pole_face_limit + s[1];
}

RotorSystem::Mode RotorSystem::mode_at(double tau, const Vector& s) const {
  Guards g;
  guards(tau, s, g);
  Mode mode = 0;
  for (int j = 0; j < guard_count; ++j)
    if (g[j] > 0.0) mode |= (1u << j);
  return mode;
}

ForceMode RotorSystem::force_mode(Mode mode) const {
  ForceMode m;
  m.contact = (mode >> contact_guard) & 1u;
  for (int k = 0; k < 4; ++k) {
    const bool above_low = (mode >> (1 + 2 * k)) & 1u;
    const bool below_high = (mode >> (2 + 2 * k)) & 1u;
    m.coil[k] = !above_low ? CoilClip::low : (!below_high ? CoilClip::high : CoilClip::none);
  }
  return m;
}

}  // namespace whirl
