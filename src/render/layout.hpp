// The layout of a 2D figure (figure/plot_layout.hpp) with text measured as Cairo draws it: what the painter
// and the SVG, PNG and PDF outputs use.
#pragma once

#include "figure/plot_layout.hpp"
#include "render/text.hpp"

namespace whirl {

FigureLayout layout_figure(const Figure& fig, TextEngine& text);
// Measures with a scratch Cairo context (the same font options as every output).
FigureLayout layout_figure(const Figure& fig);

}  // namespace whirl
