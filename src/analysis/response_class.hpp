// What kind of response a settled run is, as a value: the class analysis/classify.cpp decides and the figures
// colour and order (header-only, so the figure layer names it without linking the analysis).
#pragma once

#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>

namespace whirl {

// `unresolved`: the integrator could not finish this speed within its step budget (or its step size fell to
// the rounding floor). A result with its reason, never an onset; the chain goes on from the initial state.
enum class ResponseKind { periodic, quasi_periodic, chaotic, struck_stator, diverged, unresolved };

struct ResponseClass {
  ResponseKind kind = ResponseKind::periodic;
  int period = 0;             // n for period-n, else 0
  std::string label() const;  // "period-3", "quasi-periodic", "chaotic", "struck-stator", "diverged", "unresolved"
  bool synchronous() const { return kind == ResponseKind::periodic && period == 1; }
  bool operator==(const ResponseClass&) const = default;
};

inline std::string ResponseClass::label() const {
  switch (kind) {
    case ResponseKind::periodic: return "period-" + std::to_string(period);
    case ResponseKind::quasi_periodic: return "quasi-periodic";
    case ResponseKind::chaotic: return "chaotic";
    case ResponseKind::struck_stator: return "struck-stator";
    case ResponseKind::diverged: return "diverged";
    case ResponseKind::unresolved: return "unresolved";
  }
  return "?";
}

// Parse a label back ("synchronous" is period-1); throws std::invalid_argument for anything else.
inline ResponseClass parse_response_class(const std::string& label) {
  if (label == "synchronous") return {ResponseKind::periodic, 1};
  if (label == "quasi-periodic") return {ResponseKind::quasi_periodic, 0};
  if (label == "chaotic") return {ResponseKind::chaotic, 0};
  if (label == "struck-stator") return {ResponseKind::struck_stator, 0};
  if (label == "diverged") return {ResponseKind::diverged, 0};
  if (label == "unresolved") return {ResponseKind::unresolved, 0};
  if (label.starts_with("period-")) {  // n ≥ 1 in plain digits: not "period-03", "period-+3" or "period- 3"
    const std::string_view digits = std::string_view(label).substr(7);
    int n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec == std::errc() && end == digits.data() + digits.size() && n >= 1 && digits[0] != '0')
      return {ResponseKind::periodic, n};
  }
  throw std::invalid_argument("unknown response class '" + label + "'");
}

}  // namespace whirl
