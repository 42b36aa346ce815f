#include "figure/strike_figures.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "figure/builders.hpp"
#include "figure/naming.hpp"
#include "figure/rotor_circles.hpp"

namespace whirl {
namespace {

std::string strike_suffix(const StrikeInput& in) {
  return "Ω = " + format_omega(in.omega) +
         ", struck-stator at τ = " + decimal_text(std::round(in.strike_tau * 10) / 10);
}

}  // namespace

Figure strike_orbit_figure(const StrikeInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.height_pt = fig.width_pt * (preset == Preset::journal_page ? 0.6 : 0.8);
  fig.title = resolve_title(in.title, in.controller.label + ": orbit up to the strike, " + strike_suffix(in), preset);
  Axes ax = orbit_plane_axes(in.pole_face, in.clearance);
  ax.series.push_back(LineSeries{.label = "orbit from the initial state",
                                 .x = in.x,
                                 .y = in.y,
                                 .colour = in.controller.colour,
                                 .width_scale = 0.9,
                                 .style = LineStyle::solid,
                                 .data_label = "",
                                 .in_data = true});
  if (!in.x.empty()) {
    ax.series.push_back(ScatterSeries{.label = "last point before the strike",
                                      .x = {in.x.back()},
                                      .y = {in.y.back()},
                                      .colour = palette::black,
                                      .size_scale = 3.0,
                                      .shape = MarkerShape::disc,
                                      .data_label = "",
                                      .in_data = true});
  }
  const double extent = 1.08 * std::max(in.pole_face, in.clearance);
  ax.x.min = -extent, ax.x.max = extent, ax.y.min = -extent, ax.y.max = extent;
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure strike_radius_figure(const StrikeInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.height_pt = fig.width_pt * 0.55;
  fig.title = resolve_title(in.title, in.controller.label + ": radius against time, " + strike_suffix(in), preset);
  Axes ax;
  ax.x = make_axis("τ", "tau");
  ax.y = make_axis("radius/g₀", "r");          // the legend tells r from max(|x|, |y|)
  ax.legend.position = LegendPosition::above;  // the curves rise through every corner of the plot
  std::vector<double> r(in.x.size()), m(in.x.size());
  for (std::size_t i = 0; i < in.x.size(); ++i) {
    r[i] = std::hypot(in.x[i], in.y[i]);
    m[i] = std::max(std::abs(in.x[i]), std::abs(in.y[i]));
  }
  ax.series.push_back(clearance_level(in.clearance));
  ax.series.push_back(MarkerLine{.label = "strike test |x| or |y| = " + decimal_text(in.strike_level),
                                 .vertical = false,
                                 .value = in.strike_level,
                                 .colour = palette::dark_grey,
                                 .width_scale = 0.8,
                                 .style = LineStyle::dotted,
                                 .tag = ""});
  ax.series.push_back(LineSeries{.label = "r = √(x² + y²)",
                                 .x = in.tau,
                                 .y = r,
                                 .colour = in.controller.colour,
                                 .width_scale = 1.0,
                                 .style = LineStyle::solid,
                                 .data_label = "",
                                 .in_data = true});
  ax.series.push_back(LineSeries{.label = "max(|x|, |y|)",
                                 .x = in.tau,
                                 .y = m,
                                 .colour = palette::grey,
                                 .width_scale = 0.7,
                                 .style = LineStyle::solid,
                                 .data_label = "",
                                 .in_data = true});
  ax.series.push_back(MarkerLine{.label = "",
                                 .vertical = true,
                                 .value = in.strike_tau,
                                 .colour = palette::black,
                                 .width_scale = 0.8,
                                 .style = LineStyle::dashed,
                                 .tag = "strike τ = " + decimal_text(std::round(in.strike_tau * 10) / 10)});
  ax.x.min = 0.0;
  // The strike tag is drawn left of the line (Anchor via MarkerLine's tag side) so it never meets the frame.
  ax.x.max = std::max(in.strike_tau, in.tau.empty() ? 1.0 : in.tau.back()) * 1.05;
  ax.y.min = 0.0;
  ax.y.max = 1.2 * std::max(in.pole_face, in.strike_level);  // room for the strike tag above the 0.98 line
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
