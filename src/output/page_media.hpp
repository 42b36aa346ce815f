// The page's copies of the figures, lighter than the files in figures/ and drawn the same at screen size:
// index.html carries every figure inline, so its weight is the figures' weight. The files in figures/ are
// untouched; only what the page embeds goes through here.
#pragma once

#include <string>
#include <string_view>

namespace whirl {

// An SVG's path data at 0.1 pt (a tenth of a point: under a pixel at any screen zoom up to 7×), with every
// straight segment a stroked (fill:none) path drew before left out: a periodic orbit recorded over many periods
// traces its one closed curve again and again, and only the first pass shows. Curves (C), moves and closes are
// kept, filled paths only rounded; every point is written relative to the one before it (SVG's m, l, h, v, c), which
// halves a scatter plot's bytes; the rest of the markup is copied unchanged.
std::string compact_svg_paths(std::string_view svg);

// The PNG scaled by `scale` (< 1) with a box filter, or the bytes unchanged when scale ≥ 1 or they are not a
// PNG Cairo reads.
std::string downscale_png(std::string_view png, double scale);

// Every embedded PNG of the SVG (`<image … xlink:href="data:image/png;base64,…">`, placed by a `<use>` whose
// matrix gives its pixels per point) re-encoded at `pixels_per_pt`; the <image>'s width and height stay, so it
// is drawn at the same size.
std::string shrink_svg_images(std::string_view svg, double pixels_per_pt);

}  // namespace whirl
