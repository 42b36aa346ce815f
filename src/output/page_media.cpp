#include "output/page_media.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <unordered_set>

#include "output/data_uri.hpp"

namespace whirl {

namespace {

// A point in tenths of a point.
struct Tenths {
  long long x = 0, y = 0;
  bool operator==(const Tenths&) const = default;
};

long long to_tenths(double v) { return std::llround(v * 10.0); }

// Path data written relative to the current point, in tenths, as short as SVG's grammar allows: "m.4 0c0 1.3-1.9
// 1.3-1.9 0" for a dot Cairo writes as "M49.4 391.8C49.4 393.1 47.5 393.1 47.5 391.8" (scatter plots are most of a
// page's bytes). Every delta is between two rounded points, so the rounded absolute points come back exactly.
class PathWriter {
 public:
  explicit PathWriter(std::size_t reserve) { out_.reserve(reserve); }

  void move(Tenths p) {
    if (!started_) {
      command('M');
      number(p.x), number(p.y);
      started_ = true;
    } else {
      command('m');
      number(p.x - at_.x), number(p.y - at_.y);
    }
    at_ = start_ = p;
  }
  void line(Tenths p) {
    if (p.y == at_.y) {
      command('h');
      number(p.x - at_.x);
    } else if (p.x == at_.x) {
      command('v');
      number(p.y - at_.y);
    } else {
      command('l');
      number(p.x - at_.x), number(p.y - at_.y);
    }
    at_ = p;
  }
  void curve(Tenths a, Tenths b, Tenths p) {
    command('c');
    for (const Tenths& q : {a, b, p}) number(q.x - at_.x), number(q.y - at_.y);
    at_ = p;
  }
  void close() {
    command('Z');
    at_ = start_;  // SVG: after a close the current point is the subpath's start
  }
  std::string take() { return std::move(out_); }

 private:
  void command(char c) {
    out_ += c;
    after_number_ = false;
  }
  // A number needs no separator after a command, before a minus sign, or as ".5" after a number with a point.
  void number(long long v) {
    const long long a = v < 0 ? -v : v;
    std::string text = a / 10 == 0 && a % 10 != 0 ? std::string() : std::to_string(a / 10);
    if (a % 10 != 0) text += '.', text += static_cast<char>('0' + a % 10);
    if (v < 0) text.insert(text.begin(), '-');
    if (after_number_ && !(text[0] == '-' || (text[0] == '.' && last_had_point_))) out_ += ' ';
    out_ += text;
    after_number_ = true;
    last_had_point_ = text.find('.') != std::string::npos;
  }

  std::string out_;
  Tenths at_, start_;
  bool started_ = false, after_number_ = false, last_had_point_ = false;
};

// An undirected segment between two points, as one key.
struct SegmentHash {
  std::size_t operator()(const std::pair<Tenths, Tenths>& s) const {
    std::uint64_t h = 1469598103934665603ull;
    for (long long v : {s.first.x, s.first.y, s.second.x, s.second.y})
      h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};
struct SegmentEqual {
  bool operator()(const std::pair<Tenths, Tenths>& a, const std::pair<Tenths, Tenths>& b) const {
    return a.first == b.first && a.second == b.second;
  }
};

// One path's data: tokens are the command letters M L C Z (Cairo writes no others) and numbers. `dedupe`: leave
// out straight segments drawn before (only for a stroked path: in a filled one a shared edge closes a shape).
std::string compact_path(std::string_view d, bool dedupe) {
  PathWriter out(d.size() / 2);
  std::unordered_set<std::pair<Tenths, Tenths>, SegmentHash, SegmentEqual> seen;
  Tenths current, start;
  bool pen = false;  // the output's current point is `current`
  std::size_t i = 0;
  const auto number = [&](double& v) {
    while (i < d.size() && (d[i] == ' ' || d[i] == ',')) ++i;
    const char* begin = d.data() + i;
    char* end = nullptr;
    v = std::strtod(begin, &end);
    if (end == begin) return false;
    i += static_cast<std::size_t>(end - begin);
    return true;
  };
  const auto point = [&](Tenths& p) {
    double x = 0, y = 0;
    if (!number(x) || !number(y)) return false;
    p = {to_tenths(x), to_tenths(y)};
    return true;
  };
  while (i < d.size()) {
    const char c = d[i];
    if (c == ' ' || c == ',') {
      ++i;
      continue;
    }
    ++i;
    if (c == 'M') {
      Tenths p;
      if (!point(p)) return std::string(d);
      current = start = p;
      pen = false;  // written when something is drawn from it
    } else if (c == 'L') {
      Tenths p;
      if (!point(p)) return std::string(d);
      if (p == current) continue;
      const auto key = p.x < current.x || (p.x == current.x && p.y < current.y) ? std::make_pair(p, current)
                                                                                : std::make_pair(current, p);
      if (dedupe && !seen.insert(key).second) {
        current = p;
        pen = false;
        continue;
      }
      if (!pen) out.move(current);
      out.line(p);
      current = p;
      pen = true;
    } else if (c == 'C') {
      Tenths a, b, p;
      if (!point(a) || !point(b) || !point(p)) return std::string(d);
      if (!pen) out.move(current);
      out.curve(a, b, p);
      current = p;
      pen = true;
    } else if (c == 'Z' || c == 'z') {
      if (!pen) out.move(current);
      out.close();
      current = start;
      pen = true;
    } else {
      return std::string(d);  // a command Cairo does not write: leave the path as it is
    }
  }
  return out.take();
}

struct Reader {
  std::string_view bytes;
  std::size_t at = 0;
};
cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<Reader*>(closure);
  if (r->bytes.size() - r->at < length) return CAIRO_STATUS_READ_ERROR;
  for (unsigned int k = 0; k < length; ++k) data[k] = static_cast<unsigned char>(r->bytes[r->at + k]);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}
cairo_status_t write_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string unbase64(std::string_view text) {
  const auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  out.reserve(text.size() * 3 / 4);
  unsigned bits = 0;
  int count = 0;
  for (char c : text) {
    const int v = value(c);
    if (v < 0) continue;  // padding
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xff);
    }
  }
  return out;
}

}  // namespace

