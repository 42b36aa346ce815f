// Power spectrum (dB against ω/ω_n, labelled peaks) and full spectrum (forward right, backward left).
#include <algorithm>
#include <cmath>

#include "figure/builders.hpp"
#include "figure/naming.hpp"
#include "figure/plot_layout.hpp"
#include "figure/ticks.hpp"

namespace whirl {
namespace {

struct Window {
  double lo, hi;
};

// The plot box the layout (figure/plot_layout.hpp) gives the figure's one panel with these limits: the labels are
// placed in its points.
Box plot_box(const Figure& fig, const Axes& ax, Window w, double y_lo, double y_hi) {
  Figure probe = fig;
  Axes& frame = probe.axes.emplace_back();
  frame.title = ax.title, frame.x = ax.x, frame.y = ax.y, frame.legend = ax.legend;
  frame.x.min = w.lo, frame.x.max = w.hi, frame.y.min = y_lo, frame.y.max = y_hi;
  return estimated_layout(probe).axes.front().plot;
}

// Adds the spectrum line, the peak markers and their labels, staggered upward where neighbours collide.
void add_spectrum(Axes& ax, const SpectrumInput& in, Window w, const Figure& fig) {
  const double font_size = fig.style.font_size;
  LineSeries line{.label = "",
                  .x = {},
                  .y = {},
                  .colour = in.controller.colour,
                  .width_scale = 0.9,
                  .style = LineStyle::solid,
                  .data_label = "spectrum (clamped at the plot floor)",
                  .in_data = true};
  double top = -INFINITY;
  std::size_t n = std::min(in.frequency.size(), in.power_db.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (in.frequency[i] < w.lo || in.frequency[i] > w.hi) continue;
    line.x.push_back(in.frequency[i]);
    line.y.push_back(in.power_db[i]);
    if (std::isfinite(in.power_db[i])) top = std::max(top, in.power_db[i]);
  }
  std::vector<SpectrumPeak> peaks;
  for (const auto& p : in.peaks)
    if (p.frequency >= w.lo && p.frequency <= w.hi) peaks.push_back(p), top = std::max(top, p.power_db);
  if (!std::isfinite(top)) top = 0;
  double floor = top - in.dynamic_range_db;
  for (double& v : line.y)
    if (!std::isfinite(v) || v < floor) v = floor;  // clamp so -inf (exact zeros) stays on the plot
  ax.series.push_back(std::move(line));

  // Label placement in the plot's points: tallest peaks first, each label as low as it can sit above
  // its own peak without touching a placed label or another peak's spike; a raised label gets a leader.
  const double span0 = top - floor;
  double y_hi = top + 0.12 * span0;  // provisional upper limit; refined below
  std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.power_db > b.power_db; });
  struct Placed {
    double x0, x1, y0, y1;
  };
  std::vector<Placed> boxes;
  std::vector<TextAnnotation> labels;
  std::vector<LineSeries> leaders;
  ScatterSeries dots{.label = "",
                     .x = {},
                     .y = {},
                     .colour = palette::black,
                     .size_scale = 1.8,
                     .shape = MarkerShape::disc,
                     .data_label = "labelled peaks",
                     .in_data = true};
  const double text_h = 0.9 * 0.73 * font_size;
  double label_top = top;
  for (int pass = 0; pass < 2; ++pass) {
    boxes.clear(), labels.clear(), leaders.clear(), dots.x.clear(), dots.y.clear();
    const Box plot = plot_box(fig, ax, w, floor, y_hi);
    double pt_per_db = plot.h / (y_hi - floor), pt_per_f = plot.w / (w.hi - w.lo);
    label_top = top;
    for (const auto& p : peaks) {
      double cx = (p.frequency - w.lo) * pt_per_f, py = (p.power_db - floor) * pt_per_db;
      double half = 0.5 * estimate_text_width(p.label, 0.9 * font_size) + 1.0;
      double y0 = py + 3;
      auto collides = [&](double y) {
        for (const auto& b : boxes)
          if (cx - half < b.x1 && cx + half > b.x0 && y < b.y1 + 1.5 && y + text_h > b.y0 - 1.5) return true;
        for (const auto& q : peaks) {
          if (&q == &p) continue;
          double qx = (q.frequency - w.lo) * pt_per_f, qy = (q.power_db - floor) * pt_per_db;
          if (qx > cx - half - 1.5 && qx < cx + half + 1.5 && y < qy + 2) return true;
        }
        return false;
      };
      while (collides(y0)) y0 += 0.25 * text_h;
      boxes.push_back({cx - half, cx + half, y0, y0 + text_h});
      dots.x.push_back(p.frequency), dots.y.push_back(p.power_db);
      double label_db = floor + y0 / pt_per_db;
      // A typeset minus, not a hyphen, for backward-whirl multiples ("−7Ω/5").
      const std::string text = p.label.starts_with("-") ? "−" + p.label.substr(1) : p.label;
      labels.push_back(TextAnnotation{.text = text,
                                      .x = p.frequency,
                                      .y = label_db,
                                      .dx_pt = 0,
                                      .dy_pt = 0,
                                      .anchor = Anchor::bottom_centre,
                                      .colour = palette::black,
                                      .size_scale = 0.9});
      if (y0 - py > 1.5 * text_h + 3)
        leaders.push_back(LineSeries{.label = "",
                                     .x = {p.frequency, p.frequency},
                                     .y = {p.power_db + 2 / pt_per_db, label_db - 1.5 / pt_per_db},
                                     .colour = palette::grey,
                                     .width_scale = 0.5,
                                     .style = LineStyle::solid,
                                     .data_label = "",
                                     .in_data = false});
      label_top = std::max(label_top, floor + (y0 + text_h + 4) / pt_per_db);
    }
    y_hi = std::max(top + 0.05 * span0, label_top);
  }
  for (auto& l : leaders) ax.series.push_back(std::move(l));
  if (!dots.x.empty()) ax.series.push_back(std::move(dots));
  for (auto& l : labels) ax.series.push_back(std::move(l));
  ax.y.min = floor;
  ax.y.max = y_hi;
  ax.x.min = w.lo, ax.x.max = w.hi;
}

