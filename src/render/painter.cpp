#include "render/painter.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "render/dense_layer.hpp"

namespace whirl {
namespace {

void set_colour(cairo_t* cr, const Colour& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void set_line(cairo_t* cr, double width, LineStyle style) {
  cairo_set_line_width(cr, width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (style == LineStyle::dashed) {
    double d[] = {3.6 * std::max(0.6, width), 2.2 * std::max(0.6, width)};
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_dash(cr, d, 2, 0);
  } else if (style == LineStyle::dash_dot) {
    double d[] = {4.0 * std::max(0.6, width), 1.6 * std::max(0.6, width), 0.01, 1.6 * std::max(0.6, width)};
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_dash(cr, d, 4, 0);
  } else if (style == LineStyle::dotted) {
    double d[] = {0.01, 2.0 * std::max(0.6, width)};
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_dash(cr, d, 2, 0);
  } else {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

bool usable(const AxesLayout& L, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  if (L.xscale == AxisScale::log && x <= 0) return false;
  if (L.yscale == AxisScale::log && y <= 0) return false;
  return true;
}

struct Painter {
  cairo_t* cr;
  const Figure& fig;
  TextEngine& text;
  const PaintOptions& opt;
  LayoutMetrics m;

  void polyline(const AxesLayout& L, const std::vector<double>& x, const std::vector<double>& y) {
    bool pen = false;
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
      if (!usable(L, x[i], y[i])) {
        pen = false;  // NaN breaks the line
        continue;
      }
      if (pen)
        cairo_line_to(cr, L.px(x[i]), L.py(y[i]));
      else
        cairo_move_to(cr, L.px(x[i]), L.py(y[i]));
      pen = true;
    }
  }

  // One marker's path centred at (x, y), r its half-size in points.
  void marker_path(MarkerShape shape, double x, double y, double r) {
    switch (shape) {
      case MarkerShape::disc:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi);
        break;
      case MarkerShape::square: cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r); break;
      case MarkerShape::diamond:
        cairo_move_to(cr, x, y - 1.3 * r), cairo_line_to(cr, x + 1.3 * r, y), cairo_line_to(cr, x, y + 1.3 * r);
        cairo_line_to(cr, x - 1.3 * r, y), cairo_close_path(cr);
        break;
      case MarkerShape::triangle:
        cairo_move_to(cr, x, y - 1.2 * r), cairo_line_to(cr, x + 1.15 * r, y + 0.9 * r);
        cairo_line_to(cr, x - 1.15 * r, y + 0.9 * r), cairo_close_path(cr);
        break;
    }
  }

  void scatter_vector(const AxesLayout& L, const ScatterSeries& s) {
    double r = 0.5 * fig.style.marker_size * s.size_scale;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!usable(L, s.x[i], s.y[i])) continue;
      marker_path(s.shape, L.px(s.x[i]), L.py(s.y[i]), r);
    }
    set_colour(cr, s.colour);
    cairo_fill(cr);
  }

