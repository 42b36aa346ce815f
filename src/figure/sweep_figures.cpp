// Figures against Ω across controllers: regime strips, contact metrics, largest Floquet multiplier.
#include <algorithm>
#include <cmath>
#include <map>

#include "figure/builders.hpp"
#include "figure/naming.hpp"

namespace whirl {

Figure regime_strip_figure(const RegimeStripInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  double rows = static_cast<double>(std::max<std::size_t>(1, in.rows.size()));
  fig.height_pt = std::min(1.5 * fig.height_pt, 0.11 * fig.width_pt * rows + 7 * fig.style.font_size);
  fig.title = resolve_title(in.title, "Response regimes against speed");
  Axes ax;
  ax.x = make_axis("Ω", "omega");
  ax.y = make_axis("", "row");
  ax.legend.position = LegendPosition::above;
  std::map<std::pair<int, std::string>, RectSeries> by_class;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t r = 0; r < in.rows.size(); ++r) {
    double centre = rows - 1 - static_cast<double>(r);  // first row on top
    ax.y.ticks.push_back({centre, controller_display_name(in.rows[r].controller)});
    for (const auto& iv : in.rows[r].intervals) {
      auto& s = by_class[{class_rank(iv.response_class), iv.response_class}];
      s.label = iv.response_class;
      s.rects.push_back({iv.from, iv.to, centre - 0.3, centre + 0.3, class_colour(iv.response_class)});
      lo = std::min(lo, iv.from), hi = std::max(hi, iv.to);
    }
  }
  for (auto& [key, s] : by_class) ax.series.push_back(std::move(s));
  for (std::size_t r = 0; r < in.rows.size(); ++r) {
    if (!in.rows[r].onset) continue;
    double centre = rows - 1 - static_cast<double>(r), w = *in.rows[r].onset;
    ax.series.push_back(LineSeries{.label = "", .x = {w, w}, .y = {centre - 0.38, centre + 0.38},
                                   .colour = palette::black, .width_scale = 1.6, .style = LineStyle::solid});
    ax.series.push_back(TextAnnotation{.text = "onset " + format_omega(std::round(w * 1000) / 1000), .x = w,
                                       .y = centre + 0.3, .dx_pt = 2, .dy_pt = 1.5, .anchor = Anchor::bottom_left,
                                       .colour = palette::black, .size_scale = 0.85});
  }
  if (in.omega_range) lo = in.omega_range->lo, hi = in.omega_range->hi;
  if (hi > lo) ax.x.min = lo, ax.x.max = hi;
  ax.y.min = -0.6, ax.y.max = rows - 0.4 + 0.25;
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure contact_figure(const ContactInput& in, Preset preset) {
  Figure fig;
  fig.rows = 2;
  apply_preset(fig, preset);
  fig.height_pt *= 0.72;
  fig.title = resolve_title(in.title, "Contact with the auxiliary bearing against speed");
  Axes radius, fraction;
  radius.x = make_axis("", "omega", false);
  radius.y = make_axis("max r", "max_radius");
  radius.y.min = 0;
  radius.legend.position = LegendPosition::upper_left;
  fraction.x = make_axis("Ω", "omega");
  fraction.y = make_axis("contact fraction", "contact_fraction");
  fraction.y.min = 0, fraction.y.max = 1.05;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& c : in.curves) {
    Colour col = controller_colour(c.controller);
    std::string name = controller_display_name(c.controller);
    radius.series.push_back(LineSeries{.label = name, .x = c.omega, .y = c.max_radius, .colour = col,
                                       .width_scale = 1.0, .style = LineStyle::solid});
    fraction.series.push_back(LineSeries{.label = name, .x = c.omega, .y = c.contact_fraction, .colour = col,
                                         .width_scale = 1.0, .style = LineStyle::solid});
    for (double w : c.omega) lo = std::min(lo, w), hi = std::max(hi, w);
  }
  radius.series.push_back(MarkerLine{.label = "", .vertical = false, .value = in.clearance,
                                     .colour = palette::dark_grey, .width_scale = 0.8,
                                     .style = LineStyle::dashed, .tag = "c = " + format_omega(in.clearance)});
  if (hi > lo) radius.x.min = fraction.x.min = lo, radius.x.max = fraction.x.max = hi;
  fig.axes.push_back(std::move(radius));
  fig.axes.push_back(std::move(fraction));
  return fig;
}

Figure multipliers_figure(const MultipliersInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, "Largest Floquet multiplier of the period-1 orbit");
  Axes ax;
  ax.x = make_axis("Ω", "omega");
  ax.y = make_axis("max |μ_F|", "max_multiplier");
  ax.legend.position = LegendPosition::upper_left;
  ax.y.min = 0;
  double top = 1.0;
  for (const auto& c : in.curves) {
    ax.series.push_back(LineSeries{.label = controller_display_name(c.controller), .x = c.omega,
                                   .y = c.max_modulus, .colour = controller_colour(c.controller),
                                   .width_scale = 1.0, .style = LineStyle::solid});
    for (double m : c.max_modulus)
      if (std::isfinite(m)) top = std::max(top, m);
  }
  ax.y.max = std::min(top, 10.0) * 1.12;
  ax.series.push_back(MarkerLine{.label = "", .vertical = false, .value = 1.0, .colour = palette::dark_grey,
                                 .width_scale = 0.8, .style = LineStyle::dashed, .tag = "|μ_F| = 1"});
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
