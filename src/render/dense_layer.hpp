// Dense scatter drawn without per-point paths: markers are stamped straight into an ARGB image of the
// plot area (premultiplied, pre-computed coverage masks), which is then painted once. Used for every
// scatter above RenderOptions::raster_threshold points, in PNG, SVG and PDF alike.
#pragma once

#include <cairo.h>

#include "figure/figure.hpp"
#include "render/layout.hpp"

namespace whirl {

class DenseLayer {
 public:
  // px_per_pt: raster resolution of the layer (the PNG's own for PNG output).
  DenseLayer(const AxesLayout& axes, double px_per_pt);
  ~DenseLayer();
  DenseLayer(const DenseLayer&) = delete;
  DenseLayer& operator=(const DenseLayer&) = delete;

  void add(const ScatterSeries& s, double marker_size_pt);
  // Paints the layer onto cr (user space in points), over the plot box.
  void paint(cairo_t* cr);

 private:
  const AxesLayout& axes_;
  double scale_;
  double ox_ = 0, oy_ = 0;  // layer origin, points
  int width_, height_;
  cairo_surface_t* surface_;
};

}  // namespace whirl
