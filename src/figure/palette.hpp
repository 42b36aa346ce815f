// The one colour palette of the report (Okabe–Ito, colour-blind safe), shared by every figure so that a
// controller or a response class has the same colour in every figure.
#pragma once

#include <cstddef>

#include "analysis/response_class.hpp"

namespace whirl {

struct Colour {
  double r = 0, g = 0, b = 0, a = 1;  // 0..1, straight (not premultiplied) alpha
  constexpr Colour with_alpha(double alpha) const { return {r, g, b, alpha}; }
  friend constexpr bool operator==(const Colour&, const Colour&) = default;
};

constexpr Colour rgb_hex(unsigned hex, double alpha = 1.0) {
  return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0, alpha};
}

namespace palette {
inline constexpr Colour black = rgb_hex(0x000000);
inline constexpr Colour orange = rgb_hex(0xE69F00);
inline constexpr Colour sky_blue = rgb_hex(0x56B4E9);
inline constexpr Colour bluish_green = rgb_hex(0x009E73);
inline constexpr Colour yellow = rgb_hex(0xF0E442);
inline constexpr Colour blue = rgb_hex(0x0072B2);
inline constexpr Colour vermillion = rgb_hex(0xD55E00);
inline constexpr Colour reddish_purple = rgb_hex(0xCC79A7);
inline constexpr Colour grey = rgb_hex(0x999999);
inline constexpr Colour dark_grey = rgb_hex(0x555555);
inline constexpr Colour light_grey = rgb_hex(0xDDDDDD);
inline constexpr Colour white = rgb_hex(0xFFFFFF);
}  // namespace palette

// The colour of the index-th controller of a study (study order), cycling after six. By order, not by
// name: a study's own controllers get the same distinct colours as the paper's.
Colour controller_colour(std::size_t index);

// Fixed colours per response class: period-1, period-n (by n), quasi-periodic, chaotic, struck-stator,
// diverged; unresolved is dark grey.
Colour class_colour(const ResponseClass& response_class);

// Sequential colour-blind-safe map (viridis-like) for heights in [0, 1], used by 3D surfaces.
Colour sequential_colour(double t);

}  // namespace whirl
