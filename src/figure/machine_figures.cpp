#include "figure/machine_figures.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "figure/builders.hpp"

namespace whirl {

namespace {

MarkerLine level(double value, Colour colour, LineStyle style, std::string tag) {
  return MarkerLine{.label = "",
                    .vertical = false,
                    .value = value,
                    .colour = colour,
                    .width_scale = 0.8,
                    .style = style,
                    .tag = std::move(tag)};
}

std::string sig3(double v) {
  const double a = std::fabs(v);
  if (a == 0) return "0";
  const int decimals = std::clamp(2 - static_cast<int>(std::floor(std::log10(a))), 0, 6);
  return fixed(v, decimals);
}

}  // namespace

Figure sensitivity_figure(const SensitivityInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, "Sensitivity of the linearised bearing loop (ISO 14839-3)", preset);
  Axes ax;
  ax.x = make_axis(in.hz_per_omega > 0 ? "ω/ω_n (1 = " + sig3(in.hz_per_omega) + " Hz)" : "ω/ω_n", "omega");
  ax.y = make_axis("|S(jω)|", "abs_S");
  ax.y.scale = AxisScale::log;
  ax.legend.position = LegendPosition::above;
  double top = in.zones[2] * 1.5, right = 0.0;
  for (const SensitivityCurve& c : in.curves) {
    ax.series.push_back(LineSeries{.label = c.label,
                                   .x = c.omega,
                                   .y = c.gain,
                                   .colour = c.controller.colour,
                                   .width_scale = 1.0,
                                   .style = c.style,
                                   .data_label = "",
                                   .in_data = true});
    for (double g : c.gain)
      if (std::isfinite(g)) top = std::max(top, g);
    if (!c.omega.empty()) right = std::max(right, c.omega.back());
  }
  const char* names[] = {"A/B", "B/C", "C/D"};
  for (int i = 0; i < 3; ++i)
    ax.series.push_back(level(in.zones[i], palette::dark_grey, i == 2 ? LineStyle::dash_dot : LineStyle::dashed,
                              std::string(names[i]) + " " + decimal_text(in.zones[i]) + " (" +
                                  fixed(20 * std::log10(in.zones[i]), 1) + " dB)"));
  ax.y.min = 0.5;
  ax.y.max = top * 1.3;
  ax.x.min = 0.0;
  if (right > 0) ax.x.max = right;
  // The ISO 14839-3 zones as bands under the curves, A (green) to D (red), each named at the left edge.
  const double x1 = right > 0 ? right : 1.0;
  const double edges[] = {*ax.y.min, in.zones[0], in.zones[1], in.zones[2], *ax.y.max};
  const Colour tints[] = {palette::bluish_green.with_alpha(0.10), palette::yellow.with_alpha(0.16),
                          palette::orange.with_alpha(0.14), palette::vermillion.with_alpha(0.12)};
  RectSeries zones{.label = "", .rects = {}};
  for (int i = 0; i < 4; ++i)
    if (edges[i + 1] > edges[i]) zones.rects.push_back({0.0, x1, edges[i], edges[i + 1], tints[i]});
  ax.series.insert(ax.series.begin(), std::move(zones));
  const char* zone_names[] = {"zone A", "zone B", "zone C", "zone D"};
  for (int i = 0; i < 4; ++i)
    if (edges[i + 1] > edges[i])
      ax.series.push_back(TextAnnotation{.text = zone_names[i],
                                         .x = 0.0,
                                         .y = std::sqrt(edges[i] * edges[i + 1]),  // the band's middle on the log axis
                                         .dx_pt = 3,
                                         .dy_pt = 0,
                                         .anchor = Anchor::centre_left,
                                         .colour = palette::dark_grey,
                                         .size_scale = 0.8});
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure loads_figure(const LoadsInput& in, Preset preset) {
  Figure fig;
  fig.rows = 2;
  apply_preset(fig, preset);
  fig.height_pt *= 0.8;
  fig.title = resolve_title(in.title, "Bearing loads against speed", preset);
  Axes current, contact;
  const std::string omega_label =
      in.rpm_per_omega > 0 ? "Ω = ω/ω_n (1 = " + digit_groups(std::llround(in.rpm_per_omega)) + " rpm)" : "Ω = ω/ω_n";
  current.x = make_axis("", "omega", false);
  current.y = make_axis(in.current_scale > 0 ? "peak coil current / i_b (1 = " + sig3(in.current_scale) + " A)"
                                             : "peak coil current / i_b",
                        "coil_peak");
  current.y.min = 0;
  current.legend.position = LegendPosition::above;
  contact.x = make_axis(omega_label, "omega");
  contact.y = make_axis(in.force_scale > 0 ? "peak contact force (1 = " + sig3(in.force_scale) + " N)"
                                           : "peak contact force / (m ω_n² g₀)",
                        "contact_force_peak");
  contact.y.min = 0;
  double lo = INFINITY, hi = -INFINITY, top = in.i_max;
  for (const LoadsCurve& c : in.curves) {
    const ControllerLook& look = c.controller;
    if (!c.sweep_coil_peak.empty()) {
      current.series.push_back(LineSeries{.label = look.label,
                                          .x = c.sweep_omega,
                                          .y = c.sweep_coil_peak,
                                          .colour = look.colour,
                                          .width_scale = 1.0,
                                          .style = look.line,
                                          .data_label = "",
                                          .in_data = true});
      for (double v : c.sweep_coil_peak)
        if (std::isfinite(v)) top = std::max(top, v);
    }
    current.series.push_back(ScatterSeries{.label = c.sweep_coil_peak.empty() ? look.label : "",
                                           .x = c.detail_omega,
                                           .y = c.detail_coil_peak,
                                           .colour = look.colour,
                                           .size_scale = 3.0,
                                           .shape = look.marker,
                                           .data_label = look.label + " detail",
                                           .in_data = true});
    contact.series.push_back(LineSeries{.label = "",
                                        .x = c.sweep_omega,
                                        .y = c.sweep_contact_force,
                                        .colour = look.colour,
                                        .width_scale = 1.0,
                                        .style = look.line,
                                        .data_label = look.label + " sweep",
                                        .in_data = true});
    contact.series.push_back(ScatterSeries{.label = "",
                                           .x = c.detail_omega,
                                           .y = c.detail_contact_force,
                                           .colour = look.colour,
                                           .size_scale = 3.0,
                                           .shape = look.marker,
                                           .data_label = look.label + " detail",
                                           .in_data = true});
    for (double w : c.sweep_omega) lo = std::min(lo, w), hi = std::max(hi, w);
    for (double w : c.detail_omega) lo = std::min(lo, w), hi = std::max(hi, w);
    for (double v : c.detail_coil_peak)
      if (std::isfinite(v)) top = std::max(top, v);
  }
  current.series.push_back(level(in.i_max, palette::dark_grey, LineStyle::dash_dot,
                                 "i_{max} = " + decimal_text(in.i_max) +
                                     (in.current_scale > 0 ? " (" + sig3(in.i_max * in.current_scale) + " A)" : "")));
  current.y.max = top * 1.15;
  if (hi > lo) current.x.min = contact.x.min = lo, current.x.max = contact.x.max = hi;
  fig.axes.push_back(std::move(current));
  fig.axes.push_back(std::move(contact));
  return fig;
}

Figure current_history_figure(const CurrentHistoryInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, in.controller.label + ": demanded coil currents at Ω = " + decimal_text(in.omega),
                            preset);
  Axes ax;
  ax.x = make_axis(in.seconds_per_tau > 0 ? "τ = ω_n t (1 = " + sig3(in.seconds_per_tau * 1e3) + " ms)" : "τ = ω_n t",
                   "tau");
  ax.y = make_axis(
      in.current_scale > 0 ? "coil current / i_b (1 = " + sig3(in.current_scale) + " A)" : "coil current / i_b",
      "current");
  ax.legend.position = LegendPosition::above;
  const char* names[] = {"x1 (1 − i_x)", "x2 (1 + i_x)", "y1 (1 − i_y)", "y2 (1 + i_y)"};
  const Colour colours[] = {palette::blue, palette::sky_blue, palette::bluish_green, palette::orange};
  const LineStyle styles[] = {LineStyle::solid, LineStyle::dashed, LineStyle::solid, LineStyle::dashed};
  double lo = 0.0, top = in.i_max;
  for (int k = 0; k < 4; ++k) {
    ax.series.push_back(LineSeries{.label = names[k],
                                   .x = in.tau,
                                   .y = in.coil[k],
                                   .colour = colours[k],
                                   .width_scale = 1.0,
                                   .style = styles[k],
                                   .data_label = "",
                                   .in_data = true});
    for (double v : in.coil[k]) lo = std::min(lo, v), top = std::max(top, v);
  }
  ax.series.push_back(level(in.i_max, palette::dark_grey, LineStyle::dashed, "i_{max}"));
  ax.series.push_back(level(0.0, palette::dark_grey, LineStyle::dotted, "0"));
  ax.y.min = lo - 0.05 * (top - lo);
  ax.y.max = top + 0.1 * (top - lo);
  if (!in.tau.empty()) ax.x.min = in.tau.front(), ax.x.max = in.tau.back();
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
