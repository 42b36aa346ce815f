// The [units] and [standards] tables of a study (docs/interfaces.md): read and validated by the study loader.
#pragma once

#include "study/study.hpp"
#include "study/toml_reader.hpp"

namespace whirl {

// Km and omega_n given together must agree: |omega_n² − 4 Km i_b²/(m g0³)| ≤ units_agreement × the latter
// (inclusive; docs/interfaces.md, [units]).
inline constexpr double units_agreement = 1e-6;

// [units]: none of the keys, or g0, m, i_b and one of Km or omega_n (both: they must agree to 1e-6).
void read_units(const toml_reader::Section& top, Study& study);
// [standards]: the zone limits of ISO 14839-2 and -3 and the harmonic truncation of the TVS sensitivity.
void read_standards(const toml_reader::Section& top, Study& study);

}  // namespace whirl
