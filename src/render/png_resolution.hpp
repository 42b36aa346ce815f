// The resolution of a PNG as its pHYs chunk (pixels per metre), so that a journal's tools read the figure
// at its true size: Cairo writes PNGs without one.
#pragma once

#include <string>

namespace whirl {

// The PNG bytes with a pHYs chunk for dpi (any existing pHYs replaced), placed right after IHDR as the
// PNG specification requires. Bytes that are not a PNG are returned unchanged.
std::string with_png_resolution(std::string png, double dpi);

}  // namespace whirl
