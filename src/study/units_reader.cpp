#include "study/units_reader.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "base/number_text.hpp"
#include "study/schema_reader.hpp"

namespace whirl {

using namespace toml_reader;

void read_units(const Section& top, Study& study) {
  const Section u = top.sub("units");
  schema::allow(u);
  if (!u.table() || u.table()->empty()) return;  // no [units]: the report stays nondimensional
  std::vector<std::string> missing;
  for (const char* k : {"g0", "m", "i_b"})
    if (!u.has(k)) missing.push_back(u.key(k));
  if (!u.has("Km") && !u.has("omega_n")) missing.push_back(u.key("Km") + " or " + u.key("omega_n"));
  if (!missing.empty())
    u.fail(nullptr, missing.front(),
           "[units] needs g0, m, i_b and one of Km or omega_n; missing " + join(missing, ", "));
  PhysicalUnits p;
  p.g0 = schema::number(u, "g0", 0.0);
  p.m = schema::number(u, "m", 0.0);
  p.i_b = schema::number(u, "i_b", 0.0);
  const bool has_Km = u.has("Km"), has_omega = u.has("omega_n");
  const double Km = has_Km ? schema::number(u, "Km", 0.0) : 0.0;
  const double omega_n = has_omega ? schema::number(u, "omega_n", 0.0) : 0.0;
  const double from_Km = has_Km ? PhysicalUnits::omega_n_from_Km(Km, p.m, p.g0, p.i_b) : 0.0;
  if (has_Km && !std::isfinite(from_Km))
    u.fail(u.node("Km"), u.key("Km"), u.key("Km") + " gives a non-finite omega_n with these g0, m, i_b");
  p.omega_n = has_omega ? omega_n : from_Km;
  if (has_Km && has_omega) {
    // ω_n² = 4 Km i_b² / (m g0³), compared as ω_n² so that the tolerance is the one stated for the relation.
    const double relative = std::fabs(omega_n * omega_n - from_Km * from_Km) / (from_Km * from_Km);
    if (!(relative <= units_agreement))
      u.fail(u.node("omega_n"), u.key("omega_n"),
             u.key("omega_n") + " must agree with units.Km: omega_n² = 4 Km i_b²/(m g0³) gives omega_n = " +
                 round_trip_text(from_Km) + " (got " + format_node(*u.node("omega_n")) + ", relative difference " +
                 round_trip_text(relative) + " in omega_n² > " + round_trip_text(units_agreement) + ")");
  }
  study.units = p;
}

namespace {

std::array<double, 3> read_zones(const Section& s, std::string_view k, std::array<double, 3> zones) {
  const std::string rule = "an array of 3 increasing numbers [A/B, B/C, C/D]";
  const toml::array* a = s.array(k, rule);
  if (!a) return zones;
  if (a->size() != 3) s.fail_value(s.node(k), s.key(k), rule);
  for (std::size_t i = 0; i < 3; ++i)
    zones[i] = schema::to_number(s, a->get(i), s.key(k) + "[" + std::to_string(i) + "]");
  for (std::size_t i = 1; i < 3; ++i)
    if (!(zones[i] > zones[i - 1]))
      s.fail_value(a->get(i), s.key(k) + "[" + std::to_string(i) + "]",
                   "> " + s.key(k) + "[" + std::to_string(i - 1) + "] = " + round_trip_text(zones[i - 1]) +
                       " (zone limits increase A/B < B/C < C/D)");
  return zones;
}

}  // namespace

void read_standards(const Section& top, Study& study) {
  const Section s = top.sub("standards");
  schema::allow(s);
  StandardsSpec& st = study.standards;
  st.vibration_zones = read_zones(s, "vibration_zones", st.vibration_zones);
  st.sensitivity_zones = read_zones(s, "sensitivity_zones", st.sensitivity_zones);
  st.sensitivity_harmonics = schema::integer(s, "sensitivity_harmonics", st.sensitivity_harmonics);
}

}  // namespace whirl
