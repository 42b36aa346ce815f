// Bifurcation diagrams: section points against Ω, one scatter layer per response class.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "figure/builders.hpp"
#include "figure/naming.hpp"

namespace whirl {

std::string controller_display_name(const std::string& controller) {
  if (controller == "pd-mean") return "PD (mean gain)";
  std::string s = controller;
  if (s.size() <= 4) std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

std::string resolve_title(const std::string& given, const std::string& fallback) {
  if (given == "-") return "";
  return given.empty() ? fallback : given;
}

int class_rank(const std::string& c) {
  if (c.rfind("period-", 0) == 0) {
    int n = std::atoi(c.c_str() + 7);
    return n > 0 ? n : 99;
  }
  if (c == "quasi-periodic") return 100;
  if (c == "chaotic") return 101;
  if (c == "struck-stator") return 102;
  if (c == "diverged") return 103;
  return 200;
}

namespace {

// Smallest positive gap between distinct speeds: the width of one sweep step.
double grid_step(std::vector<double> omega) {
  std::sort(omega.begin(), omega.end());
  double step = 0;
  for (std::size_t i = 1; i < omega.size(); ++i) {
    double d = omega[i] - omega[i - 1];
    if (d > 1e-12 && (step == 0 || d < step)) step = d;
  }
  return step > 0 ? step : 0.01;
}

Axes bifurcation_axes(const BifurcationInput& in) {
  Axes ax;
  ax.x = make_axis("Ω", "omega");
  bool is_y = in.coordinate == "y";
  ax.y = make_axis(is_y ? "y" : "x", is_y ? "y" : "x");
  ax.legend.position = LegendPosition::above;

  std::map<std::pair<int, std::string>, ScatterSeries> layers;
  std::vector<double> no_points;  // speeds of struck or diverged runs without section points
  double lo = INFINITY, hi = -INFINITY;
  std::size_t n = std::min({in.omega.size(), in.value.size(), in.response_class.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& c = in.response_class[i];
    if (in.zoom && (in.omega[i] < in.zoom->lo || in.omega[i] > in.zoom->hi)) continue;
    if (!std::isfinite(in.value[i])) {
      no_points.push_back(in.omega[i]);
      continue;
    }
    auto& layer = layers[{class_rank(c), c}];
    layer.x.push_back(in.omega[i]);
    layer.y.push_back(in.value[i]);
    lo = std::min(lo, in.value[i]), hi = std::max(hi, in.value[i]);
  }
  std::size_t total = 0;
  for (auto& [key, layer] : layers) total += layer.x.size();
  double size = total > 50000 ? 0.7 : total > 5000 ? 0.9 : 1.2;
  for (auto& [key, layer] : layers) {
    layer.label = key.second;
    layer.colour = class_colour(key.second);
    layer.size_scale = size;
    layer.shape = total > 5000 ? MarkerShape::square : MarkerShape::disc;
    ax.series.push_back(std::move(layer));
  }
  for (const auto& branch : in.unstable) {
    LineSeries line{.label = branch.label, .x = branch.omega, .y = branch.value, .colour = palette::dark_grey,
                    .width_scale = 0.9, .style = LineStyle::dashed};
    for (double v : branch.value)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    ax.series.push_back(std::move(line));
  }
  if (!(hi >= lo)) lo = -0.5, hi = 0.5;
  double pad = 0.06 * std::max(hi - lo, 1e-3);
  ax.y.min = lo - pad, ax.y.max = hi + pad;

  // Runs that struck the stator (or diverged) leave no section points: mark them as a rug along the bottom.
  if (!no_points.empty()) {
    double step = grid_step(in.omega);
    std::map<std::string, RectSeries> rugs;
    double y0 = *ax.y.min, y1 = *ax.y.min + 0.035 * (*ax.y.max - *ax.y.min);
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(in.value[i])) continue;
      if (in.zoom && (in.omega[i] < in.zoom->lo || in.omega[i] > in.zoom->hi)) continue;
      auto& rug = rugs[in.response_class[i]];
      rug.label = in.response_class[i];
      Colour col = class_colour(in.response_class[i]);
      if (!rug.rects.empty() && std::fabs(rug.rects.back().x1 - (in.omega[i] - 0.5 * step)) < 1e-9) {
        rug.rects.back().x1 = in.omega[i] + 0.5 * step;
      } else if (rug.rects.empty() || in.omega[i] + 0.5 * step > rug.rects.back().x1 + 1e-9) {
        rug.rects.push_back({in.omega[i] - 0.5 * step, in.omega[i] + 0.5 * step, y0, y1, col});
      }
    }
    for (auto& [name, rug] : rugs) ax.series.push_back(std::move(rug));
  }

  if (in.zoom) ax.x.min = in.zoom->lo, ax.x.max = in.zoom->hi;
  if (in.onset && (!in.zoom || (*in.onset >= in.zoom->lo && *in.onset <= in.zoom->hi))) {
    ax.series.push_back(MarkerLine{.label = "",
                                   .vertical = true,
                                   .value = *in.onset,
                                   .colour = palette::dark_grey,
                                   .width_scale = 0.8,
                                   .style = LineStyle::dashed,
                                   .tag = "onset " + format_omega(std::round(*in.onset * 1000) / 1000)});
  }
  return ax;
}

}  // namespace

Figure bifurcation_figure(const BifurcationInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, controller_display_name(in.controller) + ": bifurcation diagram (" +
                                          (in.coordinate == "y" ? "y" : "x") + " at the section)");
  fig.axes.push_back(bifurcation_axes(in));
  return fig;
}

Figure comparison_bifurcation_figure(const std::vector<BifurcationInput>& ins, Preset preset) {
  Figure fig;
  fig.rows = std::max<int>(1, static_cast<int>(ins.size()));
  apply_preset(fig, preset);
  if (fig.rows > 1) fig.height_pt *= 0.7;  // stacked panels need less height each
  fig.title = resolve_title(ins.empty() ? "" : ins.front().title, "Bifurcation diagrams on one speed axis");
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& in : ins)
    for (double w : in.omega) lo = std::min(lo, w), hi = std::max(hi, w);
  for (std::size_t i = 0; i < ins.size(); ++i) {
    Axes ax = bifurcation_axes(ins[i]);
    ax.title = controller_display_name(ins[i].controller);
    if (!ins[i].zoom && hi > lo) ax.x.min = lo, ax.x.max = hi;
    if (i + 1 < ins.size()) ax.x.tick_labels = false, ax.x.label.clear();
    fig.axes.push_back(std::move(ax));
  }
  return fig;
}

}  // namespace whirl
