// The full-spectrum waterfall as a 2D colour map: Ω across, signed ω/ω_n up (forward whirl above zero,
// backward below), power in a few colour levels — the vector companion of the 3D cascade.
#include <algorithm>
#include <cmath>
#include <map>

#include "figure/builders.hpp"
#include "figure/naming.hpp"
#include "figure/spectrum_grid.hpp"
#include "figure/ticks.hpp"

namespace whirl {
Figure waterfall_figure(const WaterfallInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title = resolve_title(in.title, in.controller.label + ": full-spectrum waterfall of x + iy", preset);
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");
  ax.y = make_axis("ω/ω_n, backward < 0 < forward", "frequency");
  ax.legend.position = LegendPosition::above;

  const SpectrumLevels power = spectrum_levels(in.slices, in.dynamic_range_db);
  const double floor = power.floor;
  double fmax = in.max_frequency ? *in.max_frequency : trimmed_max_frequency(in.slices, power, in.dynamic_range_db);
  if (!(fmax > 0)) fmax = 1;

  // Levels: level k covers [floor + k·step, floor + (k+1)·step); one legend entry each, top level first.
  const int levels = std::max(2, in.levels);
  const double step = in.dynamic_range_db / levels;
  auto level_of = [&](double db) {
    return std::clamp(static_cast<int>(std::floor((db - floor) / step)), 0, levels - 1);
  };
  auto colour_of = [&](int k) { return sequential_colour((k + 0.5) / levels); };
  const std::size_t bins = std::clamp<std::size_t>(in.bins, 8, 600);
  const FrequencyCells cells{.lo = -fmax, .width = 2 * fmax / static_cast<double>(bins), .count = bins};
  std::vector<double> speeds;
  for (const auto& sl : in.slices) speeds.push_back(sl.omega);
  const std::vector<double> edges = cell_edges(speeds);

  std::vector<RectSeries> by_level(static_cast<std::size_t>(levels));
  RectSeries struck{.label = "", .rects = {}};
  std::vector<LineSeries> hatches;
  for (std::size_t j = 0; j < in.slices.size(); ++j) {
    const auto& sl = in.slices[j];
    const double x0 = edges[j], x1 = edges[j + 1];
    if (sl.frequency.empty()) {
      struck.rects.push_back({x0, x1, -fmax, fmax, palette::light_grey});
      // Hatched, so a struck speed is told from a quiet one in grey scale too.
      for (int h = 0; h <= 8; ++h) {
        const double y = -fmax + 2 * fmax * h / 8.0;
        hatches.push_back(LineSeries{.label = "",
                                     .x = {x0, x1},
                                     .y = {y, y + 0.25 * fmax},
                                     .colour = palette::dark_grey,
                                     .width_scale = 0.4,
                                     .style = LineStyle::solid,
                                     .data_label = "",
                                     .in_data = false});
      }
      continue;
    }
    const std::vector<double> pooled = max_pooled(sl, cells, -fmax, fmax);
    // Runs of one level along ω are one rectangle: far fewer shapes in the PDF and SVG.
    for (std::size_t b = 0; b < bins;) {
      const int k = level_of(std::isfinite(pooled[b]) ? pooled[b] : floor);
      std::size_t e = b + 1;
      while (e < bins && level_of(std::isfinite(pooled[e]) ? pooled[e] : floor) == k) ++e;
      by_level[static_cast<std::size_t>(k)].rects.push_back({x0, x1, -fmax + static_cast<double>(b) * cells.width,
                                                             -fmax + static_cast<double>(e) * cells.width,
                                                             colour_of(k)});
      b = e;
    }
  }
  // Drawn lowest level first; the legend (reversed) then reads from the loudest level down.
  for (int k = 0; k < levels; ++k) {
    RectSeries& s = by_level[static_cast<std::size_t>(k)];
    const double lo = floor + k * step;
    s.label = k + 1 == levels ? "≥ " + format_tick(lo, 0) + " dB re g₀²"  // the spectra's reference, once
                              : format_tick(lo, 0) + " … " + format_tick(lo + step, 0) + " dB";
    if (s.rects.empty())
      s.rects.push_back({edges.empty() ? 0 : edges[0], edges.empty() ? 0 : edges[0], 0, 0, colour_of(k)});
    ax.series.push_back(std::move(s));
  }
  ax.legend.reversed = true;
  if (!struck.rects.empty()) {
    ax.series.insert(ax.series.begin(), RectSeries{.label = "struck stator (no spectrum)", .rects = struck.rects});
    for (auto& h : hatches) ax.series.push_back(std::move(h));
  }
  // ω = ±Ω: the synchronous forward whirl and its backward mirror.
  LineSeries forward{.label = "ω = ±Ω",
                     .x = {},
                     .y = {},
                     .colour = palette::white,
                     .width_scale = 0.8,
                     .style = LineStyle::dashed,
                     .data_label = "",
                     .in_data = false};
  LineSeries backward = forward;  // the same line, once in the legend
  backward.label = "";
  for (const auto& sl : in.slices) forward.x.push_back(sl.omega), forward.y.push_back(sl.omega);
  for (const auto& sl : in.slices) backward.x.push_back(sl.omega), backward.y.push_back(-sl.omega);
  forward.colour = palette::black, backward.colour = palette::black;
  ax.series.push_back(std::move(backward));
  ax.series.push_back(std::move(forward));
  if (!edges.empty()) ax.x.min = edges.front(), ax.x.max = edges.back();
  ax.y.min = -fmax, ax.y.max = fmax;
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
