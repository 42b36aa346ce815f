#include "render/png_resolution.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace whirl {
namespace {

constexpr std::string_view signature = "\x89PNG\r\n\x1a\n";

std::uint32_t crc32(std::string_view bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xFF));
}

std::uint32_t get_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

// Chunks as (offset of the length field, data length, type); stops at the first malformed chunk.
struct Chunk {
  std::size_t at, length;
  std::string type;
};
std::vector<Chunk> chunks_of(const std::string& png) {
  std::vector<Chunk> chunks;
  if (png.compare(0, signature.size(), signature) != 0) return chunks;
  for (std::size_t at = signature.size(); at + 12 <= png.size();) {
    const std::size_t length = get_u32(png, at);
    if (at + 12 + length > png.size()) break;
    chunks.push_back({at, length, png.substr(at + 4, 4)});
    at += 12 + length;
  }
  return chunks;
}

}  // namespace

std::string with_png_resolution(std::string png, double dpi) {
  const auto chunks = chunks_of(png);
  if (chunks.empty() || chunks.front().type != "IHDR") return png;
  for (auto it = chunks.rbegin(); it != chunks.rend(); ++it)  // from the back: earlier offsets stay valid
    if (it->type == "pHYs") png.erase(it->at, 12 + it->length);
  const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::string body = "pHYs";
  put_u32(body, ppm);
  put_u32(body, ppm);
  body.push_back('\x01');  // unit: metre
  std::string chunk;
  put_u32(chunk, 9);
  chunk += body;
  put_u32(chunk, crc32(body));
  png.insert(chunks.front().at + 12 + chunks.front().length, chunk);
  return png;
}

}  // namespace whirl
