#include "figure/diff_figure.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "figure/builders.hpp"
#include "figure/naming.hpp"

namespace whirl {

Figure bifurcation_overlay_figure(const BifurcationOverlayInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, in.label + ": bifurcation diagram, old (grey) and new", preset);
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");  // the report's bifurcation axes (figure/bifurcation_figure.cpp)
  ax.y = make_axis("x/g₀", "x");
  ax.legend.position = LegendPosition::above;
  double lo = INFINITY, hi = -INFINITY;

  ScatterSeries old_points{.label = in.old_name,
                           .x = {},
                           .y = {},
                           .colour = palette::grey.with_alpha(0.8),
                           .size_scale = 2.8,
                           .shape = MarkerShape::disc,
                           .data_label = "",
                           .in_data = true};
  const OverlayLayer& o = in.old_layer;
  for (std::size_t i = 0; i < std::min(o.omega.size(), o.value.size()); ++i) {
    if (!std::isfinite(o.value[i])) continue;
    old_points.x.push_back(o.omega[i]);
    old_points.y.push_back(o.value[i]);
    lo = std::min(lo, o.value[i]), hi = std::max(hi, o.value[i]);
  }
  ax.series.push_back(std::move(old_points));

  // The new side is drawn smaller on top: an unchanged point is a coloured dot in a grey ring, a moved one
  // leaves its grey disc bare.
  std::map<int, std::pair<ResponseClass, ScatterSeries>> layers;  // by class_rank
  const OverlayLayer& n = in.new_layer;
  const std::size_t count = std::min({n.omega.size(), n.value.size(), n.response_class.size()});
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(n.value[i])) continue;
    auto& [cls, layer] = layers[class_rank(n.response_class[i])];
    cls = n.response_class[i];
    layer.x.push_back(n.omega[i]);
    layer.y.push_back(n.value[i]);
    lo = std::min(lo, n.value[i]), hi = std::max(hi, n.value[i]);
  }
  for (auto& [rank, entry] : layers) {
    auto& [cls, layer] = entry;
    layer.label = in.new_name + ": " + cls.label();
    layer.colour = class_colour(cls);
    layer.size_scale = 1.5;
    ax.series.push_back(std::move(layer));
  }
  if (!(hi >= lo)) lo = -0.5, hi = 0.5;
  const double pad = 0.06 * std::max(hi - lo, 1e-3);
  ax.y.min = lo - pad, ax.y.max = hi + pad;

  // New speeds without section points (struck the stator) as a rug along the bottom, one sweep step wide.
  std::vector<double> speeds(n.omega.begin(), n.omega.begin() + static_cast<std::ptrdiff_t>(count));
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
  double step = 0.0;
  for (std::size_t i = 1; i < speeds.size(); ++i)
    if (const double d = speeds[i] - speeds[i - 1]; d > 1e-12 && (step == 0.0 || d < step)) step = d;
  if (step == 0.0) step = 0.01;
  std::map<int, RectSeries> rugs;  // by class_rank
  const double y0 = *ax.y.min, y1 = *ax.y.min + 0.035 * (*ax.y.max - *ax.y.min);
  for (std::size_t i = 0; i < count; ++i) {
    if (std::isfinite(n.value[i])) continue;
    RectSeries& rug = rugs[class_rank(n.response_class[i])];
    rug.label = in.new_name + ": " + n.response_class[i].label() + " (no section points)";
    rug.rects.push_back({n.omega[i] - 0.5 * step, n.omega[i] + 0.5 * step, y0, y1, class_colour(n.response_class[i])});
  }
  for (auto& [rank, rug] : rugs) ax.series.push_back(std::move(rug));
  if (o.onset)
    ax.series.push_back(MarkerLine{.label = "old onset " + format_omega(std::round(*o.onset * 1000) / 1000),
                                   .vertical = true,
                                   .value = *o.onset,
                                   .colour = palette::grey,
                                   .width_scale = 1.2,
                                   .style = LineStyle::dotted,
                                   .tag = ""});
  if (n.onset)
    ax.series.push_back(MarkerLine{.label = "new onset " + format_omega(std::round(*n.onset * 1000) / 1000),
                                   .vertical = true,
                                   .value = *n.onset,
                                   .colour = palette::black,
                                   .width_scale = 0.8,
                                   .style = LineStyle::dashed,
                                   .tag = ""});
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
