// Figures against Ω across controllers: regime strips, contact metrics, largest Floquet multiplier.
#include <algorithm>
#include <cmath>
#include <map>

#include "base/number_text.hpp"
#include "figure/builders.hpp"

namespace whirl {

namespace {

std::string row_name(const RegimeRow& row) {
  if (!row.direction) return row.controller.label;
  return row.controller.label + (*row.direction == Direction::up ? " ↑" : " ↓");
}

}  // namespace

Figure regime_strip_figure(const RegimeStripInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  double rows = static_cast<double>(std::max<std::size_t>(1, in.rows.size()));
  fig.height_pt = std::min(1.5 * fig.height_pt, 0.11 * fig.width_pt * rows + 7 * fig.style.font_size);
  fig.title = resolve_title(in.title, "Response regimes against speed", preset);
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");
  ax.y = make_axis("", "row");
  ax.legend.position = LegendPosition::above;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& row : in.rows)
    for (const auto& iv : row.intervals) lo = std::min(lo, iv.from), hi = std::max(hi, iv.to);
  if (in.omega_range) lo = in.omega_range->lo, hi = in.omega_range->hi;
  if (!(hi > lo)) lo = 0, hi = 1;
  // A regime seen at a single speed still shows: no band is drawn narrower than this.
  const double min_width = 0.008 * (hi - lo);
  auto widened = [&](double from, double to) {
    if (to - from >= min_width) return std::pair{from, to};
    const double mid = 0.5 * (from + to);
    return std::pair{mid - 0.5 * min_width, mid + 0.5 * min_width};
  };
  const bool any_paper = std::any_of(in.paper.begin(), in.paper.end(), [](const auto& p) { return !p.empty(); });
  const double band_top = any_paper ? 0.18 : 0.3;  // room above the band for the paper's bar
  std::map<int, RectSeries> by_class;              // by class_rank
  for (std::size_t r = 0; r < in.rows.size(); ++r) {
    double centre = rows - 1 - static_cast<double>(r);  // first row on top
    ax.y.ticks.push_back({centre, row_name(in.rows[r])});
    for (const auto& iv : in.rows[r].intervals) {
      if (iv.to < lo || iv.from > hi) continue;  // not drawn, so not in the legend either
      auto& s = by_class[class_rank(iv.response_class)];
      s.label = iv.response_class.label();
      auto [from, to] = widened(iv.from, iv.to);
      s.rects.push_back({from, to, centre - 0.3, centre + band_top, class_colour(iv.response_class)});
    }
  }
  for (auto& [rank, s] : by_class) ax.series.push_back(std::move(s));
  // The paper's intervals: a black-edged bar in the class colour just above the band.
  RectSeries edges{.label = "", .rects = {}}, fills{.label = "", .rects = {}};
  std::map<int, RectSeries> by_class_paper;  // by class_rank
  for (std::size_t r = 0; r < std::min(in.paper.size(), in.rows.size()); ++r) {
    double centre = rows - 1 - static_cast<double>(r);
    for (const auto& iv : in.paper[r]) {
      if (iv.to < lo || iv.from > hi) continue;
      auto [from, to] = widened(iv.from, iv.to);
      const double pad = 0.0015 * (hi - lo);
      edges.rects.push_back({from - pad, to + pad, centre + band_top + 0.03, centre + 0.42, palette::dark_grey});
      fills.rects.push_back({from, to, centre + band_top + 0.055, centre + 0.395, class_colour(iv.response_class)});
      // A class only the paper states still gets its legend entry (a rectangle of no area keeps the colour).
      auto& listed = by_class_paper[class_rank(iv.response_class)];
      listed.label = iv.response_class.label();
      if (listed.rects.empty()) listed.rects.push_back({lo, lo, centre, centre, class_colour(iv.response_class)});
    }
  }
  for (auto& [rank, s] : by_class_paper)
    if (!by_class.contains(rank)) ax.series.push_back(std::move(s));
  if (!edges.rects.empty()) {
    ax.series.push_back(std::move(edges));
    ax.series.push_back(std::move(fills));
    // The legend key: a thick grey line reads as the thin bar drawn above a band.
    ax.series.push_back(LineSeries{.label = "paper's intervals (thin bar above)",
                                   .x = {},
                                   .y = {},
                                   .colour = palette::dark_grey,
                                   .width_scale = 3.0,
                                   .style = LineStyle::solid,
                                   .data_label = "",
                                   .in_data = true});
  }
  bool onset_listed = false;
  for (std::size_t r = 0; r < in.rows.size(); ++r) {
    if (!in.rows[r].onset) continue;
    double centre = rows - 1 - static_cast<double>(r), w = *in.rows[r].onset;
    ax.series.push_back(LineSeries{.label = onset_listed ? "" : "onset",
                                   .x = {w, w},
                                   .y = {centre - 0.38, centre + band_top + 0.08},
                                   .colour = palette::black,
                                   .width_scale = 1.6,
                                   .style = LineStyle::solid,
                                   .data_label = "",
                                   .in_data = true});
    onset_listed = true;
  }
  ax.x.min = lo, ax.x.max = hi;
  ax.y.min = -0.6, ax.y.max = rows - 0.4 + 0.1;
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure contact_figure(const ContactInput& in, Preset preset) {
  Figure fig;
  fig.rows = 2;
  apply_preset(fig, preset);
  fig.height_pt *= 0.72;
  fig.title = resolve_title(in.title, "Contact with the auxiliary bearing against speed", preset);
  Axes radius, fraction;
  radius.x = make_axis("", "omega", false);
  radius.y = make_axis("max r/g₀", "max_radius");
  radius.y.min = 0;
  radius.legend.position = LegendPosition::above;
  fraction.x = make_axis("Ω = ω/ω_n", "omega");
  fraction.y = make_axis("contact fraction", "contact_fraction");
  fraction.y.min = 0, fraction.y.max = 1.05;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& c : in.curves) {
    const ControllerLook& look = c.controller;
    radius.series.push_back(LineSeries{.label = look.label,
                                       .x = c.omega,
                                       .y = c.max_radius,
                                       .colour = look.colour,
                                       .width_scale = 1.0,
                                       .style = look.line,
                                       .data_label = "",
                                       .in_data = true});
    fraction.series.push_back(LineSeries{.label = "",
                                         .x = c.omega,
                                         .y = c.contact_fraction,
                                         .colour = look.colour,
                                         .width_scale = 1.0,
                                         .style = look.line,
                                         .data_label = look.label,
                                         .in_data = true});
    for (double w : c.omega) lo = std::min(lo, w), hi = std::max(hi, w);
  }
  radius.series.push_back(MarkerLine{.label = "",
                                     .vertical = false,
                                     .value = in.clearance,
                                     .colour = palette::dark_grey,
                                     .width_scale = 0.8,
                                     .style = LineStyle::dashed,
                                     .tag = "c/g₀ = " + decimal_text(in.clearance)});
  const char* zone_names[] = {"A/B", "B/C", "C/D"};
  for (std::size_t i = 0; i < in.zone_radii.size() && i < 3; ++i)
    radius.series.push_back(MarkerLine{.label = "",
                                       .vertical = false,
                                       .value = in.zone_radii[i],
                                       .colour = palette::grey,
                                       .width_scale = 0.6,
                                       .style = LineStyle::dotted,
                                       .tag = zone_names[i]});
  if (hi > lo) radius.x.min = fraction.x.min = lo, radius.x.max = fraction.x.max = hi;
  fig.axes.push_back(std::move(radius));
  fig.axes.push_back(std::move(fraction));
  label_panels(fig);  // (a) the radius, (b) the contact fraction: the caption names them so
  return fig;
}

