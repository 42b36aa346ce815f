#include "report/transients.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "base/number_text.hpp"
#include "report/json_number.hpp"
#include "report/units_text.hpp"

namespace whirl {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool struck_kind(const ResponseClass& c) {
  return c.kind == ResponseKind::struck_stator || c.kind == ResponseKind::diverged;
}

RampFate fate_of(const RampRow& row) {
  const std::string& v = row.ramp.verdict;
  if (v == "strikes-stator" || v == "struck-at-start" || v == "diverged") return RampFate::strikes;
  if (v != "passes" && v != "contacts") return RampFate::unresolved;
  if (!row.compared) return RampFate::through;
  return row.ramp.left_branch_Omega ? RampFate::inertia : RampFate::follows;
}

// The first speed in [from, to] where the report's steady sweep in that direction strikes the stator.
std::optional<double> steady_strike(const ChainResult* chain, double from, double to) {
  if (!chain) return std::nullopt;
  const double lo = std::min(from, to), hi = std::max(from, to);
  std::optional<double> first;
  for (const SpeedResult& s : chain->speeds)
    if (s.Omega >= lo && s.Omega <= hi && struck_kind(s.classification.response))
      if (!first || (to > from ? s.Omega < *first : s.Omega > *first)) first = s.Omega;
  return first;
}

std::string list_rates(const std::vector<double>& rates, const std::optional<PhysicalUnits>& u) {
  std::string out;
  for (std::size_t i = 0; i < rates.size(); ++i)
    out += (i == 0 ? "" : i + 1 == rates.size() ? " and " : ", ") + rate_text(rates[i], u);
  return out;
}

std::string drop_sentence(const DropReport& d, const RotorParams& rotor, const std::optional<PhysicalUnits>& u) {
  const DropOutcome& o = d.outcome;
  std::string s = "Drop: " + d.label + " at Ω = " + speed_text(o.Omega, u) + " under W = " + decimal_text(d.W) +
                  (d.W_from_drop ? " (drop.W)" : "") + ", the " + (o.supply == "off" ? "bias and control" : "control") +
                  " current cut at τ = " + decimal_text(o.tau_drop) + ": ";
  if (std::isfinite(o.first_impact_tau))
    s += "first impact Δτ = " + time_text(o.first_impact_tau - o.tau_drop, u) + " after the cut, at radial speed " +
         three_digits(o.first_impact_speed) +
         (u ? " (" + three_digits(o.first_impact_speed * u->g0 * u->omega_n) + " m/s)" : std::string()) +
         " with force " + force_text(o.first_impact_force, u) + "; largest contact force " +
         force_text(o.max_contact_force, u) + "; " + std::to_string(o.bounces) + " bounce" +
         (o.bounces == 1 ? "" : "s") + (std::isfinite(o.sustained_contact_tau) ? " before sustained contact" : "");
  else
    s += "it never touched the auxiliary bearing";
  if (o.settled_state == "struck-stator") {
    s += "; it strikes the stator at τ = " + fixed(o.end_tau, 1);
    const double sag = d.W / rotor.Kc;  // the ring's static deflection under the weight alone
    if (rotor.clearance + sag >= 0.98)
      s += " — the auxiliary bearing cannot carry the weight: its static sag W/Kc = " + length_text(sag, u) +
           " beyond the clearance c = " + length_text(rotor.clearance, u) +
           " would put the rotor centre at r = " + three_digits(rotor.clearance + sag) + ", past the pole face at 0.98";
    else
      s += " (the auxiliary bearing does not hold the rotor off the stator)";
  } else if (o.settled_state == "diverged" || o.settled_state == "unresolved")
    s += "; the run ended " + o.settled_state;
  else
    s += "; it settles " + o.settled_state + (o.whirl_direction != "none" ? ", whirling " + o.whirl_direction : "") +
         (std::isfinite(o.whirl_frequency)
              ? " at " + three_digits(o.whirl_frequency) + " ω_n" +
                    (u ? " (" + three_digits(u->hz(o.whirl_frequency)) + " Hz)" : std::string()) + ", " +
                    three_digits(o.whirl_frequency / o.Omega) + "× the spin"
              : std::string());
  return s + ".";
}

}  // namespace

const char* to_string(RampFate fate) {
  switch (fate) {
    case RampFate::strikes: return "strikes";
    case RampFate::follows: return "follows the branch";
    case RampFate::inertia: return "through on inertia";
    case RampFate::through: return "through";
    case RampFate::unresolved: break;
  }
  return "unresolved";
}

