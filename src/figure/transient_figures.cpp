#include "figure/transient_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/runup.hpp"
#include "base/number_text.hpp"
#include "figure/builders.hpp"
#include "figure/naming.hpp"
#include "figure/rotor_circles.hpp"
#include "figure/ticks.hpp"

namespace whirl {

namespace {

// The controller's colour mixed towards black (t = 0) or white (t = 1).
Colour shade(const Colour& c, double t) {
  if (t < 0.5) {
    const double k = 0.45 + 1.1 * t;
    return {c.r * k, c.g * k, c.b * k, c.a};
  }
  const double k = (t - 0.5) * 1.2;
  return {c.r + (1 - c.r) * k, c.g + (1 - c.g) * k, c.b + (1 - c.b) * k, c.a};
}

std::string rate_text(double rate) { return "dΩ/dτ = " + round_trip_text(rate); }

}  // namespace

Figure runup_radius_figure(const RunupRadiusInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.height_pt = fig.width_pt * 0.62;
  fig.title =
      resolve_title(in.title, in.controller.label + ": largest radius per forcing period along the ramp", preset);
  Axes ax;
  ax.x = make_axis("Ω", "omega");
  ax.y = make_axis("r_{max}/g₀", "r");
  ax.legend.position = LegendPosition::above;
  ax.series.push_back(clearance_level(in.clearance));
  for (const SteadyRadius& s : in.steady)
    ax.series.push_back(ScatterSeries{.label = "steady state, sweep " + s.direction,
                                      .x = s.omega,
                                      .y = s.radius,
                                      .colour = s.direction == "down" ? palette::dark_grey : palette::grey,
                                      .size_scale = s.direction == "down" ? 1.2 : 2.0,
                                      .shape = s.direction == "down" ? MarkerShape::triangle : MarkerShape::disc,
                                      .data_label = "steady-" + s.direction,
                                      .in_data = true});
  // Darker the slower: the shade follows the rate's rank among the distinct rates (a run-up and a coast-down at
  // one rate share it and differ by the dash).
  std::vector<double> rates;
  for (const RampCurve& c : in.ramps) rates.push_back(c.rate);
  std::sort(rates.begin(), rates.end());
  rates.erase(std::unique(rates.begin(), rates.end()), rates.end());
  const std::size_t n = rates.size();
  for (const RampCurve& c : in.ramps) {
    const auto rank = static_cast<std::size_t>(std::lower_bound(rates.begin(), rates.end(), c.rate) - rates.begin());
    const double t = n > 1 ? 0.7 * static_cast<double>(rank) / static_cast<double>(n - 1) : 0.35;
    const Colour colour = shade(in.controller.colour, t);
    ax.series.push_back(LineSeries{.label = rate_text(c.rate) + (c.coast_down ? " ↓" : ""),
                                   .x = c.omega,
                                   .y = c.radius,
                                   .colour = colour,
                                   .width_scale = 1.0,
                                   .style = c.coast_down ? LineStyle::dashed : LineStyle::solid,
                                   .data_label = "",
                                   .in_data = true});
    if (std::isfinite(c.strike_omega) && !c.radius.empty())
      ax.series.push_back(ScatterSeries{.label = "",
                                        .x = {c.strike_omega},
                                        .y = {c.radius.back()},
                                        .colour = colour,
                                        .size_scale = 3.5,
                                        .shape = MarkerShape::square,
                                        .data_label = "strike " + rate_text(c.rate) + (c.coast_down ? " down" : ""),
                                        .in_data = true});
  }
  ax.y.min = 0.0;
  fig.axes.push_back(std::move(ax));
  return fig;
}

std::vector<SpectrogramColumn> spectrogram_columns(const std::vector<ShortTimeSpectrum>& spectra) {
  std::vector<SpectrogramColumn> columns;
  for (const ShortTimeSpectrum& c : spectra)
    columns.push_back({.omega_from = c.omega_from,
                       .omega_to = c.omega_to,
                       .omega_mid = c.omega_mid,
                       .bin_width = c.bin_width,
                       .frequency = c.frequency,
                       .power_db = c.power_db});
  return columns;
}

Figure runup_spectrogram_figure(const SpectrogramInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.height_pt = fig.width_pt * 0.7;
  fig.title = resolve_title(in.title, in.controller.label + ": spectrogram of x + i·y, " + rate_text(in.rate), preset);
  Axes ax;
  ax.x = make_axis("Ω", "omega");
  ax.y = make_axis("ω/ω_n (< 0: backward whirl)", "frequency");
  ax.legend.position = LegendPosition::above;
  // Each column is drawn over the speeds nearer its window's middle than its neighbours' (overlapping windows
  // tile the axis), in the order the ramp passed them.
  std::vector<double> left(in.columns.size()), right(in.columns.size());
  for (std::size_t i = 0; i < in.columns.size(); ++i) {
    const double mid = in.columns[i].omega_mid;
    const double before = i > 0 ? 0.5 * (in.columns[i - 1].omega_mid + mid) : std::nan("");
    const double after = i + 1 < in.columns.size() ? 0.5 * (mid + in.columns[i + 1].omega_mid) : std::nan("");
    const double half = std::isfinite(before)  ? mid - before
                        : std::isfinite(after) ? after - mid
                                               : 0.5 * (in.columns[i].omega_to - in.columns[i].omega_from);
    left[i] = std::isfinite(before) ? before : mid - half;
    right[i] = std::isfinite(after) ? after : mid + half;
  }
  double top = in.max_frequency, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < in.columns.size(); ++i) {
    lo = std::min({lo, left[i], right[i]});
    hi = std::max({hi, left[i], right[i]});
  }
  if (!(top > 0.0)) top = 3.0 * (std::isfinite(hi) ? std::max(std::abs(lo), std::abs(hi)) : 1.0);
  double strongest = -std::numeric_limits<double>::infinity();
  for (const SpectrogramColumn& c : in.columns)
    for (std::size_t k = 0; k < c.frequency.size(); ++k)
      if (std::abs(c.frequency[k]) <= top) strongest = std::max(strongest, c.power_db[k]);
  // Levels of range_db / levels each down from the strongest cell, the legend reading from the loudest down;
  // below the range is left white.
  const int levels = std::max(1, in.levels);
  const double step = in.range_db / levels, floor = strongest - in.range_db;
  std::vector<RectSeries> by_level(static_cast<std::size_t>(levels));
  const auto colour_of = [&](int k) { return sequential_colour(levels > 1 ? (k + 0.5) / levels : 1.0); };
  for (std::size_t i = 0; i < in.columns.size(); ++i) {
    const SpectrogramColumn& c = in.columns[i];
    const double x0 = std::min(left[i], right[i]), x1 = std::max(left[i], right[i]);
    for (std::size_t k = 0; k < c.frequency.size(); ++k) {
      if (std::abs(c.frequency[k]) > top || !(c.power_db[k] > floor)) continue;
      const int level = std::min(levels - 1, static_cast<int>((c.power_db[k] - floor) / step));
      by_level[static_cast<std::size_t>(level)].rects.push_back(
          {x0, x1, c.frequency[k] - c.bin_width / 2, c.frequency[k] + c.bin_width / 2, colour_of(level)});
    }
  }
  if (std::isfinite(strongest)) {
    for (int k = 0; k < levels; ++k) {
      RectSeries& level = by_level[static_cast<std::size_t>(k)];
      const double from = floor + k * step;
      level.label = k + 1 == levels ? "≥ " + format_tick(from, 0) + " dB re g₀²"  // the spectra's reference, once
                                    : format_tick(from, 0) + " … " + format_tick(from + step, 0) + " dB";
      if (level.rects.empty()) level.rects.push_back({lo, lo, 0, 0, colour_of(k)});
      ax.series.push_back(std::move(level));
    }
    ax.legend.reversed = true;
  }
  if (std::isfinite(lo)) {
    // Signed orders with a true minus: "nΩ (n = −3, −1, 1, 3)".
    const auto order_text = [](int m) { return (m < 0 ? "−" : "") + std::to_string(std::abs(m)); };
    std::string orders;
    for (int m : in.orders) orders += (orders.empty() ? "" : ", ") + order_text(m);
    for (int n : in.orders) {
      const std::string name = n == 1 ? "Ω" : n == -1 ? "−Ω" : order_text(n) + "Ω";
      ax.series.push_back(LineSeries{.label = n == in.orders.front() ? "nΩ (n = " + orders + ")" : "",
                                     .x = {lo, hi},
                                     .y = {n * lo, n * hi},
                                     .colour = palette::vermillion,
                                     .width_scale = 0.5,
                                     .style = LineStyle::dotted,
                                     .data_label = name,
                                     .in_data = true});
    }
    ax.x.min = lo;
    ax.x.max = hi;
  }
  if (in.columns.empty()) {
    ax.x.min = 0.0;
    ax.x.max = 1.0;
    ax.series.push_back(TextAnnotation{.text = "the ramp spans too few forcing periods for a short-time spectrum",
                                       .x = 0.5,
                                       .y = 0.0,
                                       .dx_pt = 0,
                                       .dy_pt = 0,
                                       .anchor = Anchor::centre,
                                       .colour = palette::dark_grey,
                                       .size_scale = 1.0});
  }
  ax.y.min = -top;
  ax.y.max = top;
  fig.axes.push_back(std::move(ax));
  return fig;
}

