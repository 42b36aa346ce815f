// A 2D figure as plain data: a Figure holds Axes panels, each with series drawn in order.
// Builders (builders.hpp) fill these; renderers (src/render) turn them into pixels. No drawing here.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "figure/palette.hpp"

namespace whirl {

enum class LineStyle { solid, dashed, dotted, dash_dot };
enum class MarkerShape { square, disc, triangle, diamond };
enum class AxisScale { linear, log };
// Where a text's reference point sits on the text box.
enum class Anchor {
  bottom_centre,
  top_centre,
  centre_left,
  centre_right,
  centre,
  bottom_left,
  bottom_right,
  top_left,
  top_right
};
enum class LegendPosition { none, upper_right, upper_left, lower_right, lower_left, above };

// How one controller looks in every figure: the study's label, and by its place in the study a colour plus
// a second channel (dash and marker), so that figures survive grey-scale printing and colour-blind readers.
struct ControllerLook {
  std::string label = "PD";  // the study's [controller.NAME] label: every title and legend says this
  Colour colour = palette::blue;
  LineStyle line = LineStyle::solid;
  MarkerShape marker = MarkerShape::disc;
};
// The look of the index-th controller of a study (study order): colours cycle after six, dashes and
// markers after four, so neighbours in the study differ in both channels.
ControllerLook controller_look(std::size_t index, std::string label);

// Widths and sizes of series are multiples of the figure's Style, so a preset restyles a built figure.
struct LineSeries {
  std::string label;  // legend text (markup); empty: not in the legend
  std::vector<double> x, y;
  Colour colour = palette::black;
  double width_scale = 1.0;
  LineStyle style = LineStyle::solid;
  std::string data_label;  // its name in the figure's data file when it has no legend label
  bool in_data = true;     // false: drawing only (a leader, a hatch), left out of the data file
};

// Thousands to millions of points; renderers rasterise large ones (see RenderOptions::raster_threshold).
struct ScatterSeries {
  std::string label;
  std::vector<double> x, y;
  Colour colour = palette::black;
  double size_scale = 1.0;
  MarkerShape shape = MarkerShape::disc;
  std::string data_label;  // its name in the figure's data file when it has no legend label
  bool in_data = true;
};

// The area between y_low and y_high over x.
struct BandSeries {
  std::string label;
  std::vector<double> x, y_low, y_high;
  Colour colour = palette::grey;
};

// Axis-aligned filled rectangles in data units (regime strips, stability-chart cells).
struct Rect {
  double x0, x1, y0, y1;
  Colour colour;
};
struct RectSeries {
  std::string label;
  std::vector<Rect> rects;
};

// A circle in data units (clearance, pole face); needs an equal-aspect Axes to look round.
struct CircleSeries {
  std::string label;
  double cx = 0, cy = 0, r = 1;
  Colour colour = palette::black;
  double width_scale = 1.0;
  LineStyle style = LineStyle::solid;
  std::optional<Colour> fill;
};

// A line across the whole plot at x = value (vertical) or y = value (horizontal), with an optional tag.
struct MarkerLine {
  std::string label;  // legend text
  bool vertical = true;
  double value = 0;
  Colour colour = palette::black;
  double width_scale = 1.0;
  LineStyle style = LineStyle::dashed;
  std::string tag;  // drawn next to the line, at the top (vertical) or right end (horizontal)
};

// Text at a data position, shifted by an offset in points (+dy is up).
struct TextAnnotation {
  std::string text;  // markup: ω_n, 10^3, x_{max}
  double x = 0, y = 0;
  double dx_pt = 0, dy_pt = 0;
  Anchor anchor = Anchor::bottom_centre;
  Colour colour = palette::black;
  double size_scale = 1.0;
};

using Series =
    std::variant<LineSeries, ScatterSeries, BandSeries, RectSeries, CircleSeries, MarkerLine, TextAnnotation>;

struct Tick {
  double value;
  std::string label;
};

struct Axis {
  std::string label;  // markup, e.g. "Ω", "ω/ω_n", "x′"
  std::string key;    // CSV column name, e.g. "omega"
  AxisScale scale = AxisScale::linear;
  std::optional<double> min, max;  // unset: from the data
  std::vector<Tick> ticks;         // empty: nice ticks chosen by the renderer for the axis length
  bool tick_labels = true;
  bool grid = false;
};

inline Axis make_axis(std::string label, std::string key, bool tick_labels = true) {
  Axis a;
  a.label = std::move(label), a.key = std::move(key), a.tick_labels = tick_labels;
  return a;
}

struct Legend {
  LegendPosition position = LegendPosition::none;
  bool reversed = false;  // list entries last series first (layers drawn in reverse of reading order)
};

struct Axes {
  std::string title;  // panel title above the plot (markup); the Figure title sits above all panels
  Axis x, y;
  bool aspect_equal = false;  // one data unit is the same length on both axes
  Legend legend;
  std::vector<Series> series;
};

// Sizes in points; a preset sets them together.
struct Style {
  std::string font_family = "DejaVu Sans";
  double font_size = 10;    // tick labels and legend; axis labels the same, titles 1.15×
  double line_width = 1.0;  // data lines
  double axis_width = 0.8;  // frame and ticks
  double tick_length = 3.5;
  double marker_size = 1.6;  // scatter marker diameter
};

enum class Preset { screen, journal_column, journal_page };

// Journal presets leave titles to the caption, keep legends off the data and rasterise at ≥ 300 dpi.
constexpr bool is_journal(Preset preset) { return preset != Preset::screen; }
constexpr double journal_min_dpi = 300;

struct Figure {
  double width_pt = 480, height_pt = 320;
  std::string title;  // markup; empty for journal presets (the caption carries it)
  Style style;
  int rows = 1, cols = 1;  // panel grid; axes in row-major order
  std::vector<Axes> axes;
};

// Sets size, font size and line widths together: screen 480×320 pt, 10 pt text, 1 pt lines;
// journal-column 3.5 in × 2.5 in, 8 pt text, 0.5 pt frame and 0.75 pt data lines; journal-page 7.16 in wide.
void apply_preset(Figure& fig, Preset preset);
Figure make_figure(Preset preset = Preset::screen);
std::optional<Preset> preset_from_name(const std::string& name);  // "screen", "journal-column", "journal-page"

// The data extent of the series in an Axes along x (or y), ignoring marker lines and text;
// nullopt when there is nothing finite to show.
struct Extent {
  double lo, hi;
};

// Edges of the cells centred on increasing grid values (a speed grid, a map's parameter values): half-way
// between neighbours, the outer cells mirrored, so each value sits in the middle of its cell. A single value v
// gets the cell v ± 0.01·max(|v|, 1): narrow enough to read as one value, wide enough for its axis to have
// ticks. For every chart coloured cell by cell (waterfall, Mathieu chart, maps, basin charts).
std::vector<double> cell_edges(const std::vector<double>& centres);

// The limits a renderer uses: the set ones, else the data extent padded by 4 % (log: in decades).
Extent resolved_limits(const Axes& axes, bool along_x);

// A zoomed panel's legend lists only what it shows: clears the legend label of every line, scatter, band, rectangle
// set and marker line of which nothing lies inside its Axes' limits (resolved_limits). The series stays, named in
// the figure's data by its former label.
void drop_hidden_legend_entries(Figure& fig);

// Panel labels on a multi-panel figure: each panel's title starts with (a), (b), … in row-major order (a title that
// already starts with "(" is kept). A single-panel figure is left alone.
void label_panels(Figure& fig);

}  // namespace whirl
