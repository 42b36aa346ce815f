// The resolution a PNG states in its pHYs chunk, read by the tests on their own (render/png_resolution.cpp
// only writes it): dots per inch along x, or nullopt when there is no pHYs in metres before the image data.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace whirl::test {

inline std::uint32_t big_endian_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

inline std::optional<double> png_dpi(const std::string& png) {
  if (png.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) return std::nullopt;
  // Each chunk: length (4), type (4), data (length), CRC (4). pHYs data: x and y pixels per unit, unit (1 = metre).
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = big_endian_u32(png, at);
    const std::string type = png.substr(at + 4, 4);
    if (type == "IDAT") break;  // the PNG specification puts pHYs before the image data
    if (type == "pHYs" && length == 9 && at + 21 <= png.size())
      return png[at + 16] == 1 ? std::optional<double>(big_endian_u32(png, at + 8) * 0.0254) : std::nullopt;
    at += 12 + length;
  }
  return std::nullopt;
}

}  // namespace whirl::test
