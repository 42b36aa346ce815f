#include "report/envelope.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"

namespace whirl {

const char* to_string(Regime regime) {
  switch (regime) {
    case Regime::synchronous: return "synchronous";
    case Regime::non_synchronous: return "non-synchronous";
    case Regime::struck: break;
  }
  return "struck-stator";
}

namespace {

Regime regime_of(const ResponseClass& response) {
  if (response.kind == ResponseKind::struck_stator || response.kind == ResponseKind::diverged) return Regime::struck;
  return response.synchronous() ? Regime::synchronous : Regime::non_synchronous;
}

}  // namespace

const std::vector<SpeedBand>& DirectionEnvelope::bands(Regime regime) const {
  return regime == Regime::synchronous ? synchronous : regime == Regime::non_synchronous ? non_synchronous : struck;
}

double DirectionEnvelope::width(Regime regime) const {
  double total = 0.0;
  for (const SpeedBand& b : bands(regime)) total += b.speeds * grid_step;
  return total;
}

const SpeedBand* DirectionEnvelope::widest(Regime regime) const {
  const SpeedBand* best = nullptr;
  for (const SpeedBand& b : bands(regime))
    if (!best || b.speeds > best->speeds) best = &b;
  return best;
}

const DirectionEnvelope* ControllerEnvelope::direction(Direction d) const {
  for (const DirectionEnvelope& e : directions)
    if (e.direction == d) return &e;
  return nullptr;
}

DirectionEnvelope direction_envelope(const ChainResult& chain) {
  DirectionEnvelope e;
  e.direction = chain.spec.direction;
  const auto& speeds = chain.speeds;
  if (speeds.size() >= 2) e.grid_step = (speeds.back().Omega - speeds.front().Omega) / (speeds.size() - 1.0);
  std::vector<SpeedBand>* open = nullptr;
  Regime open_regime = Regime::synchronous;
  for (const SpeedResult& s : speeds) {
    const Regime regime = regime_of(s.classification.response);
    if (open && regime == open_regime) {
      open->back().to = s.Omega;
      ++open->back().speeds;
      continue;
    }
    std::vector<SpeedBand>& list = regime == Regime::synchronous       ? e.synchronous
                                   : regime == Regime::non_synchronous ? e.non_synchronous
                                                                       : e.struck;
    list.push_back({s.Omega, s.Omega, 1});
    open = &list;
    open_regime = regime;
  }
  return e;
}

std::vector<HysteresisBand> hysteresis_bands(const ChainResult& up, const ChainResult& down) {
  std::vector<HysteresisBand> out;
  const std::size_t n = std::min(up.speeds.size(), down.speeds.size());
  bool open = false;
  for (std::size_t i = 0; i < n; ++i) {
    const SpeedResult& a = up.speeds[i];
    const SpeedResult& b = down.speeds[i];
    // A differing grid would compare different speeds: stop there rather than invent a band.
    if (std::abs(a.Omega - b.Omega) > 1e-12 * std::max(1.0, std::abs(a.Omega))) break;
    const Regime ru = regime_of(a.classification.response), rd = regime_of(b.classification.response);
    if (ru == rd) {
      open = false;
      continue;
    }
    if (open && out.back().up == ru && out.back().down == rd) {
      out.back().to = a.Omega;
    } else {
      out.push_back({a.Omega, a.Omega, ru, rd});
      open = true;
    }
  }
  return out;
}

ControllerEnvelope controller_envelope(const std::string& controller, const std::string& label,
                                       const std::vector<ChainResult>& chains) {
  ControllerEnvelope e;
  e.controller = controller;
  e.label = label;
  const ChainResult* up = nullptr;
  const ChainResult* down = nullptr;
  for (const ChainResult& c : chains) {
    e.directions.push_back(direction_envelope(c));
    (c.spec.direction == Direction::up ? up : down) = &c;
  }
  if (up && down) e.hysteresis = hysteresis_bands(*up, *down);
  return e;
}

std::vector<SpeedBand> CensusEnvelope::safe_within(double from, double to) const {
  std::vector<SpeedBand> out;
  bool open = false;
  for (std::size_t i = 0; i < speeds.size() && i < verdicts.size(); ++i) {
    const bool safe = speeds[i] >= from && speeds[i] <= to && verdicts[i] != EnvelopeVerdict::no_safe_attractor;
    if (safe && open) {
      out.back().to = speeds[i];
      ++out.back().speeds;
    } else if (safe) {
      out.push_back({speeds[i], speeds[i], 1});
    }
    open = safe;
  }
  return out;
}

namespace {

std::string span(double from, double to, const std::optional<PhysicalUnits>& u = std::nullopt) {
  std::string rpm;
  if (u) {
    const std::string a = digit_groups(std::llround(u->rpm(from))), b = digit_groups(std::llround(u->rpm(to)));
    rpm = " (" + (a == b ? a : a + "–" + b) + " rpm)";
  }
  if (from == to) return fixed(from, 2) + rpm;
  const int digits = fixed(from, 2) == fixed(to, 2) ? 3 : 2;
  return fixed(from, digits) + "–" + fixed(to, digits) + rpm;
}

}  // namespace

std::string basin_text(const BasinInterval& b) {
  auto percent = [](double fraction) { return fixed(100.0 * fraction, 0); };
  return percent(b.fraction) + "% [" + percent(b.low) + "–" + percent(b.high) + "%]";
}

std::string census_bands_text(const CensusEnvelope& census, EnvelopeVerdict verdict,
                              const std::optional<PhysicalUnits>& u) {
  std::string out;
  for (const EnvelopeBand& b : census.bands)
    if (b.verdict == verdict) out += (out.empty() ? "" : ", ") + span(b.from, b.to, u);
  return out.empty() ? "—" : out;
}

std::string worst_unsafe_text(const CensusEnvelope& census, const std::optional<PhysicalUnits>& u) {
  const EnvelopeBand* worst = nullptr;
  for (const EnvelopeBand& b : census.bands)
    if (b.verdict == EnvelopeVerdict::safe_if_reached &&
        (!worst || b.worst_unsafe.fraction > worst->worst_unsafe.fraction))
      worst = &b;
  if (!worst) return "—";
  return basin_text(worst->worst_unsafe) + " at Ω = " + fixed(worst->worst_unsafe_omega, 3) +
         (u ? " (" + digit_groups(std::llround(u->rpm(worst->worst_unsafe_omega))) + " rpm)" : std::string());
}

std::string coexisting_safe_text(const CensusEnvelope& census, const std::vector<SpeedBand>& struck,
                                 const std::optional<PhysicalUnits>& u) {
  std::string out;
  for (const SpeedBand& s : struck)
    for (const SpeedBand& b : census.safe_within(s.from, s.to))
      out += (out.empty() ? "" : ", ") + span(b.from, b.to, u);
  return out.empty() ? out : "safe attractor coexists at " + out;
}

CensusEnvelope census_envelope(const std::vector<SpeedCensus>& speeds, const std::vector<EnvelopeBand>& bands,
                               const CensusSettings& settings, const SafetyLimits& limits) {
  CensusEnvelope e;
  for (const SpeedCensus& c : speeds) {
    e.speeds.push_back(c.Omega);
    e.verdicts.push_back(envelope_verdict(c, limits));
  }
  e.bands = bands;
  e.starts = settings.starts;
  e.position_radius = settings.position_radius;
  e.velocity_bound = settings.velocity_bound;
  e.limits = limits;
  return e;
}

}  // namespace whirl
