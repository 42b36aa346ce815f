#include "report/units_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "base/number_text.hpp"

namespace whirl {

std::string three_digits(double v) {
  if (!std::isfinite(v)) return v > 0 ? "∞" : "—";
  const double a = std::fabs(v);
  if (a == 0.0) return "0";
  if (a >= 999.5) return digit_groups(static_cast<long long>(std::llround(v)));  // 999.6 → "1,000"
  int decimals = std::clamp(2 - static_cast<int>(std::floor(std::log10(a))), 0, 8);
  // Rounding that carries into the next decade (9.996 → "10.00") keeps three digits with one decimal fewer.
  if (decimals > 0 && std::fabs(std::strtod(fixed(v, decimals).c_str(), nullptr)) >= std::pow(10.0, 3 - decimals))
    --decimals;
  return fixed(v, decimals);
}

std::string speed_text(double Omega, const std::optional<PhysicalUnits>& u, int decimals) {
  std::string t = fixed(Omega, decimals);
  if (u) t += " (" + digit_groups(std::llround(u->rpm(Omega))) + " rpm)";
  return t;
}

std::string omega_text(double Omega, const std::optional<PhysicalUnits>& u) {
  std::string t = decimal_text(Omega);
  if (u) t += " (" + digit_groups(std::llround(u->rpm(Omega))) + " rpm)";
  return t;
}

std::string speed_band_text(double from, double to, const std::optional<PhysicalUnits>& u, int decimals) {
  const bool one = fixed(from, decimals) == fixed(to, decimals);
  std::string t = one ? fixed(from, decimals) : fixed(from, decimals) + "–" + fixed(to, decimals);
  if (u)
    t += one ? " (" + digit_groups(std::llround(u->rpm(from))) + " rpm)"
             : " (" + digit_groups(std::llround(u->rpm(from))) + "–" + digit_groups(std::llround(u->rpm(to))) + " rpm)";
  return t;
}

std::string speed_interval_text(double from, double to, const std::optional<PhysicalUnits>& u) {
  std::string t = fixed(from, 2) + " < Ω < " + fixed(to, 2);
  if (u) t += " (" + digit_groups(std::llround(u->rpm(from))) + "–" + digit_groups(std::llround(u->rpm(to))) + " rpm)";
  return t;
}

std::string rate_text(double rate, const std::optional<PhysicalUnits>& u) {
  std::string t = decimal_text(rate);
  if (u) t += " (" + three_digits(u->rpm_per_second(rate)) + " rpm/s)";
  return t;
}

std::string rate_band_text(double from, double to, const std::optional<PhysicalUnits>& u) {
  std::string t = decimal_text(from) + "–" + decimal_text(to);
  if (u) t += " (" + three_digits(u->rpm_per_second(from)) + "–" + three_digits(u->rpm_per_second(to)) + " rpm/s)";
  return t;
}

std::string length_text(double x, const std::optional<PhysicalUnits>& u, int decimals) {
  std::string t = decimals >= 0 ? fixed(x, decimals) : three_digits(x);
  if (u) t += " (" + three_digits(u->micrometres(x)) + " µm)";
  return t;
}

std::string force_text(double F, const std::optional<PhysicalUnits>& u) {
  std::string t = three_digits(F);
  if (u) t += " (" + three_digits(u->newtons(F)) + " N)";
  return t;
}

std::string time_text(double tau, const std::optional<PhysicalUnits>& u, int decimals) {
  std::string t = decimals >= 0 ? fixed(tau, decimals) : three_digits(tau);
  if (u) t += " (" + three_digits(u->seconds(tau)) + " s)";
  return t;
}

}  // namespace whirl
