#include "render/text.hpp"

#include <cmath>
#include <numbers>

namespace whirl {
namespace {

constexpr double script_scale = 0.7;
constexpr double sub_shift = 0.22;    // em, downward
constexpr double super_shift = -0.4;  // em, upward
constexpr double visual_height = 0.73;

// Font options that make text layout independent of the output resolution (no hinting of metrics).
void set_scalable_font_options(cairo_t* cr) {
  cairo_font_options_t* opts = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(opts, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(opts, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_antialias(opts, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, opts);
  cairo_font_options_destroy(opts);
}

}  // namespace

void prepare_font(const std::string& family) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  TextEngine text(cr, family, false);
  text.measure("0123456789 Ωω", 10);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
}

TextEngine::TextEngine(cairo_t* cr, std::string family, bool collect)
    : cr_(cr), family_(std::move(family)), collect_(collect) {
  set_scalable_font_options(cr_);
}

void TextEngine::select(double size) {
  cairo_select_font_face(cr_, family_.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
}

std::vector<PlacedRun> TextEngine::place(std::string_view markup, double size, double& width) {
  std::vector<PlacedRun> placed;
  double x = 0;
  for (const auto& run : parse_markup(markup)) {
    double s = run.level == 0 ? size : size * script_scale;
    double y = run.level < 0 ? sub_shift * size : run.level > 0 ? super_shift * size : 0;
    select(s);
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, run.text.c_str(), &ext);
    placed.push_back({run.text, x, y, s});
    x += ext.x_advance;
  }
  width = x;
  return placed;
}

TextMetrics TextEngine::measure(std::string_view markup, double size) {
  double width = 0;
  place(markup, size, width);
  return {width, visual_height * size};
}

void TextEngine::draw(std::string_view markup, double x, double y, double size, Anchor anchor, Colour colour,
                      double angle_deg) {
  if (markup.empty()) return;
  double width = 0;
  auto runs = place(markup, size, width);
  double h = visual_height * size;
  double dx = 0, dy = 0;  // from the anchor to the baseline start, local frame
  switch (anchor) {
    case Anchor::bottom_centre: dx = -width / 2, dy = 0; break;
    case Anchor::top_centre: dx = -width / 2, dy = h; break;
    case Anchor::centre_left: dx = 0, dy = h / 2; break;
    case Anchor::centre_right: dx = -width, dy = h / 2; break;
    case Anchor::centre: dx = -width / 2, dy = h / 2; break;
    case Anchor::bottom_left: dx = 0, dy = 0; break;
    case Anchor::bottom_right: dx = -width, dy = 0; break;
    case Anchor::top_left: dx = 0, dy = h; break;
    case Anchor::top_right: dx = -width, dy = h; break;
  }
  for (auto& r : runs) r.x += dx, r.y += dy;
  if (collect_) {
    collected_.push_back({x, y, angle_deg, colour, family_, markup_plain(markup), std::move(runs)});
    return;
  }
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, angle_deg * std::numbers::pi / 180.0);
  cairo_set_source_rgba(cr_, colour.r, colour.g, colour.b, colour.a);
  for (const auto& r : runs) {
    select(r.size);
    cairo_move_to(cr_, r.x, r.y);
    cairo_show_text(cr_, r.text.c_str());
  }
  cairo_restore(cr_);
}

}  // namespace whirl
