// Whirl orbit (x–y trajectory with clearance and pole-face circles) and Poincaré map.
#include <algorithm>
#include <cmath>

#include "figure/builders.hpp"
#include "figure/naming.hpp"
#include "figure/rotor_circles.hpp"

namespace whirl {
namespace {

std::string speed_suffix(double omega, const std::optional<ResponseClass>& response_class) {
  std::string s = "Ω = " + format_omega(omega);
  if (response_class) s += ", " + response_class->label();
  return s;
}

double max_abs(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (const auto* v : {&a, &b})
    for (double x : *v)
      if (std::isfinite(x)) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

Figure orbit_figure(const OrbitInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.height_pt = fig.width_pt * (preset == Preset::journal_page ? 0.6 : 0.8);
  fig.title = resolve_title(
      in.title, in.controller.label + ": whirl orbit, " + speed_suffix(in.omega, in.response_class), preset);
  Axes ax = orbit_plane_axes(in.pole_face, in.clearance);
  ax.series.push_back(LineSeries{.label = "orbit",
                                 .x = in.x,
                                 .y = in.y,
                                 .colour = in.controller.colour,
                                 .width_scale = 0.9,
                                 .style = LineStyle::solid,
                                 .data_label = "",
                                 .in_data = true});
  if (!in.section_x.empty())
    ax.series.push_back(ScatterSeries{.label = "section points",
                                      .x = in.section_x,
                                      .y = in.section_y,
                                      .colour = palette::black,
                                      .size_scale = 2.2,
                                      .shape = MarkerShape::disc,
                                      .data_label = "",
                                      .in_data = true});
  double extent = std::max({max_abs(in.x, in.y), in.clearance, in.pole_face > 0 ? in.pole_face : 0.0});
  extent *= 1.08;
  ax.x.min = -extent, ax.x.max = extent, ax.y.min = -extent, ax.y.max = extent;
  fig.axes.push_back(std::move(ax));
  return fig;
}

namespace {

Axes poincare_axes(const PoincareInput& in, bool velocity_plane) {
  Axes ax;
  ax.x = make_axis("x/g₀", "x");
  ax.y = velocity_plane ? make_axis("x′/g₀  (x′ = dx/dτ)", "xdot") : make_axis("y/g₀", "y");
  ax.aspect_equal = !velocity_plane;
  const std::vector<double>& ys = velocity_plane ? in.xdot : in.y;
  std::size_t n = std::min(in.x.size(), ys.size());
  double size = n > 20000 ? 0.8 : n > 2000 ? 1.2 : 2.0;
  const bool circle = in.clearance && !velocity_plane;
  if (circle) {
    ax.legend.position = LegendPosition::above;
    ax.series.push_back(clearance_circle(*in.clearance, palette::grey));
  }
  ax.series.push_back(ScatterSeries{.label = circle ? "section points" : "",
                                    .x = in.x,
                                    .y = ys,
                                    .colour = in.controller.colour,
                                    .size_scale = size,
                                    .shape = MarkerShape::disc,
                                    .data_label = "",
                                    .in_data = true});
  // Both planes share the x range, centred like the orbit: a period-1 point then sits where it is, instead
  // of in the middle of a range of 1e-9 with ten-digit ticks.
  double extent = std::max(max_abs(in.x, in.y), in.clearance.value_or(0.0)) * 1.1;
  if (!(extent > 0)) extent = 1;
  ax.x.min = -extent, ax.x.max = extent;
  if (circle) {
    ax.y.min = -extent, ax.y.max = extent;
  } else if (velocity_plane) {
    double v = 1.1 * max_abs(in.xdot, in.xdot);
    if (!(v > 0.05 * extent)) v = 0.05 * extent;
    ax.y.min = -v, ax.y.max = v;
  }
  return ax;
}

}  // namespace

Figure poincare_figure(const PoincareInput& in, Preset preset) {
  Figure fig;
  fig.cols = in.plane == PoincarePlane::both ? 2 : 1;
  apply_preset(fig, preset);
  fig.width_pt = make_figure(preset).width_pt;  // two panels share the preset's width
  fig.height_pt = fig.width_pt * (fig.cols == 2 ? 0.5 : preset == Preset::journal_page ? 0.6 : 0.8);
  fig.title = resolve_title(
      in.title, in.controller.label + ": Poincaré map, " + speed_suffix(in.omega, in.response_class), preset);
  if (in.plane != PoincarePlane::x_xdot) fig.axes.push_back(poincare_axes(in, false));
  if (in.plane != PoincarePlane::x_y) fig.axes.push_back(poincare_axes(in, true));
  if (fig.cols == 2) fig.axes[0].title = "(a)", fig.axes[1].title = "(b)";
  return fig;
}

}  // namespace whirl
