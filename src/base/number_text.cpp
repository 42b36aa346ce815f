#include "base/number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace whirl {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string signed_fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%+.*f", decimals, value);
  return text;
}

std::string decimal_text(double value) {
  char text[64];
  for (int decimals = 0; decimals <= 12; ++decimals) {
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    if (std::fabs(std::strtod(text, nullptr) - value) <= 1e-9 * std::max(1.0, std::fabs(value))) break;
  }
  std::string s = text;
  if (s == "-0") s = "0";
  return s;
}

std::string round_trip_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string digit_groups(long long value) {
  const std::string digits = std::to_string(value);
  const std::size_t first = value < 0 ? 1 : 0;  // after the minus sign
  std::string out = digits.substr(0, first);
  for (std::size_t i = first; i < digits.size(); ++i) {
    if (i > first && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string byte_size_text(std::size_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  if (bytes < 1024 * 1024) return fixed(bytes / 1024.0, 0) + " kB";
  return fixed(bytes / (1024.0 * 1024.0), 1) + " MB";
}

}  // namespace whirl
