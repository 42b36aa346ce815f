#include "output/results_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace whirl {

namespace {

nlohmann::json to_json(const State& s) { return {s[0], s[1], s[2], s[3]}; }  // [x, y, x', y']

// [[re, im], …], largest modulus first
nlohmann::json multipliers_json(const PeriodicOrbit& orbit) {
  nlohmann::json list = nlohmann::json::array();
  if (!orbit.converged) return list;
  for (const auto& m : orbit.multipliers) list.push_back({m.real(), m.imag()});
  return list;
}

nlohmann::json stats_json(const IntegrationStats& s) {
  return {{"steps", s.steps},
          {"rejected", s.rejected},
          {"rhs_evaluations", s.rhs_evaluations},
          {"events", s.events},
          {"event_polish_steps", s.event_polish_steps}};
}

}  // namespace

nlohmann::json peaks_json(const std::vector<Peak>& peaks) {
  nlohmann::json list = nlohmann::json::array();
  for (const Peak& p : peaks)
    list.push_back({{"frequency", p.frequency}, {"power_db", p.power_db}, {"label", p.label}});
  return list;
}

nlohmann::json speed_json(const SpeedResult& speed) {
  const Classification& c = speed.classification;
  nlohmann::json points = nlohmann::json::array();
  for (const State& s : speed.section) points.push_back(to_json(s));
  const bool periodic = c.response.kind == ResponseKind::periodic;
  return {{"omega", speed.Omega},
          {"class", c.response.label()},
          {"period", periodic ? nlohmann::json(c.response.period) : nlohmann::json()},
          {"evidence", c.evidence},
          {"poincare", points},
          {"multipliers", periodic ? multipliers_json(c.orbit) : nlohmann::json::array()},
          {"max_multiplier", periodic && c.orbit.converged ? nlohmann::json(c.orbit.max_multiplier) : nlohmann::json()},
          {"lyapunov", number_or_null(c.lyapunov)},
          {"max_radius", speed.max_radius},
          {"contact_fraction", speed.contact_fraction},
          {"struck_tau", c.response.kind == ResponseKind::struck_stator || c.response.kind == ResponseKind::diverged
                             ? number_or_null(speed.end_tau)
                             : nlohmann::json()},
          {"transient_periods", speed.transient_periods},
          {"settled", speed.settled},
          {"stats", stats_json(speed.stats)}};
}

nlohmann::json orbit_json(const std::string& controller, const SpeedResult& speed, const std::vector<Peak>& peaks) {
  nlohmann::json j = speed_json(speed);
  j["controller"] = controller;
  j["peaks"] = peaks_json(peaks);
  nlohmann::json refined = nlohmann::json::array();
  if (speed.classification.response.kind == ResponseKind::periodic)
    for (const State& s : speed.classification.orbit.points) refined.push_back(to_json(s));
  j["orbit"] = refined;  // the Newton-refined period-n section points
  return j;
}

nlohmann::json onset_json(const Onset& onset) {
  if (!onset.found) return nullptr;
  return {{"omega", onset.refined},
          {"grid", onset.first_grid},
          {"last_synchronous", onset.last_synchronous},
          {"class_after", onset.after.label()},
          {"bisection_steps", onset.bisection_steps}};
}

nlohmann::json intervals_json(const std::vector<RegimeInterval>& intervals) {
  nlohmann::json list = nlohmann::json::array();
  for (const RegimeInterval& r : intervals)
    list.push_back({{"from", r.from}, {"to", r.to}, {"class", r.response.label()}});
  return list;
}

}  // namespace whirl
