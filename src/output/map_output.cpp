#include "output/map_output.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/number_text.hpp"
#include "output/results_json.hpp"
#include "study/map_study.hpp"

namespace whirl {

std::string param_label(const MapParameter& param) {
  const std::string& name = param.field;
  if (name == "P1") return "P_1";
  if (name == "P2") return "P_2";
  if (name == "alpha") return "α";
  if (name == "mu") return "μ";
  if (name == "Kc") return "K_c";
  if (name == "i_max") return "i_{max}";
  return name;
}

std::string map_csv(const MapResult& map) {
  std::ostringstream out;
  out.precision(10);
  out << "param,omega,direction,class,period,max_radius\n";
  for (const MapChain& chain : map.chains)
    for (const MapSpeed& s : chain.speeds) {
      out << chain.value << ',' << s.Omega << ',' << to_string(chain.direction) << ',' << s.response.label() << ',';
      if (s.response.kind == ResponseKind::periodic) out << s.response.period;
      out << ',' << s.max_radius << '\n';
    }
  return out.str();
}

nlohmann::json map_json(const MapResult& map) {
  const MapSpec& spec = map.spec;
  nlohmann::json values = nlohmann::json::array(), directions = nlohmann::json::array();
  for (const MapRow& row : spec.rows) values.push_back(row.value);
  for (Direction d : spec.directions) directions.push_back(to_string(d));
  nlohmann::json onset = nlohmann::json::object(), struck = nlohmann::json::object(), slope = nlohmann::json::object();
  for (Direction d : spec.directions) {
    onset[to_string(d)] = nlohmann::json::array();
    struck[to_string(d)] = nlohmann::json::array();
    const OnsetSlope fit = onset_slope(map.chains, d);
    slope[to_string(d)] = {{"slope", number_or_null(fit.slope)}, {"rows", fit.rows}};
  }
  for (const MapChain& c : map.chains) {
    onset[to_string(c.direction)].push_back({{"value", c.value}, {"onset", onset_json(c.onset)}});
    nlohmann::json bands = nlohmann::json::array();
    for (const OmegaRange& b : c.struck) bands.push_back({b.lo, b.hi});
    struck[to_string(c.direction)].push_back({{"value", c.value}, {"bands", bands}});
  }
  nlohmann::json out = {
      {"controller", spec.controller}, {"key", spec.param.key}, {"values", values}, {"omegas", spec.omegas},
      {"directions", directions},      {"onset", onset},        {"struck", struck}, {"slope", slope}};
  if (!map.natural_frequency.empty()) {
    nlohmann::json natural = nlohmann::json::array();
    for (double w : map.natural_frequency) natural.push_back(number_or_null(w));
    out["natural_frequency"] = natural;
  }
  if (!map.mathieu_unstable.empty()) {
    int unstable = 0;
    for (bool u : map.mathieu_unstable) unstable += u ? 1 : 0;
    out["mathieu_unstable_cells"] = unstable;
  }
  return out;
}

RegimeMapInput regime_map_input(const MapResult& map, const ControllerLook& look) {
  const MapSpec& spec = map.spec;
  RegimeMapInput in;
  in.controller = look;
  in.param_label = param_label(spec.param);
  in.param_key = spec.param.key;
  in.omega = spec.omegas;
  for (const MapRow& row : spec.rows) in.values.push_back(row.value);
  if (spec.directions.size() > 1) in.direction = spec.directions.front();
  for (const MapChain& c : map.chains) {
    if (c.direction != spec.directions.front()) continue;
    for (const MapSpeed& s : c.speeds) in.response_class.push_back(s.response);
  }
  for (Direction d : spec.directions) {
    MapOnsetCurve curve{d, {}, {}};
    for (const MapChain& c : map.chains) {
      if (c.direction != d) continue;
      curve.value.push_back(c.value);
      curve.onset.push_back(c.onset.found ? c.onset.refined : std::nan(""));
    }
    in.onsets.push_back(std::move(curve));
  }
  in.mathieu_unstable = map.mathieu_unstable;
  in.natural_frequency = map.natural_frequency;
  in.study_value = map.study_value;
  return in;
}

}  // namespace whirl
