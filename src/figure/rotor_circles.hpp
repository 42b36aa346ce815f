// The two circles every orbit plane of the rotor shows, drawn alike in every figure: the magnet pole face
// (radius 1 air gap, where the rotor strikes the stator) and the auxiliary-bearing clearance c/g₀.
#pragma once

#include <string>

#include "base/number_text.hpp"
#include "figure/figure.hpp"
#include "figure/palette.hpp"

namespace whirl {

inline CircleSeries pole_face_circle(double radius) {
  return CircleSeries{.label = "pole face",
                      .r = radius,
                      .colour = palette::dark_grey,
                      .width_scale = 0.8,
                      .style = LineStyle::solid,
                      .fill = std::nullopt};
}

// Dashed, black by default (grey where the points drawn over it are the figure's subject).
inline CircleSeries clearance_circle(double clearance, Colour colour = palette::black) {
  return CircleSeries{.label = "clearance c/g₀ = " + decimal_text(clearance),
                      .r = clearance,
                      .colour = colour,
                      .width_scale = 0.8,
                      .style = LineStyle::dashed,
                      .fill = std::nullopt};
}

}  // namespace whirl
