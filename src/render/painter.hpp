// Draws a laid-out 2D Figure onto a Cairo context whose user space is in points.
#pragma once

#include <cstddef>

#include <cairo.h>

#include "figure/figure.hpp"
#include "render/layout.hpp"
#include "render/text.hpp"

namespace whirl {

struct PaintOptions {
  double raster_px_per_pt = 200.0 / 72;  // resolution of rasterised dense layers
  std::size_t raster_threshold = 4000;   // scatter series with more points are rasterised
};

void paint_figure(cairo_t* cr, const Figure& fig, TextEngine& text, const PaintOptions& options);

}  // namespace whirl
