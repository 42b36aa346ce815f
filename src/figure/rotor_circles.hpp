// The orbit plane (x, y) of the rotor, set up alike in every figure: equal scales, the legend above (the orbit
// fills the disc: a legend inside would cover it), and the two circles it shows: the magnet pole face
// (radius 1 air gap, where the rotor strikes the stator) and the auxiliary-bearing clearance c/g₀ — also as the
// level a radius plot draws.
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

// The same clearance as a horizontal level, on a radius-against-time or radius-against-Ω plot.
inline MarkerLine clearance_level(double clearance) {
  return MarkerLine{.label = "clearance c/g₀ = " + decimal_text(clearance),
                    .vertical = false,
                    .value = clearance,
                    .colour = palette::black,
                    .width_scale = 0.8,
                    .style = LineStyle::dashed,
                    .tag = ""};
}

// The plane's axes with the pole face (when its radius is positive) and the clearance already drawn.
inline Axes orbit_plane_axes(double pole_face, double clearance) {
  Axes ax;
  ax.x = make_axis("x/g₀", "x");
  ax.y = make_axis("y/g₀", "y");
  ax.aspect_equal = true;
  ax.legend.position = LegendPosition::above;
  if (pole_face > 0) ax.series.push_back(pole_face_circle(pole_face));
  ax.series.push_back(clearance_circle(clearance));
  return ax;
}

}  // namespace whirl
