// A 3D figure as PNG: the renderer's RGBA image under Cairo-drawn ticks, labels and title.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "figure/camera.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "render/png_resolution.hpp"
#include "render/renderer3d.hpp"
#include "render/text.hpp"

namespace whirl {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

Vec3 along(const Scene3D& s, int axis, double box_coordinate) {
  Vec3 p = s.axes[static_cast<std::size_t>(axis)].edge;
  (axis == 0 ? p.x : axis == 1 ? p.y : p.z) = box_coordinate;
  return p;
}

double box_size(const Scene3D& s, int axis) { return axis == 0 ? s.size.x : axis == 1 ? s.size.y : s.size.z; }

// Ticks, tick labels and the axis label of one axis, placed outward from the box's projected centre.
void draw_axis(cairo_t* cr, TextEngine& text, const Scene3D& s, int axis) {
  const Axis3D& a = s.axes[static_cast<std::size_t>(axis)];
  const double W = s.width_pt, H = s.height_pt, fs = s.style.font_size;
  auto p0 = project(s.camera, along(s, axis, 0), W, H);
  auto p1 = project(s.camera, along(s, axis, box_size(s, axis)), W, H);
  auto centre = project(s.camera, {s.size.x / 2, s.size.y / 2, s.size.z / 2}, W, H);
  if (!p0 || !p1 || !centre) return;
  double ex = p1->x - p0->x, ey = p1->y - p0->y, len = std::hypot(ex, ey);
  if (len < 1e-6) return;
  double nx = -ey / len, ny = ex / len;  // normal to the projected edge, pointing away from the box
  double mx = 0.5 * (p0->x + p1->x), my = 0.5 * (p0->y + p1->y);
  if (nx * (mx - centre->x) + ny * (my - centre->y) < 0) nx = -nx, ny = -ny;
  Anchor anchor = std::fabs(nx) > std::fabs(ny) ? (nx > 0 ? Anchor::centre_left : Anchor::centre_right)
                                                : (ny > 0 ? Anchor::top_centre : Anchor::bottom_centre);
  const double tick = s.style.tick_length, gap = 0.35 * fs;
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_line_width(cr, s.style.axis_width);
  double widest = 0;
  for (const auto& t : a.ticks) {
    auto p = project(s.camera, along(s, axis, to_box(a, box_size(s, axis), t.value)), W, H);
    if (!p) continue;
    cairo_move_to(cr, p->x, p->y);
    cairo_line_to(cr, p->x + nx * tick, p->y + ny * tick);
    cairo_stroke(cr);
    text.draw(t.label, p->x + nx * (tick + gap), p->y + ny * (tick + gap), 0.92 * fs, anchor, palette::black);
    widest = std::max(widest, std::fabs(nx) > std::fabs(ny) ? text.measure(t.label, 0.92 * fs).width : 0.73 * fs);
  }
  // The label's centre sits half its own extent (along the normal) beyond the tick labels, so a long label
  // ("y/g₀") never runs back over them, and stays inside the figure.
  const auto size = text.measure(a.label, fs);
  const double off = tick + gap + widest + 0.5 * fs + 0.5 * (std::fabs(nx) * size.width + std::fabs(ny) * 0.73 * fs);
  const double cx = std::clamp(mx + nx * off, 0.5 * size.width + 1, W - 0.5 * size.width - 1);
  const double cy = std::clamp(my + ny * off, 0.5 * fs + 1, H - 0.5 * fs - 1);
  text.draw(a.label, cx, cy, fs, Anchor::centre, palette::black);
}

// The colour bar at the right edge: a stack of thin bands of the sequential map, ticks and labels right of it.
void draw_colour_bar(cairo_t* cr, TextEngine& text, const Scene3D& s) {
  const ColourBar& bar = s.colour_bar;
  if (!bar.shown || !(bar.max > bar.min)) return;
  const double W = s.width_pt, H = s.height_pt, fs = s.style.font_size;
  const double widest = [&] {
    double w = 0;
    for (const auto& t : bar.ticks) w = std::max(w, text.measure(t.label, 0.92 * fs).width);
    return w;
  }();
  const double bw = 0.7 * fs, x0 = W - widest - bw - 1.2 * fs, y0 = 0.22 * H, y1 = 0.78 * H;
  constexpr int steps = 64;
  for (int k = 0; k < steps; ++k) {
    const Colour c = sequential_colour((k + 0.5) / steps);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    const double top = y1 - (k + 1.0) / steps * (y1 - y0);
    cairo_rectangle(cr, x0, top, bw, (y1 - y0) / steps + 0.05);  // overlap: no seams between bands
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_line_width(cr, s.style.axis_width);
  cairo_rectangle(cr, x0, y0, bw, y1 - y0);
  cairo_stroke(cr);
  for (const auto& t : bar.ticks) {
    const double y = y1 - (t.value - bar.min) / (bar.max - bar.min) * (y1 - y0);
    cairo_move_to(cr, x0 + bw, y);
    cairo_line_to(cr, x0 + bw + s.style.tick_length, y);
    cairo_stroke(cr);
    text.draw(t.label, x0 + bw + s.style.tick_length + 0.3 * fs, y, 0.92 * fs, Anchor::centre_left, palette::black);
  }
  text.draw(bar.label, x0 + bw / 2, y0 - 0.5 * fs, 0.92 * fs, Anchor::bottom_centre, palette::black);
}

}  // namespace

ScenePng render_scene_png(const Scene3D& scene, Renderer3D& renderer, double dpi) {
  double scale = dpi / 72.0;
  int w = std::max(1, static_cast<int>(std::lround(scene.width_pt * scale)));
  int h = std::max(1, static_cast<int>(std::lround(scene.height_pt * scale)));
  Render3DResult r = renderer.render(scene, w, h);
  if (!r.ok()) return {"", r.reason};
  if (r.image.width != w || r.image.height != h) return {"", renderer.name() + ": image of the wrong size"};

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = &r.image.pixels[(static_cast<std::size_t>(y) * w + x) * 4];
      std::uint32_t a = p[3];
      auto pm = [a](std::uint32_t c) { return c * a / 255; };  // Cairo wants premultiplied ARGB
      row[x] = (a << 24) | (pm(p[0]) << 16) | (pm(p[1]) << 8) | pm(p[2]);
    }
  }
  cairo_surface_mark_dirty(surface);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  TextEngine text(cr, scene.style.font_family, false);
  for (int axis = 0; axis < 3; ++axis) draw_axis(cr, text, scene, axis);
  draw_colour_bar(cr, text, scene);
  if (!scene.note.empty())
    text.draw(scene.note, 0.5 * scene.style.font_size, scene.height_pt - 0.4 * scene.style.font_size,
              0.85 * scene.style.font_size, Anchor::bottom_left, palette::dark_grey);
  if (!scene.title.empty())
    text.draw(scene.title, scene.width_pt / 2, 0.45 * scene.style.font_size + 0.82 * scene.style.font_size * 1.12,
              scene.style.font_size * 1.12, Anchor::bottom_centre, palette::black);
  cairo_destroy(cr);
  std::string png;
  cairo_status_t status = cairo_surface_write_to_png_stream(surface, append_to_string, &png);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) return {"", std::string("PNG encoding: ") + cairo_status_to_string(status)};
  return {with_png_resolution(std::move(png), dpi), ""};
}

std::string save_scene_png(const Scene3D& scene, Renderer3D& renderer, const std::string& path, double dpi) {
  ScenePng out = render_scene_png(scene, renderer, dpi);
  if (!out.ok()) return out.reason;
  write_output_file(path, out.png);  // a failed write is an I/O failure (OutputError), not a missing figure
  return "";
}

}  // namespace whirl
