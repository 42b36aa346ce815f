// The report's machine view: physical CSV columns are the nondimensional ones times their scale, the ISO 14839-2
// zones along a sweep, the sensitivity rows, and the loads table.
#include "output/machine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "../synthetic_study.hpp"
#include "output/report_csv.hpp"
#include "output/report_diff.hpp"
#include "report/findings.hpp"

namespace whirl {
namespace {

PhysicalUnits example() {
  PhysicalUnits u;
  u.g0 = 0.5e-3, u.m = 10.0, u.i_b = 2.0;
  u.omega_n = PhysicalUnits::omega_n_from_Km(7.8125e-6, u.m, u.g0, u.i_b);
  return u;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out.push_back(fields(line));
  return out;
}

ChainResult small_chain() {
  ChainResult c;
  c.spec.controller = "pd";
  auto speed = [](double Omega, const std::string& cls, std::vector<State> section) {
    SpeedResult s;
    s.Omega = Omega;
    s.classification.response = parse_response_class(cls);
    s.section = std::move(section);
    return s;
  };
  c.speeds = {speed(0.4, "period-2", {State(0.1, -0.2, 0, 0), State(0.3, -0.4, 0, 0)}),
              speed(0.45, "struck-stator", {}), speed(1.0 / 3.0, "chaotic", {State(1.0 / 7.0, 2.0, 0, 0)})};
  return c;
}

TEST(MachineCsv, SweepTableWithoutUnitsIsUnchanged) {
  const ChainResult c = small_chain();
  EXPECT_EQ(sweep_table_csv(c, true, nullptr), sweep_table_csv(c));
  EXPECT_EQ(sweep_table_csv(c).substr(0, sweep_table_csv(c).find('\n')), "omega,direction,class,period,x,y");
}

TEST(MachineCsv, PhysicalColumnsAreTheNondimensionalOnesTimesTheirScale) {
  const PhysicalUnits u = example();
  const auto table = rows(sweep_table_csv(small_chain(), true, &u));
  ASSERT_EQ(table.size(), 5u);
  EXPECT_EQ(table[0], (std::vector<std::string>{"omega", "direction", "class", "period", "x", "y", "omega_rpm",
                                                "omega_hz", "x_um", "y_um"}));
  for (std::size_t i = 1; i < table.size(); ++i) {
    const auto& r = table[i];
    ASSERT_EQ(r.size(), 10u) << i;
    const double omega = std::stod(r[0]);
    // Each physical value is written from the exact product, to 10 significant digits.
    EXPECT_NEAR(std::stod(r[6]), omega * u.rpm_scale(), 1e-9 * omega * u.rpm_scale());
    EXPECT_NEAR(std::stod(r[7]), omega * u.hz_scale(), 1e-9 * omega * u.hz_scale());
    if (r[4].empty()) {
      EXPECT_TRUE(r[8].empty() && r[9].empty()) << "a struck speed has no position, in either unit";
      continue;
    }
    for (int k : {4, 5}) {
      const double nondim = std::stod(r[k]), um = std::stod(r[k + 4]);
      EXPECT_NEAR(um, nondim * 500.0, 1e-9 * std::fabs(nondim * 500.0)) << r[k];  // g0 = 500 µm
    }
  }
  // whirl diff reads such a table by its first six columns.
  const SweepTable parsed = parse_sweep_csv(sweep_table_csv(small_chain(), true, &u), "t.csv");
  ASSERT_EQ(parsed.speeds.size(), 3u);
  EXPECT_EQ(parsed.speeds[0].points.size(), 2u);
  EXPECT_TRUE(parsed.speeds[1].points.empty());
}

// PD on the synthetic grid Ω = 0.40 … 0.80, with largest radii chosen to land in each ISO 14839-2 zone
// (c = 0.5: A below r = 0.15, B below 0.2, C below 0.25).
TEST(Machine, VibrationZonesAlongTheSweep) {
  synthetic::Synthetic s = synthetic::synthetic();
  ChainResult& chain = s.results.controllers[1].chains[0];  // pd up: struck from 0.50
  for (SpeedResult& sp : chain.speeds) {
    const double w = sp.Omega;
    sp.max_radius = w < 0.435 ? 0.1 : w < 0.465 ? 0.17 : 0.22;
    if (sp.classification.response.kind != ResponseKind::struck_stator) sp.section = {State(sp.max_radius, 0, 0, 0)};
  }
  const MachineReport m = machine_report(s.study, s.results);
  const ControllerZones& z = m.zones[1];
  ASSERT_EQ(z.ranges.size(), 4u);
  EXPECT_EQ(z.ranges[0].zone, 'A');
  EXPECT_DOUBLE_EQ(z.ranges[0].from, 0.40);
  EXPECT_DOUBLE_EQ(z.ranges[0].to, 0.43);
  EXPECT_EQ(z.ranges[1].zone, 'B');
  EXPECT_DOUBLE_EQ(z.ranges[1].to, 0.46);
  EXPECT_EQ(z.ranges[2].zone, 'C');
  EXPECT_DOUBLE_EQ(z.ranges[2].from, 0.47);
  EXPECT_DOUBLE_EQ(z.ranges[2].to, 0.49);
  EXPECT_EQ(z.ranges[3].zone, 'D');  // struck from 0.50
  EXPECT_DOUBLE_EQ(z.ranges[3].from, 0.50);
  ASSERT_TRUE(z.widest_ab.has_value());
  EXPECT_DOUBLE_EQ(z.widest_ab->from, 0.40);
  EXPECT_DOUBLE_EQ(z.widest_ab->to, 0.46);
  // The table gives the radius over the clearance and the zone; the page's headline the widest A/B run.
  const std::string csv = sweep_loads_csv(s.study, s.results.controllers[1], z);
  EXPECT_NE(csv.find("pd,up,0.4,period-1,0.1,0.2,A,0,0,0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("pd,up,0.5,struck-stator,,,D,,,\n"), std::string::npos) << csv;
  EXPECT_EQ(machine_context(s.study, m)["headline"][1]["range"], "0.400–0.460");
}

TEST(Machine, SensitivityZoneOfTvsIsReadFromTheHarmonicPeak) {
  synthetic::Synthetic s = synthetic::synthetic();
  ControllerResults& tvs = s.results.controllers[2];
  MathieuResult stable, unstable;
  stable.monodromy = unstable.monodromy = Eigen::Matrix4d::Identity();
  stable.Omega = 0.5, stable.stable = true;
  unstable.Omega = 0.6, unstable.stable = false;
  tvs.mathieu.points = {stable};
  MachineReport m = machine_report(s.study, s.results);
  const ControllerSensitivity& pd = m.sensitivity[1];
  EXPECT_FALSE(pd.periodic);
  EXPECT_DOUBLE_EQ(pd.mean.peak, sensitivity_peak(s.study.rotor, 1.255, 0.045).peak);
  EXPECT_EQ(pd.zone, 'D');  // d = 0.045: |S| ≈ 66
  const ControllerSensitivity& t = m.sensitivity[2];
  ASSERT_TRUE(t.periodic);
  ASSERT_EQ(t.lifted_peak.size(), 1u);
  EXPECT_DOUBLE_EQ(t.lifted_peak[0], harmonic_sensitivity_peak(s.study.rotor, tvs.spec.gains, 0.5, 8).peak);
  EXPECT_GE(t.lifted_max, t.mean.peak * (1 - 1e-9));
  EXPECT_EQ(t.zone, t.lifted_zone);
  // Where the Mathieu check finds the loop unstable the margin is none: ∞, zone D, null in summary.json.
  tvs.mathieu.points = {stable, unstable};
  m = machine_report(s.study, s.results);
  EXPECT_TRUE(std::isinf(m.sensitivity[2].lifted_max));
  EXPECT_EQ(m.sensitivity[2].zone, 'D');
  EXPECT_TRUE(machine_summary(s.study, m)["sensitivity"][2]["lifted_peak"].is_null());
  EXPECT_EQ(machine_summary(s.study, m)["sensitivity"][2]["zone_from"], "harmonic");
}

TEST(Machine, LoadsTableCarriesPhysicalColumnsWithUnits) {
  synthetic::Synthetic s = synthetic::synthetic();
  s.study.units = example();
  // A circular whirl of radius 0.6 (penetration 0.1) at Ω = 0.5, as a PD detail run.
  DetailResult d;
  d.speed.Omega = 0.5;
  d.speed.classification.response = parse_response_class("period-1");
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * std::numbers::pi * k / 64 / 0.5;
    d.speed.series_tau.push_back(t);
    d.speed.series.push_back(
        State(0.6 * std::cos(0.5 * t), 0.6 * std::sin(0.5 * t), -0.3 * std::sin(0.5 * t), 0.3 * std::cos(0.5 * t)));
  }
  s.results.controllers[1].details = {d};
  const MachineReport m = machine_report(s.study, s.results);
  const auto table = rows(loads_csv(s.study, m));
  ASSERT_EQ(table.size(), 2u);
  auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < table[0].size(); ++k)
      if (table[0][k] == name) return std::stod(table[1][k]);
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  const double fc = 0.2 * 0.1 * std::sqrt(1 + 0.09);
  // 10 significant digits in the file: each physical column is the nondimensional value times its scale to that.
  EXPECT_NEAR(column("contact_force_peak"), fc, 1e-9 * fc);
  EXPECT_NEAR(column("contact_force_peak_N"), fc * 500.0, 1e-9 * fc * 500.0);
  EXPECT_NEAR(column("contact_force_peak_N"), column("contact_force_peak") * 500.0, 1e-9 * fc * 500.0);
  EXPECT_NEAR(column("penetration_peak_um"), 0.1 * 500.0, 1e-9 * 50.0);
  EXPECT_NEAR(column("coil_max_A"), column("coil_max") * 2.0, 1e-9 * column("coil_max_A"));
  EXPECT_NEAR(column("omega_rpm"), 0.5 * example().rpm_scale(), 1e-9 * 1500);
  EXPECT_EQ(column("contact_fraction"), 1.0);
}

TEST(Machine, OnsetFindingGivesRpmWithUnitsOnly) {
  FindingFacts facts;
  facts.delay = DelayFact{"PD", "TVS", 0.425, 0.705, 0.28, 0.42, 0.70, 0.28, 0.0102};
  const std::string plain = word_findings(facts).front().sentence;
  EXPECT_EQ(plain.find("rpm"), std::string::npos) << plain;
  facts.delay->rpm_per_omega = example().rpm_scale();  // 3,019.75 rpm per unit Ω
  const std::string machine = word_findings(facts).front().sentence;
  EXPECT_NE(machine.find("(2,129 rpm against 1,283 rpm, 846 rpm more)"), std::string::npos) << machine;
  EXPECT_EQ(machine.substr(0, plain.find(" against")), plain.substr(0, plain.find(" against")));
}

}  // namespace
}  // namespace whirl
