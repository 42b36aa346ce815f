// Test helper: decode PNG bytes with Cairo and read pixels.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <string>

namespace whirl::test {

struct Pixel {
  int r, g, b, a;
};

class DecodedPng {
 public:
  explicit DecodedPng(const std::string& bytes) : bytes_(bytes) {
    surface_ = cairo_image_surface_create_from_png_stream(&DecodedPng::read, this);
  }
  ~DecodedPng() { cairo_surface_destroy(surface_); }
  DecodedPng(const DecodedPng&) = delete;
  DecodedPng& operator=(const DecodedPng&) = delete;

  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }
  Pixel at(int x, int y) const {
    const auto* data = cairo_image_surface_get_data(surface_);
    int stride = cairo_image_surface_get_stride(surface_);
    std::uint32_t p = *reinterpret_cast<const std::uint32_t*>(data + y * stride + x * 4);
    return {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255), static_cast<int>(p & 255),
            static_cast<int>(p >> 24)};
  }
  bool is_white(int x, int y) const {
    Pixel p = at(x, y);
    return p.r > 245 && p.g > 245 && p.b > 245;
  }

 private:
  static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
    auto* self = static_cast<DecodedPng*>(closure);
    if (self->pos_ + length > self->bytes_.size()) return CAIRO_STATUS_READ_ERROR;
    for (unsigned i = 0; i < length; ++i) data[i] = static_cast<unsigned char>(self->bytes_[self->pos_ + i]);
    self->pos_ += length;
    return CAIRO_STATUS_SUCCESS;
  }
  const std::string& bytes_;
  std::size_t pos_ = 0;
  cairo_surface_t* surface_;
};

inline bool near_colour(const Pixel& p, int r, int g, int b, int tol = 40) {
  return std::abs(p.r - r) <= tol && std::abs(p.g - g) <= tol && std::abs(p.b - b) <= tol;
}

}  // namespace whirl::test
