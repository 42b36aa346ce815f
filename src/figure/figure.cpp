#include "figure/figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace whirl {

void apply_preset(Figure& fig, Preset preset) {
  Style& s = fig.style;
  switch (preset) {
    case Preset::screen:
      fig.width_pt = 480 * fig.cols, fig.height_pt = 320 * fig.rows;
      s.font_size = 10, s.line_width = 1.0, s.axis_width = 0.8, s.tick_length = 3.5, s.marker_size = 1.6;
      break;
    case Preset::journal_column:
      fig.width_pt = 3.5 * 72, fig.height_pt = 2.5 * 72 * fig.rows;
      s.font_size = 8, s.line_width = 0.75, s.axis_width = 0.5, s.tick_length = 2.5, s.marker_size = 1.0;
      break;
    case Preset::journal_page:
      fig.width_pt = 7.16 * 72, fig.height_pt = 3.0 * 72 * fig.rows;
      s.font_size = 8, s.line_width = 0.75, s.axis_width = 0.5, s.tick_length = 2.5, s.marker_size = 1.0;
      break;
  }
}

ControllerLook controller_look(std::size_t index, std::string label) {
  static constexpr LineStyle lines[] = {LineStyle::solid, LineStyle::dashed, LineStyle::dotted, LineStyle::dash_dot};
  static constexpr MarkerShape markers[] = {MarkerShape::disc, MarkerShape::square, MarkerShape::triangle,
                                            MarkerShape::diamond};
  return {std::move(label), controller_colour(index), lines[index % 4], markers[index % 4]};
}

Figure make_figure(Preset preset) {
  Figure fig;
  apply_preset(fig, preset);
  return fig;
}

std::optional<Preset> preset_from_name(const std::string& name) {
  if (name == "screen") return Preset::screen;
  if (name == "journal-column") return Preset::journal_column;
  if (name == "journal-page") return Preset::journal_page;
  return std::nullopt;
}

namespace {

struct Accumulator {
  bool log = false;
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v) || (log && v <= 0)) return;
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void add(const std::vector<double>& vs) {
    for (double v : vs) add(v);
  }
};

std::optional<Extent> data_extent(const Axes& axes, bool along_x) {
  Accumulator acc;
  acc.log = (along_x ? axes.x.scale : axes.y.scale) == AxisScale::log;
  for (const auto& series : axes.series) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, LineSeries> || std::is_same_v<T, ScatterSeries>) {
            acc.add(along_x ? s.x : s.y);
          } else if constexpr (std::is_same_v<T, BandSeries>) {
            if (along_x)
              acc.add(s.x);
            else
              acc.add(s.y_low), acc.add(s.y_high);
          } else if constexpr (std::is_same_v<T, RectSeries>) {
            for (const auto& r : s.rects) {
              acc.add(along_x ? r.x0 : r.y0);
              acc.add(along_x ? r.x1 : r.y1);
            }
          } else if constexpr (std::is_same_v<T, CircleSeries>) {
            double c = along_x ? s.cx : s.cy;
            acc.add(c - s.r), acc.add(c + s.r);
          }
        },
        series);
  }
  if (!(acc.hi >= acc.lo)) return std::nullopt;
  return Extent{acc.lo, acc.hi};
}

}  // namespace

Extent resolved_limits(const Axes& axes, bool along_x) {
  const Axis& axis = along_x ? axes.x : axes.y;
  bool log = axis.scale == AxisScale::log;
  auto extent = data_extent(axes, along_x);
  Extent e = extent.value_or(log ? Extent{1, 10} : Extent{0, 1});
  if (log) e.lo = std::log10(e.lo), e.hi = std::log10(e.hi);
  double span = e.hi - e.lo;
  if (!(span > 0)) span = std::max(1.0, std::fabs(e.lo)) * (log ? 1.0 : 0.1);
  e.lo -= 0.04 * span, e.hi += 0.04 * span;
  if (log) e.lo = std::pow(10.0, e.lo), e.hi = std::pow(10.0, e.hi);
  if (axis.min) e.lo = *axis.min;
  if (axis.max) e.hi = *axis.max;
  if (!(e.hi > e.lo)) e.hi = e.lo + (log ? e.lo * 9 : 1.0);
  return e;
}

namespace {

bool inside(const Extent& e, double v) { return std::isfinite(v) && v >= e.lo && v <= e.hi; }

bool any_point_inside(const std::vector<double>& x, const std::vector<double>& y, const Extent& ex, const Extent& ey) {
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (inside(ex, x[i]) && inside(ey, y[i])) return true;
  return false;
}

// Whether any of the series lies inside the limits (text and circles always count: they carry no legend entry
// a zoom could hide).
bool shows_inside(const Series& series, const Extent& ex, const Extent& ey) {
  if (const auto* l = std::get_if<LineSeries>(&series)) return any_point_inside(l->x, l->y, ex, ey);
  if (const auto* s = std::get_if<ScatterSeries>(&series)) return any_point_inside(s->x, s->y, ex, ey);
  if (const auto* b = std::get_if<BandSeries>(&series)) {
    for (std::size_t i = 0; i < b->x.size(); ++i)
      if (inside(ex, b->x[i]) && b->y_high[i] >= ey.lo && b->y_low[i] <= ey.hi) return true;
    return false;
  }
  if (const auto* r = std::get_if<RectSeries>(&series)) {
    for (const Rect& rect : r->rects)
      if (std::max(rect.x0, rect.x1) >= ex.lo && std::min(rect.x0, rect.x1) <= ex.hi &&
          std::max(rect.y0, rect.y1) >= ey.lo && std::min(rect.y0, rect.y1) <= ey.hi)
        return true;
    return false;
  }
  if (const auto* m = std::get_if<MarkerLine>(&series)) return inside(m->vertical ? ex : ey, m->value);
  return true;
}

}  // namespace

void drop_hidden_legend_entries(Figure& fig) {
  for (Axes& axes : fig.axes) {
    const Extent ex = resolved_limits(axes, true), ey = resolved_limits(axes, false);
    for (Series& series : axes.series) {
      if (shows_inside(series, ex, ey)) continue;
      std::visit(
          [](auto& s) {
            if constexpr (requires { s.data_label; }) {
              if (s.data_label.empty()) s.data_label = s.label;
            }
            if constexpr (requires { s.label; }) s.label.clear();
          },
          series);
    }
  }
}

void label_panels(Figure& fig) {
  if (fig.axes.size() < 2) return;
  for (std::size_t i = 0; i < fig.axes.size(); ++i) {
    std::string& title = fig.axes[i].title;
    if (title.starts_with("(")) continue;
    const std::string label = std::string("(") + static_cast<char>('a' + i % 26) + ")";
    title = title.empty() ? label : label + " " + title;
  }
}

std::vector<double> cell_edges(const std::vector<double>& v) {
  if (v.empty()) return {};
  if (v.size() == 1) {
    const double half = 0.01 * std::max(std::fabs(v[0]), 1.0);
    return {v[0] - half, v[0] + half};
  }
  std::vector<double> e(v.size() + 1);
  for (std::size_t i = 1; i < v.size(); ++i) e[i] = 0.5 * (v[i - 1] + v[i]);
  e.front() = v.front() - (e[1] - v.front());
  e.back() = v.back() + (v.back() - e[v.size() - 1]);
  return e;
}

}  // namespace whirl
