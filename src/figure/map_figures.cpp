// The regime map over Ω × parameter: cells by class (runs along Ω merged), onset curves, Mathieu region.
#include "figure/map_figures.hpp"

#include <cmath>
#include <map>

#include "base/number_text.hpp"
#include "figure/builders.hpp"

namespace whirl {

Figure regime_map_figure(const RegimeMapInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title,
                            in.controller.label + ": regimes over Ω × " + in.param_label +
                                (in.direction ? std::string(" (") + to_string(*in.direction) + " sweeps)" : ""),
                            preset);
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");
  ax.y = make_axis(in.param_label, in.param_key);
  ax.legend.position = LegendPosition::above;
  const std::size_t nx = in.omega.size(), ny = in.values.size();
  const std::vector<double> xe = cell_edges(in.omega), ye = cell_edges(in.values);

  // One series per class, in the canonical legend order; equal neighbours along Ω merge into one rectangle.
  std::map<int, RectSeries> by_class;  // by class_rank
  for (std::size_t j = 0; j < ny; ++j) {
    std::size_t i = 0;
    while (i < nx) {
      const ResponseClass& cls = in.response_class[j * nx + i];
      const std::size_t start = i;
      while (i < nx && in.response_class[j * nx + i] == cls) ++i;
      RectSeries& series = by_class[class_rank(cls)];
      series.label = cls.kind == ResponseKind::struck_stator ? "struck the stator" : cls.label();
      series.rects.push_back({xe[start], xe[i], ye[j], ye[j + 1], class_colour(cls)});
    }
  }
  for (auto& [rank, series] : by_class) ax.series.push_back(std::move(series));

  if (!in.mathieu_unstable.empty()) {
    RectSeries tongues{.label = "Mathieu-unstable (contact-free)", .rects = {}};
    const Colour shade = palette::yellow.with_alpha(0.5);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx;) {
        if (!in.mathieu_unstable[j * nx + i]) {
          ++i;
          continue;
        }
        const std::size_t start = i;
        while (i < nx && in.mathieu_unstable[j * nx + i]) ++i;
        tongues.rects.push_back({xe[start], xe[i], ye[j], ye[j + 1], shade});
      }
    if (!tongues.rects.empty()) ax.series.push_back(std::move(tongues));
  }

  if (!in.natural_frequency.empty()) {
    LineSeries natural{.label = "√(gain − 1 − α/2)",
                       .x = in.natural_frequency,
                       .y = in.values,
                       .colour = palette::sky_blue,
                       .width_scale = 1.8,
                       .style = LineStyle::dash_dot,
                       .data_label = "natural_frequency",
                       .in_data = true};
    ax.series.push_back(std::move(natural));
  }
  for (const MapOnsetCurve& curve : in.onsets) {
    // A white casing under the black line keeps it readable over any class colour.
    ax.series.push_back(LineSeries{.label = "",
                                   .x = curve.onset,
                                   .y = curve.value,
                                   .colour = palette::white,
                                   .width_scale = 3.2,
                                   .style = LineStyle::solid,
                                   .data_label = "",
                                   .in_data = false});
    ax.series.push_back(LineSeries{.label = std::string("onset, ") + to_string(curve.direction) + " sweep",
                                   .x = curve.onset,
                                   .y = curve.value,
                                   .colour = palette::black,
                                   .width_scale = 1.6,
                                   .style = curve.direction == Direction::up ? LineStyle::solid : LineStyle::dashed,
                                   .data_label = std::string("onset_") + to_string(curve.direction),
                                   .in_data = true});
  }
  if (in.study_value) {
    ax.series.push_back(MarkerLine{.label = "",
                                   .vertical = false,
                                   .value = *in.study_value,
                                   .colour = palette::white,
                                   .width_scale = 3.0,
                                   .style = LineStyle::solid,
                                   .tag = ""});  // casing
    ax.series.push_back(MarkerLine{.label = "",
                                   .vertical = false,
                                   .value = *in.study_value,
                                   // black on white-dashed cells: the controller's colour vanishes over its own
                                   // period-1 cells
                                   .colour = palette::black,
                                   .width_scale = 1.3,
                                   .style = LineStyle::dash_dot,
                                   .tag = "study " + in.param_label + " = " + decimal_text(*in.study_value)});
  }
  if (!xe.empty()) ax.x.min = xe.front(), ax.x.max = xe.back();
  if (!ye.empty()) ax.y.min = ye.front(), ax.y.max = ye.back();
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
