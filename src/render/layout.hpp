// Where everything of a 2D figure goes, in points (y down): plot boxes from measured tick labels, the
// ticks chosen for each axis length, and the boxes of every tick label (tests check they never overlap).
#pragma once

#include <string>
#include <vector>

#include "figure/figure.hpp"
#include "render/text.hpp"

namespace whirl {

struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  bool intersects(const Box& o) const { return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h; }
};

struct LegendEntry {
  std::size_t series;  // index into Axes::series
  std::string label;
};

struct AxesLayout {
  Box plot;
  Extent xlim, ylim;
  std::vector<Tick> xticks, yticks;
  std::vector<Box> xtick_boxes, ytick_boxes;  // label boxes, same order as the ticks
  std::vector<LegendEntry> legend;
  std::vector<std::vector<std::size_t>> legend_rows;  // "above" legends: entries per row
  double legend_top = 0;                              // y of the first legend row ("above")
  // Where the legend is drawn: one box per entry ("above"), or the one framed box (inside positions).
  std::vector<Box> legend_boxes;

  // Data to points.
  double px(double v) const;
  double py(double v) const;
  AxisScale xscale = AxisScale::linear, yscale = AxisScale::linear;
};

struct FigureLayout {
  std::vector<AxesLayout> axes;
  double title_baseline = 0;
};

// Sizes derived from the figure's style, shared by layout and painter.
struct Metrics {
  double fs, tick_fs, label_fs, title_fs, pad, tick;
  explicit Metrics(const Style& s);
};

FigureLayout layout_figure(const Figure& fig, TextEngine& text);
// Measures with a scratch Cairo context (the same font options as every output).
FigureLayout layout_figure(const Figure& fig);

}  // namespace whirl
