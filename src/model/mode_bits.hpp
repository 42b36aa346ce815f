// The branch (mode) of a hybrid system as a bit mask over its guards: bit j is set exactly when guard j is
// on its positive side, so crossing guard j flips bit j. These name the only operations done on modes.
#pragma once

#include <concepts>
#include <cstddef>

namespace whirl {

// The mode's bit for one guard.
template <std::unsigned_integral Mode>
constexpr Mode guard_bit(int guard) {
  return Mode{1} << guard;
}
// Whether guard `guard` is on its positive side in `mode`.
template <std::unsigned_integral Mode>
constexpr bool positive_side(Mode mode, int guard) {
  return (mode & guard_bit<Mode>(guard)) != 0;
}
// The mode after guard `guard` has been crossed.
template <std::unsigned_integral Mode>
constexpr Mode crossed_mode(Mode mode, int guard) {
  return mode ^ guard_bit<Mode>(guard);
}
// The mode whose bits are the signs of the guard values g (bit j set ⇔ g_j > 0).
template <std::unsigned_integral Mode, class Guards>
constexpr Mode mode_of_guards(const Guards& g) {
  Mode mode = 0;
  for (std::size_t j = 0; j < g.size(); ++j)
    if (g[j] > 0.0) mode |= guard_bit<Mode>(static_cast<int>(j));
  return mode;
}

}  // namespace whirl