  void series(const AxesLayout& L, const Series& any) {
    const Style& st = fig.style;
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, LineSeries>) {
            polyline(L, s.x, s.y);
            set_colour(cr, s.colour);
            set_line(cr, st.line_width * s.width_scale, s.style);
            cairo_stroke(cr);
          } else if constexpr (std::is_same_v<T, ScatterSeries>) {
            scatter_vector(L, s);
          } else if constexpr (std::is_same_v<T, BandSeries>) {
            std::size_t n = std::min({s.x.size(), s.y_low.size(), s.y_high.size()});
            for (std::size_t i = 0; i < n; ++i) {
              if (i == 0)
                cairo_move_to(cr, L.px(s.x[i]), L.py(s.y_high[i]));
              else
                cairo_line_to(cr, L.px(s.x[i]), L.py(s.y_high[i]));
            }
            for (std::size_t i = n; i-- > 0;) cairo_line_to(cr, L.px(s.x[i]), L.py(s.y_low[i]));
            cairo_close_path(cr);
            set_colour(cr, s.colour);
            cairo_fill(cr);
          } else if constexpr (std::is_same_v<T, RectSeries>) {
            // Runs of one colour are filled as one path: adjacent cells then show no antialiasing seams.
            for (std::size_t i = 0; i < s.rects.size();) {
              std::size_t j = i;
              for (; j < s.rects.size() && s.rects[j].colour == s.rects[i].colour; ++j) {
                const Rect& r = s.rects[j];
                double x0 = L.px(r.x0), x1 = L.px(r.x1), y0 = L.py(r.y0), y1 = L.py(r.y1);
                cairo_rectangle(cr, std::min(x0, x1), std::min(y0, y1), std::fabs(x1 - x0), std::fabs(y1 - y0));
              }
              set_colour(cr, s.rects[i].colour);
              cairo_fill(cr);
              i = j;
            }
          } else if constexpr (std::is_same_v<T, CircleSeries>) {
            // An ellipse in points when the aspect is not equal; a circle when it is.
            double cx = L.px(s.cx), cy = L.py(s.cy);
            double rx = std::fabs(L.px(s.cx + s.r) - cx), ry = std::fabs(L.py(s.cy + s.r) - cy);
            cairo_save(cr);
            cairo_translate(cr, cx, cy);
            cairo_scale(cr, rx, ry);
            cairo_new_sub_path(cr);
            cairo_arc(cr, 0, 0, 1, 0, 2 * std::numbers::pi);
            cairo_restore(cr);
            if (s.fill) {
              set_colour(cr, *s.fill);
              cairo_fill_preserve(cr);
            }
            set_colour(cr, s.colour);
            set_line(cr, st.line_width * s.width_scale, s.style);
            cairo_stroke(cr);
          } else if constexpr (std::is_same_v<T, MarkerLine>) {
            if (s.vertical) {
              cairo_move_to(cr, L.px(s.value), L.plot.y);
              cairo_line_to(cr, L.px(s.value), L.plot.y + L.plot.h);
            } else {
              cairo_move_to(cr, L.plot.x, L.py(s.value));
              cairo_line_to(cr, L.plot.x + L.plot.w, L.py(s.value));
            }
            set_colour(cr, s.colour);
            set_line(cr, st.line_width * s.width_scale, s.style);
            cairo_stroke(cr);
          }
        },
        any);
  }

  // A marker line's tag on a translucent white backdrop, so it reads over dark data (black struck cells,
  // dense scatter) as well as over white.
  void marker_tag(const std::string& tag, double x, double y, Anchor anchor) {
    const double size = 0.85 * m.fs;
    const TextMetrics t = text.measure(tag, size);
    const bool right = anchor == Anchor::top_right || anchor == Anchor::bottom_right;
    const bool top = anchor == Anchor::top_left || anchor == Anchor::top_right;
    const double pad = 0.2 * size;
    const double left = right ? x - t.width : x, baseline = top ? y + t.height : y;
    cairo_save(cr);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
    cairo_rectangle(cr, left - pad, baseline - t.height - pad, t.width + 2 * pad, t.height + 2 * pad + 0.25 * size);
    cairo_fill(cr);
    cairo_restore(cr);
    text.draw(tag, x, y, size, anchor, palette::dark_grey);
  }

  // Tags of marker lines and text annotations: drawn after the data, not clipped to the plot.
  void overlay(const AxesLayout& L, const Series& any) {
    if (const auto* s = std::get_if<MarkerLine>(&any); s && !s->tag.empty()) {
      if (s->vertical) {
        // A line in the right half is tagged on its left, so the tag never runs into the frame.
        const bool left = L.px(s->value) > L.plot.x + 0.5 * L.plot.w;
        marker_tag(s->tag, L.px(s->value) + (left ? -0.3 : 0.3) * m.fs, L.plot.y + 0.35 * m.fs,
                   left ? Anchor::top_right : Anchor::top_left);
      } else
        marker_tag(s->tag, L.plot.x + L.plot.w - 0.35 * m.fs, L.py(s->value) - 0.3 * m.fs, Anchor::bottom_right);
    } else if (const auto* t = std::get_if<TextAnnotation>(&any)) {
      if (!usable(L, t->x, t->y)) return;
      text.draw(t->text, L.px(t->x) + t->dx_pt, L.py(t->y) - t->dy_pt, m.fs * t->size_scale, t->anchor, t->colour);
    }
  }

  void legend_key(const Series& any, double x, double y) {
    const double w = m.key_width;
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, LineSeries> || std::is_same_v<T, CircleSeries> ||
                        std::is_same_v<T, MarkerLine>) {
            cairo_move_to(cr, x, y);
            cairo_line_to(cr, x + w, y);
            set_colour(cr, s.colour);
            set_line(cr, fig.style.line_width * std::max(1.0, s.width_scale), s.style);
            cairo_stroke(cr);
          } else if constexpr (std::is_same_v<T, ScatterSeries>) {
            marker_path(s.shape, x + w / 2, y, 0.22 * m.fs);
            set_colour(cr, s.colour.with_alpha(1));
            cairo_fill(cr);
          } else if constexpr (std::is_same_v<T, RectSeries> || std::is_same_v<T, BandSeries>) {
            Colour c = palette::grey;
            if constexpr (std::is_same_v<T, RectSeries>) {
              if (!s.rects.empty()) c = s.rects.front().colour;
            } else {
              c = s.colour;
            }
            cairo_rectangle(cr, x + 0.15 * w, y - 0.32 * m.fs, 0.7 * w, 0.64 * m.fs);
            set_colour(cr, c);
            cairo_fill(cr);
          }
        },
        any);
  }

  void legend(const Axes& ax, const AxesLayout& L) {
    if (L.legend.empty()) return;
    const double kw = m.key_width, gap = m.key_gap, row_h = m.legend_row;
    if (ax.legend.position == LegendPosition::above) {
      std::size_t box = 0;
      for (const auto& row : L.legend_rows)
        for (std::size_t idx : row) {
          const auto& e = L.legend[idx];
          const Box& b = L.legend_boxes[box++];
          const double y = b.y + 0.5 * b.h;
          legend_key(ax.series[e.series], b.x, y);
          text.draw(e.label, b.x + kw + gap, y, m.tick_fs, Anchor::centre_left, palette::black);
        }
      return;
    }
    const Box& box = L.legend_boxes.front();
    const double bx = box.x, by = box.y;
    cairo_rectangle(cr, box.x, box.y, box.w, box.h);
    set_colour(cr, palette::white.with_alpha(0.88));
    cairo_fill_preserve(cr);
    set_colour(cr, palette::light_grey);
    set_line(cr, 0.5 * fig.style.axis_width, LineStyle::solid);
    cairo_stroke(cr);
    double y = by + 0.5 * m.frame_tb + 0.5 * row_h;
    for (const auto& e : L.legend) {
      legend_key(ax.series[e.series], bx + m.frame_left, y);
      text.draw(e.label, bx + m.frame_left + kw + gap, y, m.tick_fs, Anchor::centre_left, palette::black);
      y += row_h;
    }
  }

  void axes(const Axes& ax, const AxesLayout& L) {
    const Box& p = L.plot;
    const Style& st = fig.style;
    // Grid under the data.
    set_line(cr, 0.5 * st.axis_width, LineStyle::solid);
    set_colour(cr, rgb_hex(0xE4E4E4));
    if (ax.x.grid)
      for (const auto& t : L.xticks) cairo_move_to(cr, L.px(t.value), p.y), cairo_line_to(cr, L.px(t.value), p.y + p.h);
    if (ax.y.grid)
      for (const auto& t : L.yticks) cairo_move_to(cr, p.x, L.py(t.value)), cairo_line_to(cr, p.x + p.w, L.py(t.value));
    cairo_stroke(cr);

    cairo_save(cr);
    cairo_rectangle(cr, p.x, p.y, p.w, p.h);
    cairo_clip(cr);
    std::unique_ptr<DenseLayer> layer;
    for (const auto& s : ax.series) {
      const auto* sc = std::get_if<ScatterSeries>(&s);
      bool dense = sc && std::min(sc->x.size(), sc->y.size()) > opt.raster_threshold;
      if (dense) {
        if (!layer) layer = std::make_unique<DenseLayer>(L, opt.raster_px_per_pt);
        layer->add(*sc, st.marker_size * sc->size_scale);
        continue;
      }
      if (layer) layer->paint(cr), layer.reset();  // keep the drawing order
      series(L, s);
    }
    if (layer) layer->paint(cr);
    cairo_restore(cr);
    for (const auto& s : ax.series) overlay(L, s);

    // Frame and outward ticks on the bottom and left.
    set_colour(cr, palette::black);
    set_line(cr, st.axis_width, LineStyle::solid);
    cairo_rectangle(cr, p.x, p.y, p.w, p.h);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
    for (const auto& t : L.xticks) {
      double x = L.px(t.value);
      if (x < p.x - 0.01 || x > p.x + p.w + 0.01) continue;
      cairo_move_to(cr, x, p.y + p.h);
      cairo_line_to(cr, x, p.y + p.h + m.tick);
    }
    for (const auto& t : L.yticks) {
      double y = L.py(t.value);
      if (y < p.y - 0.01 || y > p.y + p.h + 0.01) continue;
      cairo_move_to(cr, p.x, y);
      cairo_line_to(cr, p.x - m.tick, y);
    }
    cairo_stroke(cr);
    for (std::size_t i = 0; i < L.xtick_boxes.size(); ++i)
      text.draw(L.xticks[i].label, L.px(L.xticks[i].value), L.xtick_boxes[i].y, m.tick_fs, Anchor::top_centre,
                palette::black);
    for (std::size_t i = 0; i < L.ytick_boxes.size(); ++i)
      text.draw(L.yticks[i].label, p.x - m.tick - m.pad, L.py(L.yticks[i].value), m.tick_fs, Anchor::centre_right,
                palette::black);

    if (!ax.x.label.empty()) {
      double y = p.y + p.h + m.tick + m.pad + (ax.x.tick_labels ? m.digit_h : 0) + m.label_gap;
      text.draw(ax.x.label, p.x + p.w / 2, y, m.label_fs, Anchor::top_centre, palette::black);
    }
    if (!ax.y.label.empty()) {
      double w = 0;
      for (const auto& b : L.ytick_boxes) w = std::max(w, b.w);
      double x = p.x - m.tick - m.pad - w - m.label_gap;
      // A label longer than the plot is tall (a short column figure, a label with its unit) is drawn up to a fifth
      // smaller, then moved to stay inside the figure, then made smaller still: it is never cut off.
      double fs = m.label_fs, length = text.measure(ax.y.label, fs).width;
      if (length > p.h) {
        fs = std::max(0.8 * fs, fs * p.h / length);
        length = text.measure(ax.y.label, fs).width;
      }
      const double margin = 0.25 * m.fs, room = fig.height_pt - 2 * margin;
      if (length > room) {
        fs *= room / length;
        length = room;
      }
      const double centre = std::clamp(p.y + p.h / 2, margin + length / 2, fig.height_pt - margin - length / 2);
      // Rotated −90°: the label's "bottom" faces right, towards the tick labels.
      text.draw(ax.y.label, x, centre, fs, Anchor::bottom_centre, palette::black, -90);
    }
    if (!ax.title.empty())
      text.draw(ax.title, p.x, p.y - (L.legend_rows.empty() ? 0 : (p.y - L.legend_top)) - 0.55 * m.fs,
                m.title_fs * 0.95, Anchor::bottom_left, palette::black);
    legend(ax, L);
  }
};

}  // namespace

void paint_figure(cairo_t* cr, const Figure& fig, TextEngine& text, const PaintOptions& options) {
  FigureLayout layout = layout_figure(fig, text);
  cairo_rectangle(cr, 0, 0, fig.width_pt, fig.height_pt);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill(cr);
  Painter painter{cr, fig, text, options, LayoutMetrics(fig.style)};
  for (std::size_t i = 0; i < fig.axes.size(); ++i) painter.axes(fig.axes[i], layout.axes[i]);
  if (!fig.title.empty())
    text.draw(fig.title, fig.width_pt / 2, layout.title_baseline, painter.m.title_fs, Anchor::bottom_centre,
              palette::black);
}

}  // namespace whirl
