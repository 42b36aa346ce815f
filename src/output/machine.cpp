#include "output/machine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "model/forces.hpp"
#include "output/data_uri.hpp"
#include "output/figure_writer.hpp"
#include "report/units_text.hpp"

namespace whirl {

namespace {

// The CSV tables' number, with a NaN of either sign as "nan".
std::string g10(double v) { return std::isnan(v) ? "nan" : csv_number(v); }

double decibels(double gain) { return 20.0 * std::log10(gain); }

std::string with_unit(double v, const std::optional<PhysicalUnits>& u, double scale, const char* unit) {
  if (!u || !std::isfinite(v)) return three_digits(v);
  return three_digits(v) + " (" + three_digits(v * scale) + " " + unit + ")";
}

std::string range_text(const ZoneRange& z, const std::optional<PhysicalUnits>& u) {
  std::string t = z.from == z.to ? fixed(z.from, 3) : fixed(z.from, 3) + "–" + fixed(z.to, 3);
  if (u)
    t += z.from == z.to ? " (" + digit_groups(std::llround(u->rpm(z.from))) + " rpm)"
                        : " (" + digit_groups(std::llround(u->rpm(z.from))) + "–" +
                              digit_groups(std::llround(u->rpm(z.to))) + " rpm)";
  return t;
}

std::string ranges_in_zone(const ControllerZones& z, char zone, const std::optional<PhysicalUnits>& u) {
  std::string out;
  for (const ZoneRange& r : z.ranges)
    if (r.zone == zone) out += (out.empty() ? "" : ", ") + range_text(r, u);
  return out.empty() ? "—" : out;
}

std::string units_sentence(const PhysicalUnits& u) {
  return "g0 = " + decimal_text(u.g0 * 1e3) + " mm, m = " + decimal_text(u.m) +
         " kg per bearing plane, i_b = " + decimal_text(u.i_b) + " A, Km = " + three_digits(u.Km() * 1e6) +
         "e-6 N m²/A², so ω_n = " + fixed(u.omega_n, 1) + " rad/s (" + fixed(u.hz(1.0), 2) + " Hz): Ω = 1 is " +
         digit_groups(std::llround(u.rpm(1.0))) + " rpm, x/g0 = 1 is " + decimal_text(u.micrometres(1.0)) +
         " µm, a force of 1 is " + three_digits(u.force_scale()) + " N (m ω_n² g0), a current of 1 is " +
         decimal_text(u.i_b) + " A.";
}

}  // namespace

std::string loads_csv(const Study& study, const MachineReport& machine) {
  const std::optional<PhysicalUnits>& u = machine.units;
  std::string csv =
      "# Bearing loads along each detail run's recorded time series (samples_per_period per forcing period).\n"
      "# Nondimensional: currents / i_b, forces / (m ω_n² g0), lengths / g0, power / (m ω_n³ g0²); omega = Ω = ω/ω_n.\n"
      "# Coil currents are the demand 1 ∓ i before any clipping; saturation_margin = max(0, min(i_max − coil_max, "
      "coil_min)) is 0 exactly when a saturating amplifier clips.\n";
  csv +=
      "controller,omega,class,samples,i_x_peak,i_y_peak,i_x_rms,i_y_rms,coil_x1_peak,coil_x2_peak,coil_y1_peak,"
      "coil_y2_peak,coil_x1_rms,coil_x2_rms,coil_y1_rms,coil_y2_rms,coil_max,coil_min,i_max,headroom,"
      "saturation_margin,saturates,magnet_force_peak,contact_force_peak,contact_fraction,penetration_peak,"
      "friction_power_mean,friction_power_peak";
  if (u)
    csv +=
        ",omega_rpm,omega_hz,i_x_peak_A,i_y_peak_A,i_x_rms_A,i_y_rms_A,coil_max_A,coil_min_A,i_max_A,headroom_A,"
        "magnet_force_peak_N,contact_force_peak_N,penetration_peak_um,friction_power_mean_W,friction_power_peak_W";
  csv += '\n';
  const double i_max = study.rotor.saturation.i_max;
  for (const DetailLoads& d : machine.loads) {
    const BearingLoads& l = d.loads;
    std::string row = d.controller + "," + g10(d.Omega) + "," + d.response + "," + std::to_string(l.samples);
    for (double v : {l.axis_peak[0], l.axis_peak[1], l.axis_rms[0], l.axis_rms[1], l.coil_peak[0], l.coil_peak[1],
                     l.coil_peak[2], l.coil_peak[3], l.coil_rms[0], l.coil_rms[1], l.coil_rms[2], l.coil_rms[3],
                     l.coil_max, l.coil_min, i_max, l.headroom, l.saturation_margin})
      row.append(",").append((l.samples ? g10(v) : std::string()));
    row += std::string(",") + (l.samples ? (l.saturates ? "1" : "0") : "");
    for (double v : {l.magnet_force_peak, l.contact_force_peak, l.contact_fraction, l.penetration_peak,
                     l.friction_power_mean, l.friction_power_peak})
      row.append(",").append((l.samples ? g10(v) : std::string()));
    if (u) {
      row.append(",").append(g10(u->rpm(d.Omega)) + "," + g10(u->hz(d.Omega)));
      for (double v :
           {l.axis_peak[0], l.axis_peak[1], l.axis_rms[0], l.axis_rms[1], l.coil_max, l.coil_min, i_max, l.headroom})
        row.append(",").append((l.samples ? g10(u->amperes(v)) : std::string()));
      for (double v :
           {u->newtons(l.magnet_force_peak), u->newtons(l.contact_force_peak), u->micrometres(l.penetration_peak),
            u->watts(l.friction_power_mean), u->watts(l.friction_power_peak)})
        row.append(",").append((l.samples ? g10(v) : std::string()));
    }
    csv += row + "\n";
  }
  return csv;
}

std::string sweep_loads_csv(const Study& study, const ControllerResults& r, const ControllerZones& zones,
                            const SweepLoads& loads) {
  const std::optional<PhysicalUnits>& u = study.units;
  const ChainResult* chain = r.main_chain();
  const bool demand = !loads.loads.empty();
  std::string csv =
      "# Per sweep speed: the largest radius r (/ g0), r / c against the ISO 14839-2 zone limits (A/B, B/C, C/D = " +
      g10(study.standards.vibration_zones[0]) + ", " + g10(study.standards.vibration_zones[1]) + ", " +
      g10(study.standards.vibration_zones[2]) +
      " of the clearance c; a struck speed is zone D), the peak penetration max(0, r − c) and contact force "
      "Kc (r − c) √(1 + μ²) it implies, and the fraction of the recorded time in contact.\n";
  if (demand)
    csv +=
        "# coil_max, coil_min (demanded coil currents / i_b), headroom (i_max − coil_max) and magnet_force_peak: over "
        "a short run from the speed's first section point (its period, or " +
        std::to_string(sweep_load_periods) + " periods when not periodic).\n";
  csv +=
      "controller,direction,omega,class,max_radius,radius_over_clearance,zone,penetration_peak,contact_force_peak,"
      "contact_fraction";
  if (demand) csv += ",coil_max,coil_min,headroom,magnet_force_peak";
  if (u) csv += ",omega_rpm,omega_hz,max_radius_um,penetration_peak_um,contact_force_peak_N";
  if (u && demand) csv += ",coil_max_A,headroom_A,magnet_force_peak_N";
  csv += '\n';
  if (!chain) return csv;
  for (std::size_t i = 0; i < chain->speeds.size(); ++i) {
    const SpeedResult& s = chain->speeds[i];
    const bool hit = s.section.empty() || speed_struck(s);
    const double pen = penetration_from_radius(study.rotor, s.max_radius);
    const double fc = contact_force_from_radius(study.rotor, s.max_radius);
    const std::optional<BearingLoads>* l = demand && i < loads.loads.size() ? &loads.loads[i] : nullptr;
    auto of = [&](double BearingLoads::*field, double scale) {
      return l && *l ? g10((**l).*field * scale) : std::string();
    };
    csv += r.spec.name + "," + zones.direction + "," + g10(s.Omega) + "," + s.classification.response.label() + "," +
           (hit ? "" : g10(s.max_radius)) + "," + (hit ? "" : g10(zones.radius_over_clearance[i])) + "," +
           zones.zone[i] + "," + (hit ? "" : g10(pen)) + "," + (hit ? "" : g10(fc)) + "," +
           (hit ? "" : g10(s.contact_fraction));
    if (demand)
      csv += "," + of(&BearingLoads::coil_max, 1.0) + "," + of(&BearingLoads::coil_min, 1.0) + "," +
             of(&BearingLoads::headroom, 1.0) + "," + of(&BearingLoads::magnet_force_peak, 1.0);
    if (u)
      csv += "," + g10(u->rpm(s.Omega)) + "," + g10(u->hz(s.Omega)) + "," +
             (hit ? "" : g10(u->micrometres(s.max_radius))) + "," + (hit ? "" : g10(u->micrometres(pen))) + "," +
             (hit ? "" : g10(u->newtons(fc)));
    if (u && demand)
      csv += "," + of(&BearingLoads::coil_max, u->i_b) + "," + of(&BearingLoads::headroom, u->i_b) + "," +
             of(&BearingLoads::magnet_force_peak, u->force_scale());
    csv += '\n';
  }
  return csv;
}

nlohmann::json physical_speed_json(const PhysicalUnits& u, const RotorParams& rotor, const SpeedResult& s) {
  const bool hit = s.section.empty() || speed_struck(s);
  return {{"omega_rpm", u.rpm(s.Omega)},
          {"omega_hz", u.hz(s.Omega)},
          {"max_radius_um", hit ? nlohmann::json() : nlohmann::json(u.micrometres(s.max_radius))},
          {"penetration_peak_um",
           hit ? nlohmann::json() : nlohmann::json(u.micrometres(penetration_from_radius(rotor, s.max_radius)))},
          {"contact_force_peak_N",
           hit ? nlohmann::json() : nlohmann::json(u.newtons(contact_force_from_radius(rotor, s.max_radius)))},
          {"struck_s", hit && std::isfinite(s.end_tau) ? nlohmann::json(u.seconds(s.end_tau)) : nlohmann::json()}};
}

std::string physical_series_row(const PhysicalUnits& u, const ControllerGains& gains, double Omega, double tau,
                                const State& s) {
  const ControlCurrents c = control_currents(gains, Omega, tau, s);
  const double velocity = u.g0 * u.omega_n;  // dx/dτ → m/s
  std::string row;
  for (double v : {u.seconds(tau), u.micrometres(s[0]), u.micrometres(s[1]), s[2] * velocity, s[3] * velocity,
                   u.amperes(c.i_x), u.amperes(c.i_y)})
    row.append(",").append(g10(v));
  return row;
}

nlohmann::json loads_json(const BearingLoads& l, const RotorParams& rotor, const PhysicalUnits* u) {
  nlohmann::json j = {{"samples", l.samples},
                      {"axis_peak", {l.axis_peak[0], l.axis_peak[1]}},
                      {"axis_rms", {l.axis_rms[0], l.axis_rms[1]}},
                      {"coil_peak", {l.coil_peak[0], l.coil_peak[1], l.coil_peak[2], l.coil_peak[3]}},
                      {"coil_rms", {l.coil_rms[0], l.coil_rms[1], l.coil_rms[2], l.coil_rms[3]}},
                      {"coil_max", l.coil_max},
                      {"coil_min", l.coil_min},
                      {"i_max", rotor.saturation.i_max},
                      {"headroom", l.headroom},
                      {"saturation_margin", l.saturation_margin},
                      {"saturates", l.saturates},
                      {"magnet_force_peak", l.magnet_force_peak},
                      {"contact_force_peak", l.contact_force_peak},
                      {"contact_fraction", l.contact_fraction},
                      {"penetration_peak", l.penetration_peak},
                      {"friction_power_mean", l.friction_power_mean},
                      {"friction_power_peak", l.friction_power_peak}};
  if (l.samples == 0) {
    for (auto& [key, value] : j.items())
      if (key != "samples" && key != "i_max") value = nullptr;
  }
  if (u && l.samples > 0)
    j["physical"] = {{"axis_peak_A", {u->amperes(l.axis_peak[0]), u->amperes(l.axis_peak[1])}},
                     {"axis_rms_A", {u->amperes(l.axis_rms[0]), u->amperes(l.axis_rms[1])}},
                     {"coil_max_A", u->amperes(l.coil_max)},
                     {"coil_min_A", u->amperes(l.coil_min)},
                     {"i_max_A", u->amperes(rotor.saturation.i_max)},
                     {"headroom_A", u->amperes(l.headroom)},
                     {"magnet_force_peak_N", u->newtons(l.magnet_force_peak)},
                     {"contact_force_peak_N", u->newtons(l.contact_force_peak)},
                     {"penetration_peak_um", u->micrometres(l.penetration_peak)},
                     {"friction_power_mean_W", u->watts(l.friction_power_mean)},
                     {"friction_power_peak_W", u->watts(l.friction_power_peak)}};
  return j;
}

std::vector<MachineTable> machine_tables(const Study& study, const StudyResults& results, const MachineReport& m) {
  std::vector<MachineTable> out;
  out.push_back({"loads.csv", loads_csv(study, m), "bearing loads at each detail speed"});
  for (std::size_t i = 0; i < results.controllers.size() && i < m.zones.size(); ++i) {
    const ControllerResults& r = results.controllers[i];
    out.push_back({r.spec.name + "-sweep-loads.csv",
                   sweep_loads_csv(study, r, m.zones[i], i < m.sweep_loads.size() ? m.sweep_loads[i] : SweepLoads{}),
                   r.spec.label + " per sweep speed: largest radius, ISO 14839-2 zone, penetration, contact force"});
  }
  return out;
}

nlohmann::json machine_context(const Study& study, const MachineReport& m, const std::vector<MachineTable>& tables) {
  const std::optional<PhysicalUnits>& u = m.units;
  const StandardsSpec& st = study.standards;
  const double c = study.rotor.clearance;
  nlohmann::json ctx;
  ctx["has_units"] = u.has_value();
  ctx["units_text"] = u ? units_sentence(*u) : "";
  // ISO 14839-2 limits in the machine's terms.
  std::string limits;
  const char* names[] = {"A/B", "B/C", "C/D"};
  for (int i = 0; i < 3; ++i) {
    limits += std::string(i ? ", " : "") + names[i] + " " + decimal_text(st.vibration_zones[i]) +
              " c = " + three_digits(st.vibration_zones[i] * c) + " g0";
    if (u) limits += " (" + three_digits(u->micrometres(st.vibration_zones[i] * c)) + " µm)";
  }
  ctx["vibration_limits"] = limits;
  std::string s_limits;
  for (int i = 0; i < 3; ++i)
    s_limits += std::string(i ? ", " : "") + names[i] + " " + decimal_text(st.sensitivity_zones[i]) + " (" +
                fixed(decibels(st.sensitivity_zones[i]), 1) + " dB)";
  ctx["sensitivity_limits"] = s_limits;
  ctx["harmonics"] = m.harmonics;

  nlohmann::json headline = nlohmann::json::array(), zones = nlohmann::json::array();
  for (const ControllerZones& z : m.zones) {
    headline.push_back({{"label", z.label},
                        {"range", z.widest_ab ? range_text(*z.widest_ab, u) : "none"},
                        {"has_range", z.widest_ab.has_value()}});
    zones.push_back({{"label", z.label},
                     {"name", z.controller},
                     {"direction", z.direction},
                     {"A", ranges_in_zone(z, 'A', u)},
                     {"B", ranges_in_zone(z, 'B', u)},
                     {"C", ranges_in_zone(z, 'C', u)},
                     {"D", ranges_in_zone(z, 'D', u)}});
  }
  ctx["headline"] = headline;
  std::string headline_text;
  for (const ControllerZones& z : m.zones)
    headline_text += (headline_text.empty() ? "" : "; ") + z.label + " " +
                     (z.widest_ab ? range_text(*z.widest_ab, u) : std::string("none"));
  ctx["headline_text"] = headline_text;
  ctx["zones"] = zones;

  nlohmann::json sens = nlohmann::json::array();
  for (const ControllerSensitivity& s : m.sensitivity) {
    const std::string at =
        fixed(s.mean.omega, 3) + " ω_n" + (u ? " (" + fixed(u->hz(s.mean.omega), 1) + " Hz)" : std::string());
    nlohmann::json row = {{"label", s.label},
                          {"name", s.controller},
                          {"mean_peak", three_digits(s.mean.peak)},
                          {"mean_db", fixed(decibels(s.mean.peak), 1)},
                          {"mean_at", at},
                          {"mean_zone", std::string(1, s.mean_zone)},
                          {"zone", std::string(1, s.zone)},
                          {"periodic", s.periodic}};
    if (s.periodic && !s.omega.empty()) {
      row["lifted_peak"] = three_digits(s.lifted_max);
      row["lifted_db"] = std::isfinite(s.lifted_max) ? fixed(decibels(s.lifted_max), 1) : "∞";
      row["lifted_at"] = speed_text(s.lifted_at, u, 3);
      row["lifted_zone"] = std::string(1, s.lifted_zone);
      row["read_from"] = "harmonic (" + std::to_string(m.harmonics) + " harmonics, worst speed of the sweep)";
    } else {
      row["lifted_peak"] = "—";
      row["lifted_db"] = "—";
      row["lifted_at"] = "—";
      row["lifted_zone"] = "—";
      row["read_from"] = s.periodic ? "mean gain (no sweep speeds)" : "its own gain (time-invariant loop)";
    }
    sens.push_back(row);
  }
  ctx["sensitivity"] = sens;

  nlohmann::json loads = nlohmann::json::array();
  const double i_max = study.rotor.saturation.i_max;
  for (const DetailLoads& d : m.loads) {
    const BearingLoads& l = d.loads;
    if (l.samples == 0) {
      loads.push_back(
          {{"label", d.label}, {"omega", speed_text(d.Omega, u, 3)}, {"class", d.response}, {"empty", true}});
      continue;
    }
    const double is = u ? u->i_b : 1.0, fs = u ? u->force_scale() : 1.0, ps = u ? u->power_scale() : 1.0;
    loads.push_back({{"label", d.label},
                     {"omega", speed_text(d.Omega, u, 3)},
                     {"class", d.response},
                     {"empty", false},
                     {"coil_peak", with_unit(l.coil_max, u, is, "A")},
                     {"coil_rms", with_unit(*std::max_element(l.coil_rms.begin(), l.coil_rms.end()), u, is, "A")},
                     {"coil_min", with_unit(l.coil_min, u, is, "A")},
                     {"headroom", with_unit(l.headroom, u, is, "A")},
                     {"i_max", with_unit(i_max, u, is, "A")},
                     {"saturates", l.saturates ? (study.rotor.saturation.enabled ? "clips" : "would clip") : "no"},
                     {"magnet_force", with_unit(l.magnet_force_peak, u, fs, "N")},
                     {"contact_force", with_unit(l.contact_force_peak, u, fs, "N")},
                     {"contact_percent", fixed(100.0 * l.contact_fraction, 1)},
                     {"penetration", with_unit(l.penetration_peak, u, u ? u->micrometre_scale() : 1.0, "µm")},
                     {"friction_power", with_unit(l.friction_power_mean, u, ps, "W")}});
  }
  ctx["loads"] = loads;
  ctx["has_loads"] = !loads.empty();
  nlohmann::json files = nlohmann::json::array();
  for (const MachineTable& t : tables) {
    const TableLink link = table_link("data/" + t.file, t.text);
    files.push_back({{"name", "data/" + t.file},
                     {"href", link.href},
                     {"download", link.download},
                     {"size", byte_size_text(t.text.size())},
                     {"what", t.what}});
  }
  ctx["files"] = files;
  return ctx;
}

nlohmann::json machine_summary(const Study& study, const MachineReport& m) {
  nlohmann::json j;
  const std::optional<PhysicalUnits>& u = m.units;
  j["units"] = u ? nlohmann::json{{"g0", u->g0},
                                  {"m", u->m},
                                  {"i_b", u->i_b},
                                  {"Km", u->Km()},
                                  {"omega_n", u->omega_n},
                                  {"rpm_per_omega", u->rpm_scale()},
                                  {"force_scale_N", u->force_scale()}}
                 : nlohmann::json();
  const StandardsSpec& st = study.standards;
  j["vibration_zones"] = st.vibration_zones;
  j["sensitivity_zones"] = st.sensitivity_zones;
  j["sensitivity_harmonics"] = m.harmonics;
  nlohmann::json sens = nlohmann::json::array();
  for (const ControllerSensitivity& s : m.sensitivity)
    sens.push_back(
        {{"controller", s.controller},
         {"mean_peak", s.mean.peak},
         {"mean_omega", s.mean.omega},
         {"mean_zone", std::string(1, s.mean_zone)},
         {"lifted_peak", s.periodic && !s.omega.empty() && std::isfinite(s.lifted_max) ? nlohmann::json(s.lifted_max)
                                                                                       : nlohmann::json()},
         {"lifted_at", s.periodic && !s.omega.empty() ? nlohmann::json(s.lifted_at) : nlohmann::json()},
         {"zone", std::string(1, s.zone)},
         {"zone_from", s.periodic && !s.omega.empty() ? "harmonic" : "mean-gain"}});
  j["sensitivity"] = sens;
  nlohmann::json zones = nlohmann::json::array();
  for (const ControllerZones& z : m.zones) {
    nlohmann::json ranges = nlohmann::json::array();
    for (const ZoneRange& r : z.ranges)
      ranges.push_back({{"zone", std::string(1, r.zone)}, {"from", r.from}, {"to", r.to}});
    zones.push_back({{"controller", z.controller},
                     {"direction", z.direction},
                     {"ranges", ranges},
                     {"widest_ab", z.widest_ab ? nlohmann::json{{"from", z.widest_ab->from}, {"to", z.widest_ab->to}}
                                               : nlohmann::json()}});
  }
  j["vibration"] = zones;
  nlohmann::json loads = nlohmann::json::array();
  for (const DetailLoads& d : m.loads) {
    nlohmann::json row = loads_json(d.loads, study.rotor, u ? &*u : nullptr);
    row["controller"] = d.controller;
    row["omega"] = d.Omega;
    loads.push_back(row);
  }
  j["loads"] = loads;
  return j;
}

std::vector<SheetBlock> machine_sheet_blocks(const Study& study, const MachineReport& m) {
  const nlohmann::json ctx = machine_context(study, m);
  std::vector<SheetBlock> out;
  SheetBlock margin;
  margin.heading = "The machine: stability margin (ISO 14839-3) and vibration zones (ISO 14839-2)";
  margin.text_size = 8;
  margin.items.push_back({std::nullopt, ctx["has_units"].get<bool>()
                                            ? "Units: " + ctx["units_text"].get<std::string>()
                                            : "This study has no [units] table: every value is nondimensional."});
  SheetTable t;
  t.rows.push_back({"controller", "peak |S|, mean gain", "peak |S|, harmonic", "ISO 14839-3 zone",
                    "widest zone A/B speeds (ISO 14839-2)"});
  t.widths = {0.12, 0.2, 0.24, 0.14, 0.30};
  for (std::size_t i = 0; i < ctx["sensitivity"].size(); ++i) {
    const nlohmann::json& s = ctx["sensitivity"][i];
    const std::string harmonic = s["lifted_peak"] == "—"
                                     ? "—"
                                     : s["lifted_peak"].get<std::string>() + " (" + s["lifted_db"].get<std::string>() +
                                           " dB) at Ω = " + s["lifted_at"].get<std::string>();
    const std::string widest = i < ctx["headline"].size() ? ctx["headline"][i]["range"].get<std::string>() : "—";
    t.rows.push_back({s["label"].get<std::string>(),
                      s["mean_peak"].get<std::string>() + " (" + s["mean_db"].get<std::string>() + " dB)", harmonic,
                      s["zone"].get<std::string>() + " (" + s["read_from"].get<std::string>() + ")", widest});
  }
  margin.table = t;
  out.push_back(std::move(margin));
  if (ctx["has_loads"].get<bool>()) {
    SheetBlock loads;
    loads.heading = "Bearing loads at the detail speeds";
    loads.text_size = 8;
    SheetTable l;
    l.rows.push_back({"controller", "Ω", "response", "coil peak", "headroom to i_max", "contact force peak",
                      "penetration peak", "in contact"});
    l.widths = {0.1, 0.14, 0.12, 0.13, 0.14, 0.13, 0.13, 0.11};
    for (const nlohmann::json& d : ctx["loads"]) {
      if (d["empty"].get<bool>()) {
        l.rows.push_back({d["label"].get<std::string>(), d["omega"].get<std::string>(), d["class"].get<std::string>(),
                          "—", "—", "—", "—", "—"});
        continue;
      }
      l.rows.push_back({d["label"].get<std::string>(), d["omega"].get<std::string>(), d["class"].get<std::string>(),
                        d["coil_peak"].get<std::string>(), d["headroom"].get<std::string>(),
                        d["contact_force"].get<std::string>(), d["penetration"].get<std::string>(),
                        d["contact_percent"].get<std::string>() + "%"});
    }
    loads.table = l;
    out.push_back(std::move(loads));
  }
  return out;
}

}  // namespace whirl