std::string compact_svg_paths(std::string_view svg) {
  // A stroked path's straight segments drawn before are left out; every path's numbers are rounded.
  std::string out;
  out.reserve(svg.size());
  constexpr std::string_view open = " d=\"";
  std::size_t at = 0;
  while (true) {
    const std::size_t begin = svg.find(open, at);
    if (begin == std::string_view::npos) break;
    const std::size_t data = begin + open.size();
    const std::size_t end = svg.find('"', data);
    if (end == std::string_view::npos) break;
    out.append(svg.substr(at, data - at));
    // Stroked only (Cairo writes the style before the data): fill:none in this element's attributes.
    const std::size_t element = svg.rfind('<', begin);
    const bool stroked = element != std::string_view::npos &&
                         svg.substr(element, begin - element).find("fill:none") != std::string_view::npos;
    out += compact_path(svg.substr(data, end - data), stroked);
    at = end;
  }
  out.append(svg.substr(at));
  return out;
}

std::string downscale_png(std::string_view png, double scale) {
  if (!(scale < 1.0) || scale <= 0.0) return std::string(png);
  Reader reader{png};
  cairo_surface_t* image = cairo_image_surface_create_from_png_stream(read_bytes, &reader);
  std::string out;
  if (cairo_surface_status(image) == CAIRO_STATUS_SUCCESS) {
    const int w = cairo_image_surface_get_width(image), h = cairo_image_surface_get_height(image);
    const int sw = std::max(1, static_cast<int>(std::lround(w * scale)));
    const int sh = std::max(1, static_cast<int>(std::lround(h * scale)));
    const cairo_format_t format = cairo_image_surface_get_format(image);
    cairo_surface_t* small =
        cairo_image_surface_create(format == CAIRO_FORMAT_RGB24 ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32, sw, sh);
    cairo_t* cr = cairo_create(small);
    cairo_scale(cr, static_cast<double>(sw) / w, static_cast<double>(sh) / h);
    cairo_set_source_surface(cr, image, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_paint(cr);
    cairo_destroy(cr);
    if (cairo_surface_write_to_png_stream(small, write_bytes, &out) != CAIRO_STATUS_SUCCESS) out.clear();
    cairo_surface_destroy(small);
  }
  cairo_surface_destroy(image);
  if (out.empty() || out.size() >= png.size()) return std::string(png);
  return out;
}

std::string shrink_svg_images(std::string_view svg, double pixels_per_pt) {
  std::string out;
  out.reserve(svg.size());
  constexpr std::string_view tag = "<image id=\"", href = "xlink:href=\"data:image/png;base64,";
  std::size_t at = 0;
  while (true) {
    const std::size_t begin = svg.find(tag, at);
    if (begin == std::string_view::npos) break;
    const std::size_t id_from = begin + tag.size(), id_to = svg.find('"', id_from);
    const std::size_t data = svg.find(href, begin), close = svg.find('>', begin);
    if (id_to == std::string_view::npos || data == std::string_view::npos || close == std::string_view::npos ||
        data > close)
      break;
    const std::size_t b64 = data + href.size(), b64_end = svg.find('"', b64);
    if (b64_end == std::string_view::npos) break;
    // Its pixels per point: the <use> that places it scales it by matrix(s, 0, 0, s, …), s points per pixel.
    const std::string use =
        "xlink:href=\"#" + std::string(svg.substr(id_from, id_to - id_from)) + "\" transform=\"matrix(";
    const std::size_t placed = svg.find(use);
    double scale = 1.0;
    if (placed != std::string_view::npos) {
      const double points_per_pixel = std::strtod(std::string(svg.substr(placed + use.size(), 24)).c_str(), nullptr);
      if (points_per_pixel > 0) scale = pixels_per_pt * points_per_pixel;
    }
    out.append(svg.substr(at, b64 - at));
    if (scale < 0.95)
      out += base64(downscale_png(unbase64(svg.substr(b64, b64_end - b64)), scale));
    else
      out.append(svg.substr(b64, b64_end - b64));
    at = b64_end;
  }
  out.append(svg.substr(at));
  return out;
}

}  // namespace whirl
