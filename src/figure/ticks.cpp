#include "figure/ticks.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "figure/markup.hpp"

namespace whirl {

double nice_number(double x, bool round) {
  double exponent = std::floor(std::log10(x));
  double fraction = x / std::pow(10.0, exponent);
  double nice;
  if (round)
    nice = fraction < 1.5 ? 1 : fraction < 3 ? 2 : fraction < 7 ? 5 : 10;
  else
    nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * std::pow(10.0, exponent);
}

std::string format_tick(double value, int decimals) {
  std::string s = fixed(value, std::max(0, decimals));
  if (s.find_first_not_of("-0.") == std::string::npos) return decimals > 0 ? s.substr(s[0] == '-') : "0";
  if (s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

namespace {

std::vector<Tick> ticks_with_step(double lo, double hi, double step) {
  std::vector<Tick> ticks;
  if (!(step > 0) || !(hi >= lo)) return ticks;
  int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  double eps = step * 1e-9;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    double v = k * step;
    if (std::fabs(v) < eps) v = 0;
    ticks.push_back({v, format_tick(v, decimals)});
  }
  return ticks;
}

}  // namespace

std::vector<Tick> nice_ticks(double lo, double hi, int max_ticks) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {{lo, format_tick(lo, 2)}};
  max_ticks = std::max(2, max_ticks);
  double step = nice_number((hi - lo) / (max_ticks - 1), true);
  auto ticks = ticks_with_step(lo, hi, step);
  while (static_cast<int>(ticks.size()) > max_ticks) {
    step = nice_number(step * 1.01, false);
    ticks = ticks_with_step(lo, hi, step);
  }
  while (ticks.empty()) {  // a narrow range far from zero: shrink the step until a multiple falls inside
    step = nice_number(step * 0.99, true) < step ? nice_number(step * 0.99, true) : step / 2;
    ticks = ticks_with_step(lo, hi, step);
  }
  return ticks;
}

std::vector<Tick> log_ticks(double lo, double hi, int max_ticks) {
  double l0 = std::log10(lo), l1 = std::log10(hi);
  int k0 = static_cast<int>(std::ceil(l0 - 1e-9)), k1 = static_cast<int>(std::floor(l1 + 1e-9));
  if (k1 - k0 < 1) {
    auto ticks = nice_ticks(lo, hi, max_ticks);
    std::erase_if(ticks, [](const Tick& t) { return t.value <= 0; });
    return ticks;
  }
  int every = 1;
  for (int candidate : {1, 2, 5, 10, 20, 50}) {
    every = candidate;
    if ((k1 - k0) / candidate + 1 <= std::max(2, max_ticks)) break;
  }
  std::vector<Tick> ticks;
  for (int k = k0; k <= k1; ++k) {
    if (k % every != 0) continue;
    std::string label = k == 0 ? "1" : k == 1 ? "10" : "10^{" + format_tick(k, 0) + "}";
    ticks.push_back({std::pow(10.0, k), label});
  }
  return ticks;
}

double estimate_text_width(std::string_view markup, double font_size) {
  double width = 0;
  for (const auto& run : parse_markup(markup))
    width += 0.62 * font_size * (run.level == 0 ? 1.0 : 0.7) * static_cast<double>(utf8_length(run.text));
  return width;
}

namespace {

double position(double v, double lo, double hi, AxisScale scale, double length) {
  if (scale == AxisScale::log) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) * length;
  return (v - lo) / (hi - lo) * length;
}

}  // namespace

bool tick_labels_overlap(const std::vector<Tick>& ticks, double lo, double hi, AxisScale scale, double axis_length_pt,
                         const LabelExtent& extent, double min_gap_pt) {
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    double a = position(ticks[i - 1].value, lo, hi, scale, axis_length_pt);
    double b = position(ticks[i].value, lo, hi, scale, axis_length_pt);
    double half = 0.5 * (extent(ticks[i - 1].label) + extent(ticks[i].label));
    if (std::fabs(b - a) < half + min_gap_pt) return true;
  }
  return false;
}

std::vector<Tick> fit_ticks(double lo, double hi, AxisScale scale, double axis_length_pt, const LabelExtent& extent,
                            double min_gap_pt) {
  if (!(hi > lo)) return nice_ticks(lo, hi, 2);
  std::vector<Tick> best;
  for (int max_ticks = 11; max_ticks >= 2; --max_ticks) {
    best = scale == AxisScale::log ? log_ticks(lo, hi, max_ticks) : nice_ticks(lo, hi, max_ticks);
    if (!tick_labels_overlap(best, lo, hi, scale, axis_length_pt, extent, min_gap_pt)) return best;
  }
  // Even two ticks collide: keep only the first, which cannot overlap anything.
  if (best.size() > 1) best.resize(1);
  return best;
}

}  // namespace whirl