std::string critical_rate_sentence(const CriticalRate& c, const std::optional<PhysicalUnits>& u) {
  std::vector<double> struck, through;
  for (std::size_t i = 0; i < c.rates.size(); ++i) {
    if (c.fates[i] == RampFate::strikes)
      struck.push_back(c.rates[i]);
    else if (c.fates[i] != RampFate::unresolved)
      through.push_back(c.rates[i]);
  }
  const std::string head =
      c.label + " " + c.direction + " " + speed_band_text(c.from, c.to, u) + " at dΩ/dτ = " + list_rates(c.rates, u);
  if (struck.empty() && through.empty()) return head + ": no ramp resolved, so no critical rate.";
  if (struck.empty()) return head + ": it gets through at every rate run, so these rates bracket no critical rate.";
  std::string strikes = "it strikes the stator at " + list_rates(struck, u) + " (Ω* = ";
  for (std::size_t i = 0; i < c.strike_omegas.size(); ++i)
    strikes +=
        (i ? ", " : "") + (std::isfinite(c.strike_omegas[i]) ? fixed(c.strike_omegas[i], 3) : std::string("at start"));
  strikes += ")";
  if (through.empty())
    return head + ": " + strikes + ". No rate run is fast enough to get through on inertia, nor slow enough to " +
           "follow a stable branch through: the rates bracket no critical rate (a ramp faster than " +
           rate_text(struck.back(), u) + " may get through).";
  if (!c.monotone) {
    std::string parts;
    for (std::size_t i = 0; i < c.rates.size(); ++i)
      parts += std::string(i ? ", " : "") + rate_text(c.rates[i], u) + " " + to_string(c.fates[i]);
    return head + ": the outcome is not monotone in the rate (" + parts +
           "), so the rates bracket no single critical rate.";
  }
  std::string s = head + ": ";
  if (std::isfinite(c.follows_to))
    s += "at " + rate_text(c.follows_to, u) + " and slower it follows its steady branch; ";
  s += strikes;
  if (std::isfinite(c.through_from)) s += "; from " + rate_text(c.through_from, u) + " it gets through on inertia";
  s += ". ";
  if (std::isfinite(c.through_from))
    s += "Critical rate: between " + rate_text(c.strikes_to, u) + " and " + rate_text(c.through_from, u);
  if (std::isfinite(c.follows_to))
    s += std::string(std::isfinite(c.through_from) ? ", and a lower one" : "Critical rate") + " between " +
         rate_text(c.follows_to, u) + " and " + rate_text(c.strikes_from, u) + ", below which it follows the branch";
  if (!std::isfinite(c.follows_to))
    s += std::string(std::isfinite(c.through_from) ? "; n" : "N") +
         "o rate run is slow enough to follow a stable branch through";
  if (!std::isfinite(c.through_from)) s += "; no rate run is fast enough to get through on inertia";
  return s + ".";
}

std::string critical_rate_clause(const CriticalRate& c, const std::optional<PhysicalUnits>& u) {
  bool any_struck = false, any_through = false;
  for (RampFate f : c.fates) {
    any_struck = any_struck || f == RampFate::strikes;
    any_through = any_through || (f != RampFate::strikes && f != RampFate::unresolved);
  }
  const std::string who = c.label + (c.direction == "coast-down" ? " coasting down" : "");
  if (!any_struck && !any_through) return who + " unresolved";
  if (!any_struck) return who + " gets through at every rate run";
  if (!any_through) return who + " strikes at every rate run, up to " + rate_text(c.strikes_to, u);
  if (!c.monotone) return who + " not monotone in the rate";
  const auto bracket = [&](double a, double b) { return rate_band_text(a, b, u); };
  std::string s = who + " critical rate ";
  if (std::isfinite(c.through_from))
    s += bracket(c.strikes_to, c.through_from) + ", slower strikes, faster gets through on inertia";
  else
    s += "not bracketed: strikes at every rate up to " + rate_text(c.strikes_to, u);
  if (std::isfinite(c.follows_to))
    s += ", and below " + bracket(c.follows_to, c.strikes_from) + " it follows its branch";
  return s;
}

