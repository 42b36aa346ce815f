#include "study/transient_study.hpp"

#include <string>

#include "base/number_text.hpp"
#include "study/schema_reader.hpp"

namespace whirl {

namespace {

using namespace toml_reader;

std::string known_controllers(const Study& study) {
  std::vector<std::string> names;
  for (const auto& c : study.controllers) names.push_back(c.name);
  return "a controller of the study (" + join(names, ", ") + ")";
}

std::string read_controller(const Section& t, const Study& study, const std::string& why) {
  std::string name = t.required_string("controller", why);
  if (!study.find_controller(name)) t.fail_value(t.node("controller"), t.key("controller"), known_controllers(study));
  return name;
}

}  // namespace

void read_runups(const Section& top, Study& study) {
  top.for_each_table("runup", "an array of tables ([[runup]])", [&](const Section& t) {
    schema::allow(t);
    const std::string why = "a run-up needs controller, from, to and rates";
    RunupSpec spec;
    spec.controller = read_controller(t, study, why);
    spec.from = schema::required_number(t, "from", why);
    spec.to = schema::required_number(t, "to", why);
    if (const auto problem = ramp_ends_problem(spec.from, spec.to)) t.fail_value(t.node("to"), t.key("to"), *problem);
    // The rates as |dΩ/dτ| (rates) or, with [units], in rpm/s (rates_rpm_per_s): exactly one of the two.
    const bool physical = t.node("rates_rpm_per_s") != nullptr;
    if (physical && t.node("rates"))
      t.fail_value(t.node("rates_rpm_per_s"), t.key("rates_rpm_per_s"),
                   "given without rates (one of rates, in dΩ/dτ, or rates_rpm_per_s, in rpm/s)");
    if (physical && !study.units)
      t.fail_value(t.node("rates_rpm_per_s"), t.key("rates_rpm_per_s"),
                   "given with a [units] table (rpm/s needs the machine's ω_n), or use rates (dΩ/dτ)");
    const std::string name = physical ? "rates_rpm_per_s" : "rates";
    const std::string list =
        physical ? "a non-empty array of rates > 0 in rpm/s" : "a non-empty array of rates |dΩ/dτ| > 0";
    const toml::array* rates = t.array(name, list);
    if (!rates) t.fail_missing("rates", why + " (or rates_rpm_per_s with [units])");
    if (rates->empty()) t.fail_value(t.node(name), t.key(name), list);
    for (std::size_t i = 0; i < rates->size(); ++i) {
      const std::string key = t.key(name) + "[" + std::to_string(i) + "]";
      const double given = t.to_number(rates->get(i), key, any_real);
      const double rate = physical ? study.units->rate_from_rpm_per_second(given) : given;
      if (const auto problem = ramp_rate_problem(spec.from, spec.to, rate, study.simulation.solver.step_budget))
        t.fail_value(rates->get(i), key, *problem);
      spec.rates.push_back(rate);
    }
    spec.samples_per_period = schema::integer(t, "samples_per_period", spec.samples_per_period);
    spec.branch_speeds = schema::integer(t, "branch_speeds", spec.branch_speeds);
    if (spec.branch_speeds == 1) t.fail_value(t.node("branch_speeds"), t.key("branch_speeds"), "0 (off) or ≥ 2");
    study.runups.push_back(std::move(spec));
  });
}

void read_drop(const Section& top, Study& study) {
  const Section d = top.sub("drop");
  if (!d.table()) return;
  schema::allow(d);
  DropSpec spec;
  spec.controller = d.string("controller", study.controllers.front().name);
  if (!study.find_controller(spec.controller))
    d.fail_value(d.node("controller"), d.key("controller"), known_controllers(study));
  spec.omega = schema::number(d, "omega", spec.omega);
  spec.tau = schema::number(d, "tau", spec.tau);
  spec.duration = schema::number(d, "duration", spec.duration);
  spec.bias_on = schema::choice(d, "bias", "off") == "on";
  spec.deceleration = schema::number(d, "deceleration", spec.deceleration);
  if (const auto problem = drop_coast_problem(spec.omega, spec.deceleration, spec.duration))
    d.fail_value(d.node("deceleration"), d.key("deceleration"), *problem);
  spec.samples_per_period = schema::integer(d, "samples_per_period", spec.samples_per_period);
  if (d.node("W")) {
    spec.W = d.number("W", 0.0, any_real);
    if (const auto problem = drop_gravity_problem(*spec.W)) d.fail_value(d.node("W"), d.key("W"), *problem);
  } else if (const auto problem = drop_gravity_problem(study.rotor.W)) {
    const toml::node* w = find_path(*top.table(), "model.W");
    top.fail(w ? w : d.table(), "model.W",
             "model.W must be " + *problem + " (got " + (w ? format_node(*w) : std::string("0, the default")) +
                 "; or set drop.W, the gravity of the drop alone)");
  }
  study.drop = std::move(spec);
}

}  // namespace whirl
