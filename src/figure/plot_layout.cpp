#include "figure/plot_layout.hpp"

#include <algorithm>
#include <cmath>

#include "figure/ticks.hpp"

namespace whirl {

LayoutMetrics::LayoutMetrics(const Style& s)
    : fs(s.font_size),
      tick_fs(s.font_size * 0.92),
      label_fs(s.font_size),
      title_fs(s.font_size * 1.12),
      pad(s.font_size * 0.35),
      tick(s.tick_length),
      digit_h(0.73 * tick_fs),
      label_gap(1.6 * pad),
      key_width(1.6 * fs),
      key_gap(0.4 * fs),
      entry_gap(1.2 * fs),
      legend_row(1.35 * fs),
      frame_left(0.5 * fs),
      frame_tb(0.35 * fs) {}

namespace {

double transform(double v, AxisScale s) { return s == AxisScale::log ? std::log10(v) : v; }

std::string series_label(const Series& s) {
  return std::visit(
      [](const auto& v) -> std::string {
        if constexpr (requires { v.label; }) return v.label;
        return "";
      },
      s);
}

}  // namespace

double AxesLayout::px(double v) const {
  double a = transform(xlim.lo, xscale), b = transform(xlim.hi, xscale);
  return plot.x + (transform(v, xscale) - a) / (b - a) * plot.w;
}

double AxesLayout::py(double v) const {
  double a = transform(ylim.lo, yscale), b = transform(ylim.hi, yscale);
  return plot.y + plot.h - (transform(v, yscale) - a) / (b - a) * plot.h;
}

namespace {

// Key + gap + text + the gap to the next entry, for the horizontal "above" flow.
std::vector<std::vector<std::size_t>> flow_rows(const std::vector<LegendEntry>& entries, const TextWidth& text_width,
                                                const LayoutMetrics& m, double width) {
  std::vector<std::vector<std::size_t>> rows;
  double x = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    double w = m.key_width + m.key_gap + text_width(entries[i].label, m.tick_fs) + m.entry_gap;
    if (rows.empty() || (x + w > width && !rows.back().empty())) rows.emplace_back(), x = 0;
    rows.back().push_back(i);
    x += w;
  }
  return rows;
}

void layout_axes(const Figure& fig, const Axes& ax, Box cell, const TextWidth& text_width, AxesLayout& out,
                 double left_override, double right_override) {
  const LayoutMetrics m(fig.style);
  out.xscale = ax.x.scale, out.yscale = ax.y.scale;
  out.xlim = resolved_limits(ax, true);
  out.ylim = resolved_limits(ax, false);
  out.legend.clear();
  for (std::size_t i = 0; i < ax.series.size(); ++i) {
    std::string label = series_label(ax.series[i]);
    if (!label.empty() && ax.legend.position != LegendPosition::none) out.legend.push_back({i, label});
  }
  if (ax.legend.reversed) std::reverse(out.legend.begin(), out.legend.end());
  const double digit_h = m.digit_h;
  double top = 0.7 * m.fs;
  if (!ax.title.empty()) top += 1.5 * m.title_fs;
  double bottom = m.tick + m.pad + (ax.x.tick_labels ? digit_h : 0) +
                  (ax.x.label.empty() ? 0 : m.label_gap + 1.05 * m.label_fs) + 0.45 * m.fs;
  // Pass 1 with an estimated left margin; pass 2 with the measured one (legend rows depend on the width).
  double left = left_override > 0 ? left_override : 3.5 * m.fs;
  double legend_left = cell.x + left;
  double right = 0.9 * m.fs;
  for (int pass = 0; pass < 2; ++pass) {
    double width = cell.w - left - right;
    out.legend_rows.clear();
    double legend_h = 0;
    if (ax.legend.position == LegendPosition::above && !out.legend.empty()) {
      out.legend_rows = flow_rows(out.legend, text_width, m, width);
      legend_h = static_cast<double>(out.legend_rows.size()) * m.legend_row + 0.2 * m.fs;
    }
    out.legend_top = cell.y + top;
    double height = cell.h - top - legend_h - bottom;
    out.plot = {cell.x + left, cell.y + top + legend_h, width, std::max(10.0, height)};
    legend_left = out.plot.x;  // before an equal aspect narrows the plot: the legend rows were flowed for it

    auto height_of = [&](const std::string&) { return digit_h; };
    if (!ax.y.ticks.empty())
      out.yticks = ax.y.ticks;
    else
      out.yticks = fit_ticks(out.ylim.lo, out.ylim.hi, ax.y.scale, out.plot.h, height_of, 1.6 * m.fs);
    double ylabel_w = 0;
    if (ax.y.tick_labels)
      for (const auto& t : out.yticks) ylabel_w = std::max(ylabel_w, text_width(t.label, m.tick_fs));
    double need_left =
        m.tick + m.pad + ylabel_w + (ax.y.label.empty() ? 0 : m.label_gap + 1.0 * m.label_fs) + 0.35 * m.fs;
    if (left_override <= 0) left = need_left;

    // Equal aspect: shrink the plot box along the longer side, centred.
    if (ax.aspect_equal) {
      double ux = (transform(out.xlim.hi, ax.x.scale) - transform(out.xlim.lo, ax.x.scale)) / out.plot.w;
      double uy = (transform(out.ylim.hi, ax.y.scale) - transform(out.ylim.lo, ax.y.scale)) / out.plot.h;
      if (ux > uy) {
        double h = out.plot.h * uy / ux;
        out.plot.y += 0.5 * (out.plot.h - h), out.plot.h = h;
      } else {
        double w = out.plot.w * ux / uy;
        out.plot.x += 0.5 * (out.plot.w - w), out.plot.w = w;
      }
      if (!ax.y.ticks.empty())
        out.yticks = ax.y.ticks;
      else
        out.yticks = fit_ticks(out.ylim.lo, out.ylim.hi, ax.y.scale, out.plot.h, height_of, 1.6 * m.fs);
    }
    auto width_of = [&](const std::string& s) { return text_width(s, m.tick_fs); };
    if (!ax.x.ticks.empty())
      out.xticks = ax.x.ticks;
    else
      out.xticks = fit_ticks(out.xlim.lo, out.xlim.hi, ax.x.scale, out.plot.w, width_of, 1.1 * m.fs);
    // A last tick label at the right edge must not be clipped by the figure.
    if (ax.x.tick_labels && !out.xticks.empty()) {
      double plot_right = out.plot.x + out.plot.w;
      double need =
          0.5 * width_of(out.xticks.back().label) + 0.25 * m.fs - (plot_right - out.px(out.xticks.back().value));
      right = std::max(0.9 * m.fs, need);
    }
    if (right_override > 0) right = right_override;
  }
  // Legend boxes, as the painter draws them.
  out.legend_boxes.clear();
  if (!out.legend.empty()) {
    const double kw = m.key_width, gap = m.key_gap, row_h = m.legend_row;
    if (ax.legend.position == LegendPosition::above) {
      double y = out.legend_top + 0.55 * m.fs;
      for (const auto& row : out.legend_rows) {
        double x = legend_left;
        for (std::size_t idx : row) {
          const double w = kw + gap + text_width(out.legend[idx].label, m.tick_fs);
          out.legend_boxes.push_back({x, y - 0.5 * m.fs, w, m.fs});
          x += w + m.entry_gap;
        }
        y += row_h;
      }
    } else {
      double tw = 0;
      for (const auto& e : out.legend) tw = std::max(tw, text_width(e.label, m.tick_fs));
      const double bw = m.frame_left + kw + gap + tw + 0.6 * m.fs;
      const double bh = static_cast<double>(out.legend.size()) * row_h + m.frame_tb;
      const double inset = 0.5 * m.fs;
      const LegendPosition p = ax.legend.position;
      const bool at_right = p == LegendPosition::upper_right || p == LegendPosition::lower_right;
      const bool at_top = p == LegendPosition::upper_right || p == LegendPosition::upper_left;
      out.legend_boxes.push_back({at_right ? out.plot.x + out.plot.w - inset - bw : out.plot.x + inset,
                                  at_top ? out.plot.y + inset : out.plot.y + out.plot.h - inset - bh, bw, bh});
    }
  }
  // Boxes of the tick labels, as the painter draws them.
  out.xtick_boxes.clear();
  out.ytick_boxes.clear();
  if (ax.x.tick_labels)
    for (const auto& t : out.xticks) {
      double w = text_width(t.label, m.tick_fs);
      out.xtick_boxes.push_back({out.px(t.value) - w / 2, out.plot.y + out.plot.h + m.tick + m.pad, w, digit_h});
    }
  if (ax.y.tick_labels)
    for (const auto& t : out.yticks) {
      double w = text_width(t.label, m.tick_fs);
      out.ytick_boxes.push_back({out.plot.x - m.tick - m.pad - w, out.py(t.value) - digit_h / 2, w, digit_h});
    }
}

}  // namespace

