// The Cairo back end for every 2D figure: PNG (any DPI), SVG (text as <text>) and PDF (fonts embedded),
// to memory or to a file. No display needed.
//
// SVG text: Cairo 1.16 (Debian 12) writes text as glyph outlines (<symbol id="glyph…"> + <use>), with
// no text content. whirl therefore does not let Cairo draw text into SVG: it collects every label and
// appends it as <text>/<tspan> elements (DejaVu Sans, sub/superscripts as smaller shifted tspans) at the
// positions Cairo's own font metrics give, so the SVG is searchable and selectable.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "figure/figure.hpp"

namespace whirl {

struct RenderOptions {
  double dpi = 200;                     // PNG resolution, also written into the PNG (pHYs)
  double raster_dpi = 300;              // resolution of rasterised dense layers inside SVG and PDF
  std::size_t raster_threshold = 4000;  // scatter series with more points are rasterised
};

std::string render_png(const Figure& fig, double dpi = 200);
std::string render_png(const Figure& fig, const RenderOptions& options);
std::string render_svg(const Figure& fig, const RenderOptions& options = {});
std::string render_pdf(const Figure& fig, const RenderOptions& options = {});

// Writes by extension (.png, .svg, .pdf); throws std::runtime_error when the file cannot be written or the
// extension is unknown.
void save_figure(const Figure& fig, const std::filesystem::path& path, const RenderOptions& options = {});

}  // namespace whirl
