#include "report/envelope.hpp"

#include <cmath>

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

}  // namespace whirl
