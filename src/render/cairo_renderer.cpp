#include "render/cairo_renderer.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <stdexcept>

#include "render/output_file.hpp"
#include "render/painter.hpp"
#include "render/png_resolution.hpp"
#include "render/svg_ids.hpp"
#include "render/svg_text.hpp"
#include "render/text.hpp"

namespace whirl {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string(what) + ": " + cairo_status_to_string(status));
}

PaintOptions paint_options(double px_per_pt, const RenderOptions& o) { return {px_per_pt, o.raster_threshold}; }

}  // namespace

std::string render_png(const Figure& fig, double dpi) {
  RenderOptions o;
  o.dpi = dpi;
  return render_png(fig, o);
}

std::string render_png(const Figure& fig, const RenderOptions& options) {
  double scale = options.dpi / 72.0;
  int w = std::max(1, static_cast<int>(std::lround(fig.width_pt * scale)));
  int h = std::max(1, static_cast<int>(std::lround(fig.height_pt * scale)));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  TextEngine text(cr, fig.style.font_family, false);
  paint_figure(cr, fig, text, paint_options(scale, options));
  cairo_destroy(cr);
  std::string png;
  cairo_status_t status = cairo_surface_write_to_png_stream(surface, append_to_string, &png);
  cairo_surface_destroy(surface);
  check(status, "PNG encoding");
  return with_png_resolution(std::move(png), options.dpi);
}

std::string render_svg(const Figure& fig, const RenderOptions& options) {
  std::string svg;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append_to_string, &svg, fig.width_pt, fig.height_pt);
  cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
  cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PT);
  cairo_t* cr = cairo_create(surface);
  TextEngine text(cr, fig.style.font_family, true);
  paint_figure(cr, fig, text, paint_options(options.raster_dpi / 72.0, options));
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(status, "SVG output");
  return insert_svg_text(number_svg_ids(svg), text.collected());
}

std::string render_pdf(const Figure& fig, const RenderOptions& options) {
  std::string pdf;
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(append_to_string, &pdf, fig.width_pt, fig.height_pt);
  cairo_t* cr = cairo_create(surface);
  TextEngine text(cr, fig.style.font_family, false);
  paint_figure(cr, fig, text, paint_options(options.raster_dpi / 72.0, options));
  cairo_show_page(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(status, "PDF output");
  return pdf;
}

void save_figure(const Figure& fig, const std::filesystem::path& path, const RenderOptions& options) {
  std::string ext = path.extension().string();
  if (ext == ".png")
    write_output_file(path, render_png(fig, options));
  else if (ext == ".svg")
    write_output_file(path, render_svg(fig, options));
  else if (ext == ".pdf")
    write_output_file(path, render_pdf(fig, options));
  else
    throw std::runtime_error("unknown figure format '" + ext + "' for " + path.string() + " (png, svg, pdf)");
}

}  // namespace whirl
