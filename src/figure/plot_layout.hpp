// Where everything of a 2D figure goes, in points (y down): plot boxes from measured tick labels, the ticks
// chosen for each axis length, and the boxes of every tick label and legend entry. One computation for the
// renderer (render/layout.hpp measures text with Cairo) and for builders that place labels in points before
// anything is drawn (they measure with estimate_text_width), so both use the same margins and sizes.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "figure/figure.hpp"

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

// Every size of the layout and the painter, derived from the figure's style: text sizes, gaps, the tick length
// and the legend's key, row and spacing. Both read them from here, so a legend is drawn where it was laid out.
struct LayoutMetrics {
  double fs;          // the style's font size: legend keys, gaps and margins are multiples of it
  double tick_fs;     // tick labels and legend text
  double label_fs;    // axis labels
  double title_fs;    // the figure's title (panel titles 0.95 of it)
  double pad;         // between a tick and its label
  double tick;        // tick length
  double digit_h;     // the height of a tick label's digits
  double label_gap;   // between the tick labels and the axis label
  double key_width;   // a legend entry's key (line, marker or swatch)
  double key_gap;     // between a key and its text
  double entry_gap;   // between entries of an "above" legend's row
  double legend_row;  // a legend row's height
  double frame_left;  // a framed legend: from its frame to the keys
  double frame_tb;    // a framed legend: the padding above its first and below its last row, together
  explicit LayoutMetrics(const Style& s);
};

// The advance width in points of markup text at a font size.
using TextWidth = std::function<double(std::string_view markup, double font_size)>;

FigureLayout layout_figure(const Figure& fig, const TextWidth& text_width);

// The layout with estimated text widths (estimate_text_width): the plot boxes a builder can place labels in
// before the figure is drawn. Its margins differ from the drawn ones only by the tick labels' measured widths.
FigureLayout estimated_layout(const Figure& fig);

}  // namespace whirl
