#include "cli/transient_output.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include <optional>

#include "output/results_json.hpp"

namespace whirl::cli {

namespace {

nlohmann::json stats_json(const IntegrationStats& s) {
  return {{"steps", s.steps}, {"rejected", s.rejected}, {"rhs_evaluations", s.rhs_evaluations}, {"events", s.events}};
}

}  // namespace

nlohmann::json ramp_json(const std::string& controller, const RampOutcome& o, const PhysicalUnits* units) {
  nlohmann::json branch = nlohmann::json::array();
  for (const RampBranchPoint& p : o.branch)
    branch.push_back({{"omega", p.Omega},
                      {"steady_class", p.steady.label()},
                      {"steady_max_radius", p.steady_radius},
                      {"ramp_max_radius", p.ramp_radius},
                      {"on_branch", p.on_branch}});
  nlohmann::json j = {
      {"controller", controller},
      {"from", o.from},
      {"to", o.to},
      {"rate", o.rate},
      {"direction", o.to > o.from ? "run-up" : "coast-down"},
      {"verdict", o.verdict},
      {"duration", o.duration},
      {"end_tau", o.end_tau},
      {"strike_tau", number_or_null(o.strike_tau)},
      {"strike_omega", number_or_null(o.strike_Omega)},
      {"first_contact_tau", number_or_null(o.first_contact_tau)},
      {"first_contact_omega", number_or_null(o.first_contact_Omega)},
      {"max_radius", o.max_radius},
      {"max_radius_tau", number_or_null(o.max_radius_tau)},
      {"max_radius_omega", number_or_null(o.max_radius_Omega)},
      {"contact_time", o.contact_time},
      {"contacts", o.contacts},
      {"max_contact_force", o.max_contact_force},
      {"max_contact_force_omega", number_or_null(o.max_contact_force_Omega)},
      {"start_class", o.start_class.label()},
      {"start_max_radius", o.start_radius},
      {"left_branch_omega", o.left_branch_Omega ? nlohmann::json(*o.left_branch_Omega) : nlohmann::json()},
      {"branch", branch},
      {"history_rows", o.history.size()},
      {"seconds", o.seconds},
      {"stats", stats_json(o.stats)}};
  if (units) {
    j["rate_rpm_per_s"] = units->rpm_per_second(o.rate);
    j["strike_rpm"] = number_or_null(std::isfinite(o.strike_Omega) ? units->rpm(o.strike_Omega) : o.strike_Omega);
  }
  return j;
}

nlohmann::json drop_json(const std::string& controller, const DropOutcome& o) {
  return {{"controller", controller},
          {"omega", o.Omega},
          {"tau_drop", o.tau_drop},
          {"duration", o.duration},
          {"deceleration", o.deceleration},
          {"supply", o.supply},
          {"start_class", o.start_class.label()},
          {"outcome", to_string(o.outcome)},
          {"end_tau", number_or_null(o.end_tau)},
          {"first_impact_tau", number_or_null(o.first_impact_tau)},
          {"first_impact_speed", number_or_null(o.first_impact_speed)},
          {"first_impact_force", number_or_null(o.first_impact_force)},
          {"max_contact_force", o.max_contact_force},
          {"max_contact_force_tau", number_or_null(o.max_contact_force_tau)},
          {"bounces", o.bounces},
          {"sustained_contact_tau", number_or_null(o.sustained_contact_tau)},
          {"settled_contact_fraction", o.contact_fraction},
          {"angular_momentum", o.angular_momentum},
          {"whirl_direction", o.whirl_direction},
          {"whirl_frequency", number_or_null(o.whirl_frequency)},
          {"mean_whirl_rate", number_or_null(o.mean_whirl_rate)},
          {"settled_turns", o.window_turns},
          {"settled_state", o.settled_state},
          {"max_radius", o.max_radius},
          {"history_rows", o.history.size()},
          {"seconds", o.seconds},
          {"stats", stats_json(o.stats)}};
}

void write_history_header(std::ostream& out, bool with_rate) {
  out << "tau,omega,x,y,vx,vy,r,contact_force" << (with_rate ? ",rate" : "") << '\n';
}

void write_history(std::ostream& out, const std::vector<HistorySample>& history, double rate) {
  out.precision(10);
  for (const HistorySample& h : history) {
    const State& s = h.s;
    out << h.tau << ',' << h.Omega << ',' << s[0] << ',' << s[1] << ',' << s[2] << ',' << s[3] << ','
        << std::sqrt(s[0] * s[0] + s[1] * s[1]) << ',' << h.contact_force;
    if (rate >= 0.0) out << ',' << rate;
    out << '\n';
  }
}

}  // namespace whirl::cli