void bracket_rates(CriticalRate& c) {
  std::vector<std::size_t> order(c.rates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.rates[a] < c.rates[b]; });
  std::vector<double> rates, omegas;
  std::vector<RampFate> fates;
  for (std::size_t i : order)
    rates.push_back(c.rates[i]), fates.push_back(c.fates[i]), omegas.push_back(c.all_strike_omegas[i]);
  c.rates = rates, c.fates = fates, c.all_strike_omegas = omegas;
  c.strike_omegas.clear();
  for (std::size_t i = 0; i < fates.size(); ++i)
    if (fates[i] == RampFate::strikes) c.strike_omegas.push_back(omegas[i]);
  c.strikes_to = c.through_from = c.follows_to = c.strikes_from = nan;
  c.monotone = true;
  std::optional<std::size_t> first, last;
  for (std::size_t i = 0; i < fates.size(); ++i)
    if (fates[i] == RampFate::strikes) {
      if (!first) first = i;
      last = i;
    }
  if (first) {
    c.strikes_from = rates[*first], c.strikes_to = rates[*last];
    for (std::size_t i = *first; i <= *last; ++i)
      if (fates[i] != RampFate::strikes && fates[i] != RampFate::unresolved) c.monotone = false;
    for (std::size_t i = *last + 1; i < fates.size(); ++i)
      if (fates[i] != RampFate::unresolved) {
        c.through_from = rates[i];
        break;
      }
    for (std::size_t i = *first; i-- > 0;)
      if (fates[i] != RampFate::unresolved) {
        // Below every strike: a critical rate only if it followed its branch (else it too rode through).
        if (fates[i] == RampFate::follows) c.follows_to = rates[i];
        break;
      }
  }
}

TransientReport transient_report(const Study& study, const StudyResults& results) {
  TransientReport out;
  out.units = study.units;
  const TransientRuns& runs = results.transients;
  for (const RunupRun& run : runs.runups) {
    const ControllerResults* r = nullptr;
    for (const ControllerResults& c : results.controllers)
      if (c.spec.name == run.spec.controller) r = &c;
    if (!r) continue;
    const bool up = run.spec.to > run.spec.from;
    const ChainResult* chain = r->chain(up ? Direction::up : Direction::down);
    for (const RampOutcome& ramp : run.ramps) {
      RampRow row;
      row.controller = r->spec.name, row.label = r->spec.label;
      row.direction = up ? "run-up" : "coast-down";
      row.ramp = ramp;
      row.compared = chain != nullptr && ramp.verdict != "struck-at-start";
      if (row.compared) compare_ramp_with_branch(row.ramp, *chain, RunupSettings{}.branch_tolerance);
      row.fate = fate_of(row);
      out.ramps.push_back(std::move(row));
    }
  }
  // One critical rate per controller and direction, over every rate its tables ran.
  for (const RampRow& row : out.ramps) {
    auto it = std::find_if(out.critical.begin(), out.critical.end(), [&](const CriticalRate& c) {
      return c.controller == row.controller && c.direction == row.direction;
    });
    if (it == out.critical.end()) {
      CriticalRate c;
      c.controller = row.controller, c.label = row.label, c.direction = row.direction;
      c.from = row.ramp.from, c.to = row.ramp.to;
      out.critical.push_back(c);
      it = out.critical.end() - 1;
    }
    const bool up = row.direction == "run-up";
    it->from = up ? std::min(it->from, row.ramp.from) : std::max(it->from, row.ramp.from);
    it->to = up ? std::max(it->to, row.ramp.to) : std::min(it->to, row.ramp.to);
    it->rates.push_back(row.ramp.rate);
    it->fates.push_back(row.fate);
    it->all_strike_omegas.push_back(row.ramp.strike_Omega);
  }
  for (CriticalRate& c : out.critical) {
    bracket_rates(c);
    c.sentence = critical_rate_sentence(c, out.units);
    c.clause = critical_rate_clause(c, out.units);
    // Why no rate follows a branch through: the steady state itself strikes there.
    if (std::isfinite(c.strikes_from) && !std::isfinite(c.follows_to)) {
      const ControllerResults* r = nullptr;
      for (const ControllerResults& cr : results.controllers)
        if (cr.spec.name == c.controller) r = &cr;
      const ChainResult* chain = r ? r->chain(c.direction == "run-up" ? Direction::up : Direction::down) : nullptr;
      if (const auto at = steady_strike(chain, c.from, c.to))
        c.sentence.insert(c.sentence.size() - 1,
                          " (the steady state itself strikes the stator from Ω = " + speed_text(*at, out.units) +
                              " on the report's " + to_string(chain->spec.direction) + " sweep)");
    }
  }
  if (!out.critical.empty()) {
    bool any_follows = false;
    std::string clauses;
    for (const CriticalRate& c : out.critical) {
      clauses += (clauses.empty() ? "" : "; ") + c.clause;
      for (RampFate f : c.fates) any_follows = any_follows || f == RampFate::follows;
    }
    out.finding = "Run-up through the strike band (rates dΩ/dτ): " + clauses +
                  (any_follows ? "" : "; no rate run follows a stable branch through") + ".";
    // The lead: the run-ups' critical rates alone, each controller's bracket (the coast-downs stay in the finding).
    std::string rates;
    for (const CriticalRate& c : out.critical)
      if (c.direction == "run-up" && c.monotone && std::isfinite(c.through_from) && std::isfinite(c.strikes_to))
        rates += (rates.empty() ? "" : ", ") + c.label + " " + rate_band_text(c.strikes_to, c.through_from, out.units);
    if (!rates.empty())
      out.finding_lead = "A run-up gets through the strike band only faster than its critical rate dΩ/dτ: " + rates +
                         "; slower, the rotor strikes the stator.";
  }
  if (runs.drop && study.drop) {
    DropReport d;
    d.controller = study.drop->controller;
    const ControllerSpec* spec = study.find_controller(d.controller);
    d.label = spec ? spec->label : d.controller;
    d.W = runs.drop_W;
    d.W_from_drop = study.drop->W.has_value();
    d.outcome = *runs.drop;
    d.sentence = drop_sentence(d, study.rotor, out.units);
    out.drop = std::move(d);
  }
  return out;
}

