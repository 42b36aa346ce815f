#include "study/map_study.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/number_text.hpp"
#include "base/strings.hpp"
#include "study/run_settings.hpp"
#include "study/study_schema.hpp"

namespace whirl {

namespace {

// The keys a map may vary (the schema's mappable keys: every number that changes a chain's result), in words.
std::string key_rule() {
  std::vector<std::string> names;
  for (const StudyKey& k : study_keys())
    if (k.mappable) names.emplace_back(k.key);
  return "a numeric model, controller or simulation key: " + join(names, ", ");
}

// Shortest text that reads back as the same double; integral values as TOML integers, so that integer keys
// (simulation.transient_periods) take them.
std::string value_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return round_trip_text(v);
}

// Refuses a key no map can vary, naming it; `controller` is the map's controller.
void check_key(const std::string& key, const std::string& controller, const std::string& where) {
  const std::vector<std::string> parts = split(key, '.');
  const auto refuse = [&](const std::string& why) { throw StudyError(where, key, why); };
  if (parts.size() == 3 && parts[0] == "controller" && parts[1] != controller)
    refuse("--param " + key + " is a key of controller " + parts[1] + ", not of the mapped controller " + controller +
           " (use controller." + controller + "." + parts[2] + ")");
  if (const StudyKey* k = find_study_key(key); k && k->mappable && key.find('[') == std::string::npos) return;
  refuse("--param KEY must be " + key_rule() + " (got " + key + ")");
}

// A grid range of the map, or a StudyError naming `option` (e.g. "--omega", "--param controller.tvs.P2").
GridRange grid_range(const std::string& text, const std::string& where, const std::string& option, int max_count) {
  std::string error;
  const std::optional<GridRange> range = parse_grid_range(text, option, max_count, error);
  if (!range) throw StudyError(where, option, error);
  return *range;
}

}  // namespace

MapParameter parse_map_parameter(const std::string& key) {
  MapParameter param;
  param.key = key;
  const std::size_t dot = key.rfind('.');
  param.field = dot == std::string::npos ? key : key.substr(dot + 1);
  param.target = key.starts_with("controller.")   ? MapTarget::controller
                 : key.starts_with("simulation.") ? MapTarget::simulation
                                                  : MapTarget::model;
  return param;
}

MapSpec build_map(const Study& study, const MapRequest& request) {
  const std::string& where = request.where.empty() ? study.path.string() : request.where;
  const ControllerSpec* controller = study.find_controller(request.controller);
  if (!controller)
    throw StudyError(where, "controller", "--controller " + request.controller + " is not a controller of the study");
  const std::size_t eq = request.param.find('=');
  if (eq == std::string::npos)
    throw StudyError(where, "param", "--param must read KEY=FROM:TO:COUNT (got " + request.param + ")");
  MapSpec spec;
  spec.controller = controller->name;
  const std::string key = request.param.substr(0, eq);
  check_key(key, spec.controller, where);
  spec.param = parse_map_parameter(key);
  const GridRange values = grid_range(request.param.substr(eq + 1), where, "--param " + key, 10000);

  SweepSpec sweep = study.sweep;
  if (!request.omega.empty()) {
    std::string error;
    const std::optional<GridRange> range = parse_omega_range(request.omega, error);
    if (!range) throw StudyError(where, "omega", error);
    const GridRange& omega = *range;
    sweep.from = omega.from, sweep.to = omega.to, sweep.count = omega.count;
  }
  spec.omegas = sweep.omegas();
  spec.directions = request.directions.value_or(sweep.directions);
  spec.onset_tol = study.sweep.onset_tol;

  // Each value as an override on top of the study's own: validated exactly as `--set KEY=VALUE` is.
  for (const double v : values.values()) {
    std::vector<std::string> overrides = study.overrides;
    overrides.push_back(key + "=" + value_text(v));
    Study row_study;
    try {
      row_study = load_study(study.path, overrides);
    } catch (const StudyError& e) {
      throw StudyError(where, key, "map over " + key + " at " + value_text(v) + ": " + e.what());
    }
    const ControllerSpec* row_controller = row_study.find_controller(spec.controller);
    spec.rows.push_back({v, row_study.rotor, row_controller->gains, sweep_settings(row_study, sweep.section_points)});
  }
  return spec;
}

std::vector<double> map_natural_frequency(const MapSpec& spec) {
  const MapParameter& param = spec.param;
  const bool stiffness = param.target == MapTarget::controller && (param.field == "p" || param.field == "P1");
  if (!stiffness && param.key != "model.alpha") return {};
  std::vector<double> out;
  for (const MapRow& row : spec.rows) {
    const double k = row.gains.mean_gain() - 1.0 - row.rotor.alpha / 2.0;
    out.push_back(k > 0 ? std::sqrt(k) : std::nan(""));
  }
  return out;
}

}  // namespace whirl