Figure multipliers_figure(const MultipliersInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, "Largest Floquet multiplier of the period-1 orbit", preset);
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");
  ax.y = make_axis("max |μ_F|", "max_multiplier");
  ax.legend.position = LegendPosition::above;
  ax.y.min = 0;
  double top = 1.0;
  for (const auto& c : in.curves) {
    const ControllerLook& look = c.controller;
    ax.series.push_back(LineSeries{.label = look.label + (c.continued ? ", continued period-1 branch" : ""),
                                   .x = c.omega,
                                   .y = c.max_modulus,
                                   .colour = look.colour,
                                   .width_scale = c.continued ? 0.8 : 1.0,
                                   .style = c.continued ? LineStyle::dotted : look.line,
                                   .data_label = "",
                                   .in_data = true});
    for (double m : c.max_modulus)
      if (std::isfinite(m)) top = std::max(top, m);
  }
  ax.y.max = in.clip ? *in.clip : std::min(top, 10.0) * 1.12;
  if (in.clip)
    for (const auto& c : in.curves) {
      // Where the curve leaves the axis upwards: a triangle on the top edge, and its largest modulus tagged once.
      ScatterSeries leaves{.label = "",
                           .x = {},
                           .y = {},
                           .colour = c.controller.colour,
                           .size_scale = 2.2,
                           .shape = MarkerShape::triangle,
                           .data_label = "",
                           .in_data = false};
      double highest = -INFINITY, at = 0;
      for (std::size_t i = 0; i < c.omega.size(); ++i) {
        const double m = c.max_modulus[i];
        if (!std::isfinite(m)) continue;
        if (m > highest) highest = m, at = c.omega[i];
        const bool up = m > *in.clip && (i == 0 || !(c.max_modulus[i - 1] > *in.clip));
        if (up) leaves.x.push_back(c.omega[i]), leaves.y.push_back(*in.clip);
      }
      if (leaves.x.empty()) continue;
      leaves.label = c.controller.label + (c.continued ? ", continued branch" : "") + " above " + fixed(*in.clip, 1) +
                     " (clipped)";
      ax.series.push_back(std::move(leaves));
      ax.series.push_back(TextAnnotation{.text = "max |μ_F| = " + fixed(highest, 1),
                                         .x = at,
                                         .y = *in.clip,
                                         .dx_pt = 0,
                                         .dy_pt = -3,
                                         .anchor = Anchor::top_centre,
                                         .colour = c.controller.colour,
                                         .size_scale = 0.85});
    }
  ax.series.push_back(MarkerLine{.label = "",
                                 .vertical = false,
                                 .value = 1.0,
                                 .colour = palette::dark_grey,
                                 .width_scale = 0.8,
                                 .style = LineStyle::dashed,
                                 .tag = "|μ_F| = 1"});
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