namespace {

std::string omega_or_dash(double Omega, const std::optional<PhysicalUnits>& u) {
  return std::isfinite(Omega) ? speed_text(Omega, u) : "—";
}

nlohmann::json ramp_cells(const RampRow& row, const std::optional<PhysicalUnits>& u) {
  const RampOutcome& o = row.ramp;
  const bool struck = std::isfinite(o.strike_Omega);
  return {{"label", row.label},
          {"name", row.controller},
          {"direction", row.direction},
          {"span", speed_band_text(o.from, o.to, u)},
          {"rate", rate_text(o.rate, u)},
          {"verdict", o.verdict},
          {"struck", struck || o.verdict == "struck-at-start"},
          {"strike_omega", struck ? speed_text(o.strike_Omega, u) : "—"},
          {"max_radius", o.verdict == "struck-at-start" ? "—" : length_text(o.max_radius, u)},
          {"max_radius_omega", omega_or_dash(o.max_radius_Omega, u)},
          {"contact_time", time_text(o.contact_time, u)},
          {"contacts", o.contacts},
          {"contact_force", o.max_contact_force > 0 ? force_text(o.max_contact_force, u) : "0"},
          {"left_branch", !row.compared         ? "not compared"
                          : o.left_branch_Omega ? "at " + speed_text(*o.left_branch_Omega, u)
                                                : "no"},
          {"fate", to_string(row.fate)}};
}

}  // namespace

nlohmann::json transient_context(const TransientReport& t) {
  nlohmann::json ctx;
  ctx["has_units"] = t.units.has_value();
  nlohmann::json ramps = nlohmann::json::array();
  for (const RampRow& row : t.ramps) ramps.push_back(ramp_cells(row, t.units));
  ctx["ramps"] = ramps;
  ctx["has_ramps"] = !ramps.empty();
  nlohmann::json critical = nlohmann::json::array();
  for (const CriticalRate& c : t.critical) critical.push_back({{"label", c.label}, {"sentence", c.sentence}});
  ctx["critical"] = critical;
  ctx["has_drop"] = t.drop.has_value();
  if (t.drop) {
    const DropOutcome& o = t.drop->outcome;
    const auto& u = t.units;
    ctx["drop"] = {
        {"sentence", t.drop->sentence},
        {"label", t.drop->label},
        {"omega", speed_text(o.Omega, u)},
        {"first_impact_force", std::isfinite(o.first_impact_force) ? force_text(o.first_impact_force, u) : "—"},
        {"max_contact_force", force_text(o.max_contact_force, u)},
        {"bounces", o.bounces},
        {"settled", o.settled_state},
        {"whirl", o.whirl_direction},
        {"max_radius", length_text(o.max_radius, u)}};
  }
  return ctx;
}

