#include "render/layout.hpp"

namespace whirl {

FigureLayout layout_figure(const Figure& fig, TextEngine& text) {
  return layout_figure(fig, [&text](std::string_view markup, double size) { return text.measure(markup, size).width; });
}

FigureLayout layout_figure(const Figure& fig) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  TextEngine text(cr, fig.style.font_family, true);
  FigureLayout layout = layout_figure(fig, text);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return layout;
}

}  // namespace whirl
