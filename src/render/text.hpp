// Measures and draws markup text (sub/superscripts) with Cairo, or collects it for the SVG writer so that
// SVG files carry text as <text>, not glyph outlines. Coordinates in points, y down.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <cairo.h>

#include "figure/figure.hpp"
#include "figure/markup.hpp"

namespace whirl {

struct TextMetrics {
  double width = 0;   // advance of the whole string
  double height = 0;  // visual height used for placement (digit height, about 0.73 em)
};

// One run of text placed in the text's own frame (after translate + rotate).
struct PlacedRun {
  std::string text;
  double x = 0, y = 0;  // baseline origin in the local frame
  double size = 0;
};
// A text item for the SVG writer: local frame at (x, y) rotated by angle_deg (clockwise positive, as SVG).
struct CollectedText {
  double x = 0, y = 0, angle_deg = 0;
  Colour colour;
  std::string family;
  std::string plain;  // the whole label without markup
  std::vector<PlacedRun> runs;
};

class TextEngine {
 public:
  // collect: record text for SVG instead of drawing it.
  TextEngine(cairo_t* cr, std::string family, bool collect);

  TextMetrics measure(std::string_view markup, double size);
  // Draws markup with its anchor point at (x, y); angle_deg rotates about that point (−90: reads upward).
  void draw(std::string_view markup, double x, double y, double size, Anchor anchor, Colour colour,
            double angle_deg = 0);

  const std::vector<CollectedText>& collected() const { return collected_; }
  cairo_t* context() const { return cr_; }

 private:
  std::vector<PlacedRun> place(std::string_view markup, double size, double& width);
  void select(double size);

  cairo_t* cr_;
  std::string family_;
  bool collect_;
  std::vector<CollectedText> collected_;
};

// Look the family up (fontconfig) and load its face into Cairo's font cache, so that threads rendering figures
// afterwards only read what is already initialised.
void prepare_font(const std::string& family);

}  // namespace whirl
