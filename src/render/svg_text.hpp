// Appends collected labels to an SVG document as real <text> elements (see cairo_renderer.hpp).
#pragma once

#include <string>
#include <vector>

#include "render/text.hpp"

namespace whirl {

// Inserts the elements just before the closing </svg> of a Cairo-written document.
std::string insert_svg_text(std::string svg, const std::vector<CollectedText>& texts);

}  // namespace whirl
