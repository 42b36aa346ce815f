#include "figure/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace whirl {
namespace {

constexpr std::array<Colour, 6> controller_cycle = {palette::blue,           palette::vermillion, palette::bluish_green,
                                                    palette::reddish_purple, palette::orange,     palette::sky_blue};

// Period-n colours for n = 2..6; n > 6 reuses the last (such long periods are rare and read as "long").
constexpr std::array<Colour, 5> period_n = {palette::sky_blue, palette::bluish_green, rgb_hex(0x999933),
                                            palette::orange, rgb_hex(0x882255)};

}  // namespace

Colour controller_colour(std::size_t index) { return controller_cycle[index % controller_cycle.size()]; }

Colour class_colour(const ResponseClass& response_class) {
  switch (response_class.kind) {
    case ResponseKind::quasi_periodic: return palette::reddish_purple;
    case ResponseKind::chaotic: return palette::vermillion;
    case ResponseKind::struck_stator: return palette::black;
    case ResponseKind::diverged: return palette::grey;
    case ResponseKind::unresolved: return palette::dark_grey;
    case ResponseKind::periodic: break;
  }
  const int n = response_class.period;
  if (n < 1) return palette::dark_grey;
  if (n == 1) return palette::blue;
  return period_n[std::min<std::size_t>(static_cast<std::size_t>(n - 2), period_n.size() - 1)];
}

Colour sequential_colour(double t) {
  // Viridis sampled at 9 stops, linearly interpolated.
  static constexpr std::array<unsigned, 9> stops = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21918C,
                                                    0x28AE80, 0x5EC962, 0xADDC30, 0xFDE725};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  double pos = t * (stops.size() - 1);
  auto i = std::min<std::size_t>(static_cast<std::size_t>(pos), stops.size() - 2);
  double f = pos - static_cast<double>(i);
  Colour a = rgb_hex(stops[i]), b = rgb_hex(stops[i + 1]);
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1.0};
}

}  // namespace whirl
