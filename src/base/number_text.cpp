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

std::string trimmed_fixed(double value, int decimals) {
  std::string s = fixed(value, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string significant_text(double value, int digits) {
  std::string s;
  append_significant(s, value, digits);
  return s;
}

void append_significant(std::string& out, double value, int digits) {
  // std::to_chars in the general format writes what printf's %.*g writes, without the locale; 64 characters hold
  // a sign, 40 digits, the point and the exponent.
  char text[64];
  const int precision = std::clamp(digits, 1, 40);
  out.append(text, std::to_chars(text, text + sizeof text, value, std::chars_format::general, precision).ptr);
}

std::string csv_number(double value) { return significant_text(value, 10); }

void append_csv_number(std::string& out, double value) { append_significant(out, value, 10); }

std::string full_precision_text(double value) { return significant_text(value, 17); }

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