nlohmann::json transient_summary(const TransientReport& t) {
  nlohmann::json j;
  nlohmann::json ramps = nlohmann::json::array();
  for (const RampRow& row : t.ramps) {
    const RampOutcome& o = row.ramp;
    nlohmann::json r = {
        {"controller", row.controller},
        {"direction", row.direction},
        {"from", o.from},
        {"to", o.to},
        {"rate", o.rate},
        {"verdict", o.verdict},
        {"fate", to_string(row.fate)},
        {"strike_omega", number_or_null(o.strike_Omega)},
        {"max_radius", o.max_radius},
        {"max_radius_omega", number_or_null(o.max_radius_Omega)},
        {"contact_time", o.contact_time},
        {"max_contact_force", o.max_contact_force},
        {"left_branch_omega", o.left_branch_Omega ? nlohmann::json(*o.left_branch_Omega) : nlohmann::json()}};
    if (t.units) {
      r["rate_rpm_per_s"] = t.units->rpm_per_second(o.rate);
      r["strike_rpm"] = std::isfinite(o.strike_Omega) ? nlohmann::json(t.units->rpm(o.strike_Omega)) : nlohmann::json();
      r["max_radius_um"] = t.units->micrometres(o.max_radius);
      r["max_contact_force_N"] = t.units->newtons(o.max_contact_force);
    }
    ramps.push_back(r);
  }
  j["ramps"] = ramps;
  nlohmann::json critical = nlohmann::json::array();
  for (const CriticalRate& c : t.critical)
    critical.push_back({{"controller", c.controller},
                        {"direction", c.direction},
                        {"rates", c.rates},
                        {"strikes_to", number_or_null(c.strikes_to)},
                        {"through_from", number_or_null(c.through_from)},
                        {"follows_to", number_or_null(c.follows_to)},
                        {"strikes_from", number_or_null(c.strikes_from)},
                        {"monotone", c.monotone},
                        {"sentence", c.sentence}});
  j["critical_rates"] = critical;
  if (t.drop) {
    const DropOutcome& o = t.drop->outcome;
    j["drop"] = {{"controller", t.drop->controller},
                 {"omega", o.Omega},
                 {"W", t.drop->W},
                 {"supply", o.supply},
                 {"first_impact_speed", number_or_null(o.first_impact_speed)},
                 {"first_impact_force", number_or_null(o.first_impact_force)},
                 {"max_contact_force", o.max_contact_force},
                 {"bounces", o.bounces},
                 {"whirl_direction", o.whirl_direction},
                 {"whirl_frequency", number_or_null(o.whirl_frequency)},
                 {"settled_state", o.settled_state},
                 {"sentence", t.drop->sentence}};
  } else {
    j["drop"] = nullptr;
  }
  return j;
}

std::optional<SheetBlock> transient_sheet_block(const TransientReport& t) {
  if (t.empty()) return std::nullopt;
  SheetBlock b;
  b.heading = "Run-up, coast-down and drop";
  b.text_size = 8;
  for (const CriticalRate& c : t.critical) b.items.push_back({std::nullopt, c.sentence});
  if (t.drop) b.items.push_back({std::nullopt, t.drop->sentence});
  if (!t.ramps.empty()) {
    SheetTable table;
    table.rows.push_back(
        {"controller", "ramp", "rate", "outcome", "largest r", "contact τ", "peak force", "left branch"});
    table.widths = {0.09, 0.16, 0.13, 0.16, 0.13, 0.10, 0.11, 0.12};
    for (const RampRow& row : t.ramps) {
      const nlohmann::json cells = ramp_cells(row, t.units);
      std::string outcome = row.ramp.verdict;
      if (std::isfinite(row.ramp.strike_Omega)) outcome += " at " + cells["strike_omega"].get<std::string>();
      table.rows.push_back({row.label, row.direction + " " + cells["span"].get<std::string>(),
                            cells["rate"].get<std::string>(), outcome, cells["max_radius"].get<std::string>(),
                            cells["contact_time"].get<std::string>(), cells["contact_force"].get<std::string>(),
                            cells["left_branch"].get<std::string>()});
    }
    b.table = table;
  }
  return b;
}

}  // namespace whirl