double default_max_frequency(const SpectrumInput& in) {
  double data_max = 0;
  for (double f : in.frequency) data_max = std::max(data_max, std::fabs(f));
  if (in.max_frequency) return *in.max_frequency;
  double want = in.omega > 0 ? 5 * in.omega : data_max;
  // Wide enough for the last labelled peak and its label.
  for (const auto& p : in.peaks) want = std::max(want, 1.08 * std::fabs(p.frequency));
  return data_max > 0 ? std::min(want, data_max) : want;
}

}  // namespace

Figure spectrum_figure(const SpectrumInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title =
      resolve_title(in.title, in.controller.label + ": power spectrum of x, Ω = " + format_omega(in.omega), preset);
  Axes ax;
  ax.x = make_axis("ω/ω_n", "frequency");
  ax.y = make_axis("power (dB re g₀²)", "power_db");
  add_spectrum(ax, in, {0, default_max_frequency(in)}, fig);
  fig.axes.push_back(std::move(ax));
  return fig;
}

Figure full_spectrum_figure(const SpectrumInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title =
      resolve_title(in.title, in.controller.label + ": full spectrum of x + iy, Ω = " + format_omega(in.omega), preset);
  Axes ax;
  ax.x = make_axis("ω/ω_n   (backward whirl < 0 < forward whirl)", "frequency");
  ax.y = make_axis("power (dB re g₀²)", "power_db");
  double fmax = default_max_frequency(in);
  add_spectrum(ax, in, {-fmax, fmax}, fig);
  ax.series.insert(ax.series.begin(), MarkerLine{.label = "",
                                                 .vertical = true,
                                                 .value = 0,
                                                 .colour = palette::grey,
                                                 .width_scale = 0.6,
                                                 .style = LineStyle::solid,
                                                 .tag = ""});
  double y_top = *ax.y.max;
  ax.series.push_back(TextAnnotation{.text = "backward whirl",
                                     .x = -fmax,
                                     .y = y_top,
                                     .dx_pt = 4,
                                     .dy_pt = -4,
                                     .anchor = Anchor::top_left,
                                     .colour = palette::dark_grey,
                                     .size_scale = 0.9});
  ax.series.push_back(TextAnnotation{.text = "forward whirl",
                                     .x = fmax,
                                     .y = y_top,
                                     .dx_pt = -4,
                                     .dy_pt = -4,
                                     .anchor = Anchor::top_right,
                                     .colour = palette::dark_grey,
                                     .size_scale = 0.9});
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
