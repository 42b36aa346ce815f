// What a study says about the machine's units and the AMB standards it is read against ([units] and
// [standards], docs/interfaces.md). Plain data, validated by the study loader (study/units_reader.cpp).
#pragma once

#include <array>

namespace whirl {

// ISO 14839-2 (vibration) and ISO 14839-3 (stability margin) zone limits, A/B, B/C, C/D, each increasing.
struct StandardsSpec {
  // Displacement zone limits as fractions of the minimum clearance (here the auxiliary bearing's c).
  std::array<double, 3> vibration_zones{0.3, 0.4, 0.5};
  // Peak sensitivity |S| zone limits: 3 (9.5 dB), 4 (12 dB), 5 (14 dB).
  std::array<double, 3> sensitivity_zones{3.0, 4.0, 5.0};
  // Harmonics ±N of the rotor speed kept in the TVS loop's harmonic (lifted) sensitivity.
  int sensitivity_harmonics = 8;
};

}  // namespace whirl
