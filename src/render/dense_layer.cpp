#include "render/dense_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace whirl {
namespace {

// Coverage (0..255) of a marker of diameter d px whose centre sits at sub-pixel offset (ox, oy) ∈ {0, ½}
// from a pixel centre, sampled 4×4 per pixel.
struct Stamp {
  int radius;                          // pixels either side of the centre pixel
  std::vector<std::uint8_t> coverage;  // (2 radius + 1)²
};

Stamp make_stamp(double d, MarkerShape shape, double ox, double oy) {
  Stamp st;
  double r = 0.5 * std::max(d, 1.0);
  st.radius = static_cast<int>(std::ceil(r + 0.5));
  int n = 2 * st.radius + 1;
  st.coverage.assign(static_cast<std::size_t>(n * n), 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int hits = 0;
      for (int sj = 0; sj < 4; ++sj)
        for (int si = 0; si < 4; ++si) {
          double x = (i - st.radius) + (si + 0.5) / 4 - 0.5 - ox;
          double y = (j - st.radius) + (sj + 0.5) / 4 - 0.5 - oy;
          bool inside = false;
          switch (shape) {
            case MarkerShape::disc: inside = x * x + y * y <= r * r; break;
            case MarkerShape::square: inside = std::fabs(x) <= r && std::fabs(y) <= r; break;
            case MarkerShape::diamond: inside = std::fabs(x) + std::fabs(y) <= 1.3 * r; break;
            case MarkerShape::triangle:  // apex up (image y grows downward)
              inside = y <= r && y >= -r && std::fabs(x) <= 0.58 * (y + r);
              break;
          }
          hits += inside;
        }
      st.coverage[static_cast<std::size_t>(j * n + i)] = static_cast<std::uint8_t>(std::min(255, hits * 16));
    }
  return st;
}

}  // namespace

DenseLayer::DenseLayer(const AxesLayout& axes, double px_per_pt) : axes_(axes), scale_(px_per_pt) {
  // The layer's origin sits on the device pixel grid so that PNG output maps it 1:1, without resampling.
  ox_ = std::floor(axes.plot.x * scale_) / scale_;
  oy_ = std::floor(axes.plot.y * scale_) / scale_;
  width_ = std::max(1, static_cast<int>(std::ceil((axes.plot.x + axes.plot.w - ox_) * scale_)) + 1);
  height_ = std::max(1, static_cast<int>(std::ceil((axes.plot.y + axes.plot.h - oy_) * scale_)) + 1);
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_);  // starts transparent
}

DenseLayer::~DenseLayer() { cairo_surface_destroy(surface_); }

void DenseLayer::add(const ScatterSeries& s, double marker_size_pt) {
  cairo_surface_flush(surface_);
  auto* data = cairo_image_surface_get_data(surface_);
  int stride = cairo_image_surface_get_stride(surface_);
  double d = marker_size_pt * scale_;
  Stamp stamps[2][2] = {{make_stamp(d, s.shape, 0, 0), make_stamp(d, s.shape, 0.5, 0)},
                        {make_stamp(d, s.shape, 0, 0.5), make_stamp(d, s.shape, 0.5, 0.5)}};
  // Premultiplied source colour, 0..255.
  double a = s.colour.a;
  std::uint32_t sa = static_cast<std::uint32_t>(std::lround(a * 255));
  std::uint32_t sr = static_cast<std::uint32_t>(std::lround(s.colour.r * a * 255));
  std::uint32_t sg = static_cast<std::uint32_t>(std::lround(s.colour.g * a * 255));
  std::uint32_t sb = static_cast<std::uint32_t>(std::lround(s.colour.b * a * 255));
  std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
    if (axes_.xscale == AxisScale::log && s.x[k] <= 0) continue;
    if (axes_.yscale == AxisScale::log && s.y[k] <= 0) continue;
    double fx = (axes_.px(s.x[k]) - ox_) * scale_;
    double fy = (axes_.py(s.y[k]) - oy_) * scale_;
    if (fx < -d || fy < -d || fx > width_ + d || fy > height_ + d) continue;
    // Snap to the nearest half pixel and pick the stamp for that offset.
    double hx = std::floor(fx * 2), hy = std::floor(fy * 2);
    int cx = static_cast<int>(std::floor(hx / 2)), cy = static_cast<int>(std::floor(hy / 2));
    const Stamp& st = stamps[static_cast<int>(hy) & 1][static_cast<int>(hx) & 1];
    int m = 2 * st.radius + 1;
    for (int j = 0; j < m; ++j) {
      int py = cy + j - st.radius;
      if (py < 0 || py >= height_) continue;
      auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(py) * stride);
      for (int i = 0; i < m; ++i) {
        int px = cx + i - st.radius;
        if (px < 0 || px >= width_) continue;
        std::uint32_t c = st.coverage[static_cast<std::size_t>(j * m + i)];
        if (c == 0) continue;
        std::uint32_t dst = row[px];
        std::uint32_t ca = sa * c / 255;  // effective source alpha
        std::uint32_t inv = 255 - ca;
        auto ch = [&](int shift, std::uint32_t src) {
          std::uint32_t dv = (dst >> shift) & 0xff;
          return ((src * c / 255 + dv * inv / 255) & 0xff) << shift;
        };
        row[px] = ch(24, sa) | ch(16, sr) | ch(8, sg) | ch(0, sb);
      }
    }
  }
  cairo_surface_mark_dirty(surface_);
}

void DenseLayer::paint(cairo_t* cr) {
  cairo_save(cr);
  cairo_rectangle(cr, axes_.plot.x, axes_.plot.y, axes_.plot.w, axes_.plot.h);
  cairo_clip(cr);
  cairo_translate(cr, ox_, oy_);
  cairo_scale(cr, 1.0 / scale_, 1.0 / scale_);
  cairo_set_source_surface(cr, surface_, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
}

}  // namespace whirl