namespace {

std::string drop_suffix(const DropInput& in) {
  return "Ω = " + format_omega(in.omega) + ", drop at τ = " + decimal_text(std::round(in.tau_drop * 10) / 10);
}

// "settled: full backward whirl, whirl at ω/ω_n = −1.23" (the settled state and the whirl frequency, when known).
std::string settled_text(const DropInput& in) {
  std::string s = in.settled.empty() ? "" : "settled: " + in.settled;
  if (std::isfinite(in.whirl_frequency))
    s += std::string(s.empty() ? "" : ", ") +
         "whirl at ω/ω_n = " + decimal_text(std::round(in.whirl_frequency * 1000) / 1000);
  return s;
}

}  // namespace

Figure drop_orbit_figure(const DropInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.height_pt = fig.width_pt * (preset == Preset::journal_page ? 0.6 : 0.85);
  fig.title = resolve_title(in.title, in.controller.label + ": drop orbit, " + drop_suffix(in), preset);
  Axes ax = orbit_plane_axes(in.pole_face, in.clearance);
  ax.title = settled_text(in);
  // The part after the drop in segments, early dark to late light; the levitated part before it grey.
  std::size_t first = 0;
  while (first < in.tau.size() && in.tau[first] < in.tau_drop) ++first;
  if (first > 0)
    ax.series.push_back(LineSeries{.label = "before the drop",
                                   .x = {in.x.begin(), in.x.begin() + static_cast<long>(first)},
                                   .y = {in.y.begin(), in.y.begin() + static_cast<long>(first)},
                                   .colour = palette::grey,
                                   .width_scale = 0.8,
                                   .style = LineStyle::solid,
                                   .data_label = "",
                                   .in_data = true});
  constexpr int segments = 6;
  const std::size_t count = in.tau.size() > first ? in.tau.size() - first : 0;
  for (int s = 0; s < segments && count > 1; ++s) {
    const std::size_t a = first + count * s / segments,
                      b = std::min(in.tau.size() - 1, first + count * (s + 1) / segments);
    if (b <= a) continue;
    const std::string span = "τ " + decimal_text(std::round(in.tau[a])) + "–" + decimal_text(std::round(in.tau[b]));
    ax.series.push_back(LineSeries{.label = span,
                                   .x = {in.x.begin() + static_cast<long>(a), in.x.begin() + static_cast<long>(b) + 1},
                                   .y = {in.y.begin() + static_cast<long>(a), in.y.begin() + static_cast<long>(b) + 1},
                                   .colour = sequential_colour(static_cast<double>(s) / (segments - 1)),
                                   .width_scale = 0.8,
                                   .style = LineStyle::solid,
                                   .data_label = "",
                                   .in_data = true});
  }
  const double extent = 1.08 * std::max(in.pole_face, in.clearance);
  ax.x.min = -extent, ax.x.max = extent, ax.y.min = -extent, ax.y.max = extent;
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure drop_time_figure(const DropInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.rows = 2;
  fig.height_pt = fig.width_pt * 0.8;
  fig.title = resolve_title(in.title, in.controller.label + ": radius and contact force, " + drop_suffix(in), preset);
  if (preset == Preset::screen) fig.height_pt = fig.width_pt * 0.85;
  std::vector<double> r(in.x.size());
  for (std::size_t i = 0; i < in.x.size(); ++i) r[i] = std::hypot(in.x[i], in.y[i]);
  const MarkerLine drop_line{.label = "",
                             .vertical = true,
                             .value = in.tau_drop,
                             .colour = palette::black,
                             .width_scale = 0.8,
                             .style = LineStyle::dotted,
                             .tag = "drop"};
  Axes radius;
  radius.title = "(a) radius" + (settled_text(in).empty() ? std::string() : " — " + settled_text(in));
  radius.x = make_axis("τ", "tau");
  radius.y = make_axis("r/g₀", "r");
  radius.legend.position = LegendPosition::above;  // an in-plot legend would cover the settle before the drop
  radius.series.push_back(clearance_level(in.clearance));
  radius.series.push_back(LineSeries{.label = "r = √(x² + y²)",
                                     .x = in.tau,
                                     .y = r,
                                     .colour = in.controller.colour,
                                     .width_scale = 0.8,
                                     .style = LineStyle::solid,
                                     .data_label = "",
                                     .in_data = true});
  radius.series.push_back(drop_line);
  radius.y.min = 0.0;
  Axes force;
  force.title = "(b) normal contact force";
  force.x = make_axis("τ", "tau");
  force.y = make_axis("K_c·ε", "contact_force");
  force.series.push_back(LineSeries{.label = "",
                                    .x = in.tau,
                                    .y = in.contact_force,
                                    .colour = in.controller.colour,
                                    .width_scale = 0.8,
                                    .style = LineStyle::solid,
                                    .data_label = "contact force",
                                    .in_data = true});
  force.series.push_back(drop_line);
  force.y.min = 0.0;
  if (!in.tau.empty()) radius.x.min = force.x.min = in.tau.front(), radius.x.max = force.x.max = in.tau.back();
  fig.axes.push_back(std::move(radius));
  fig.axes.push_back(std::move(force));
  return fig;
}

}  // namespace whirl
