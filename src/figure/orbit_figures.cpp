// Whirl orbit (x–y trajectory with clearance and pole-face circles) and Poincaré map.
#include <algorithm>
#include <cmath>

#include "figure/builders.hpp"
#include "figure/naming.hpp"

namespace whirl {
namespace {

std::string speed_suffix(double omega, const std::string& response_class) {
  std::string s = "Ω = " + format_omega(omega);
  if (!response_class.empty()) s += ", " + response_class;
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
  fig.title = resolve_title(in.title, controller_display_name(in.controller) + ": whirl orbit, " +
                                          speed_suffix(in.omega, in.response_class));
  Axes ax;
  ax.x = make_axis("x", "x");
  ax.y = make_axis("y", "y");
  ax.aspect_equal = true;
  ax.legend.position = LegendPosition::upper_right;
  if (in.pole_face > 0)
    ax.series.push_back(CircleSeries{.label = "pole face", .r = in.pole_face, .colour = palette::dark_grey,
                                     .width_scale = 0.8, .style = LineStyle::solid,
                                     .fill = std::nullopt});
  ax.series.push_back(CircleSeries{.label = "clearance c = " + format_omega(in.clearance), .r = in.clearance,
                                   .colour = palette::black, .width_scale = 0.8, .style = LineStyle::dashed,
                                   .fill = std::nullopt});
  ax.series.push_back(LineSeries{.label = "orbit", .x = in.x, .y = in.y,
                                 .colour = controller_colour(in.controller), .width_scale = 0.9,
                                 .style = LineStyle::solid});
  if (!in.section_x.empty())
    ax.series.push_back(ScatterSeries{.label = "section points", .x = in.section_x, .y = in.section_y,
                                      .colour = palette::black, .size_scale = 2.2,
                                      .shape = MarkerShape::disc});
  double extent = std::max({max_abs(in.x, in.y), in.clearance, in.pole_face > 0 ? in.pole_face : 0.0});
  extent *= 1.08;
  ax.x.min = -extent, ax.x.max = extent, ax.y.min = -extent, ax.y.max = extent;
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure poincare_figure(const PoincareInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.height_pt = fig.width_pt * (preset == Preset::journal_page ? 0.6 : 0.8);
  fig.title = resolve_title(in.title, controller_display_name(in.controller) + ": Poincaré map, " +
                                          speed_suffix(in.omega, in.response_class));
  Axes ax;
  ax.x = make_axis("x", "x");
  ax.y = in.velocity_plane ? make_axis("x′", "xdot") : make_axis("y", "y");
  ax.aspect_equal = !in.velocity_plane;
  std::size_t n = std::min(in.x.size(), in.y.size());
  double size = n > 20000 ? 0.8 : n > 2000 ? 1.2 : 2.0;
  if (in.clearance && !in.velocity_plane) {
    ax.legend.position = LegendPosition::upper_right;
    ax.series.push_back(CircleSeries{.label = "clearance c = " + format_omega(*in.clearance),
                                     .r = *in.clearance, .colour = palette::grey, .width_scale = 0.8,
                                     .style = LineStyle::dashed, .fill = std::nullopt});
  }
  ax.series.push_back(ScatterSeries{.label = "section points", .x = in.x, .y = in.y,
                                    .colour = controller_colour(in.controller), .size_scale = size,
                                    .shape = MarkerShape::disc});
  if (in.clearance && !in.velocity_plane) {
    double extent = std::max(max_abs(in.x, in.y), *in.clearance) * 1.1;
    ax.x.min = -extent, ax.x.max = extent, ax.y.min = -extent, ax.y.max = extent;
  }
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