FigureLayout layout_figure(const Figure& fig, const TextWidth& text_width) {
  const LayoutMetrics m(fig.style);
  FigureLayout layout;
  double title_h = fig.title.empty() ? 0.3 * m.fs : 1.9 * m.title_fs;
  layout.title_baseline = 0.45 * m.title_fs + 0.73 * m.title_fs;
  int rows = std::max(1, fig.rows), cols = std::max(1, fig.cols);
  double cw = fig.width_pt / cols, ch = (fig.height_pt - title_h) / rows;
  layout.axes.resize(fig.axes.size());
  auto cell_of = [&](std::size_t i) {
    int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    return Box{c * cw, title_h + r * ch, cw, ch};
  };
  for (std::size_t i = 0; i < fig.axes.size(); ++i)
    layout_axes(fig, fig.axes[i], cell_of(i), text_width, layout.axes[i], 0, 0);
  // Panels in one column share their left edge (stacked diagrams on one speed axis line up).
  if (rows > 1) {
    for (int c = 0; c < cols; ++c) {
      double left = 0, right = 0;
      for (std::size_t i = static_cast<std::size_t>(c); i < fig.axes.size(); i += static_cast<std::size_t>(cols)) {
        Box cell = cell_of(i);
        const Box& p = layout.axes[i].plot;
        left = std::max(left, p.x - cell.x);
        right = std::max(right, cell.x + cell.w - (p.x + p.w));
      }
      for (std::size_t i = static_cast<std::size_t>(c); i < fig.axes.size(); i += static_cast<std::size_t>(cols))
        if (!fig.axes[i].aspect_equal)
          layout_axes(fig, fig.axes[i], cell_of(i), text_width, layout.axes[i], left, right);
    }
  }
  return layout;
}

FigureLayout estimated_layout(const Figure& fig) {
  return layout_figure(fig, [](std::string_view markup, double size) { return estimate_text_width(markup, size); });
}

}  // namespace whirl
