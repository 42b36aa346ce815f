#include "report/map_output.hpp"

#include <cmath>
#include <sstream>

#include "base/number_text.hpp"
#include "report/map_study.hpp"
#include "report/results_json.hpp"

namespace whirl {

std::string param_label(const std::string& key) {
  const std::string name = map_param_name(key);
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
  nlohmann::json out = {{"controller", spec.controller}, {"key", spec.key}, {"values", values}, {"omegas", spec.omegas},
                        {"directions", directions},      {"onset", onset},  {"struck", struck}, {"slope", slope}};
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
  in.param_label = param_label(spec.key);
  in.param_key = spec.key;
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

const char* to_string(OnsetDriver driver) {
  switch (driver) {
    case OnsetDriver::mean_gain: return "mean gain";
    case OnsetDriver::modulation: return "modulation";
    case OnsetDriver::both: break;
  }
  return "both";
}

std::string follows_text(OnsetDriver driver) {
  return driver == OnsetDriver::both ? "both the mean gain and the modulation"
                                     : std::string("the ") + to_string(driver);
}

std::optional<OnsetAttribution> attribute_onset(const MapResult& mean_map, const MapResult& modulation_map,
                                                double mean_from, double mean_to, double modulation_step) {
  const OnsetSlope mean = onset_slope(mean_map.chains, mean_map.spec.directions.front());
  const OnsetSlope modulation = onset_slope(modulation_map.chains, modulation_map.spec.directions.front());
  if (mean.rows < 2 || modulation.rows < 2 || !std::isfinite(mean.slope) || !std::isfinite(modulation.slope))
    return std::nullopt;
  OnsetAttribution a;
  a.mean_key = mean_map.spec.key;
  a.mean_fit = mean;
  a.modulation_fit = modulation;
  a.mean_from = mean_from;
  a.mean_to = mean_to;
  a.mean_step = mean_to - mean_from;
  a.modulation_step = modulation_step;
  a.mean_slope = mean.slope;
  a.modulation_slope = modulation.slope;
  const auto within = [](double v, const OnsetSlope& fit) {
    const double slack = 1e-9 * std::max(1.0, std::abs(fit.value_to - fit.value_from));
    return v >= std::min(fit.value_from, fit.value_to) - slack && v <= std::max(fit.value_from, fit.value_to) + slack;
  };
  a.steps_inside = within(mean_from, mean) && within(mean_to, mean) && within(0.0, modulation) &&
                   within(modulation_step, modulation);
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  const auto shown = [](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; };  // no "-0.000"
  const std::string mean_name = map_param_name(mean_map.spec.key);
  const std::string slopes_text = [&] {
    std::ostringstream t;
    t.setf(std::ios::fixed);
    t.precision(3);
    t << shown(a.mean_slope) << " per unit of mean gain (" << mean.rows << " rows, " << mean_name << " "
      << decimal_text(mean.value_from) << "–" << decimal_text(mean.value_to) << ") and by " << shown(a.modulation_slope)
      << " per unit of P2 (" << modulation.rows << " rows, " << decimal_text(modulation.value_from) << "–"
      << decimal_text(modulation.value_to) << ")";
    return t.str();
  }();
  a.slopes_sentence = "Inside the maps the onset moves by " + slopes_text + ".";
  if (!a.steps_inside) {
    a.mean_shift = a.modulation_shift = a.mean_share = std::nan("");
    s << "Inside the maps the onset moves by " << slopes_text << ". The step from PD to TVS (" << mean_name << " "
      << decimal_text(mean_from) << " to " << decimal_text(mean_to) << ", P2 0 to " << decimal_text(modulation_step)
      << ") leaves the values the fits used, and the onset is not linear in the gain (it follows √(gain − 1 − α/2)), "
         "so the maps do not say how much of the delay each step buys.";
    a.sentence = s.str();
    return a;
  }
  a.mean_shift = mean.slope * a.mean_step;
  a.modulation_shift = modulation.slope * modulation_step;
  const double total = std::abs(a.mean_shift) + std::abs(a.modulation_shift);
  const double mean_share = total > 0 ? std::abs(a.mean_shift) / total : 0.0;
  a.mean_share = mean_share;
  a.verdict = mean_share >= 0.8   ? OnsetDriver::mean_gain
              : mean_share <= 0.2 ? OnsetDriver::modulation
                                  : OnsetDriver::both;
  s << "The onset follows " << follows_text(a.verdict) << ": across the maps it moves by " << slopes_text
    << ", so the step in mean gain from PD to TVS (" << decimal_text(a.mean_step) << ") shifts it by "
    << shown(a.mean_shift) << " and the modulation (P2 = " << decimal_text(modulation_step) << ") by "
    << shown(a.modulation_shift) << " (" << std::lround(100 * mean_share)
    << " % of the combined shift from the mean gain).";
  a.sentence = s.str();
  return a;
}

}  // namespace whirl
