// `whirl sweep` and `whirl orbit` with and without the machine's units: physical columns and keys beside the
// nondimensional ones, the same nondimensional output either way, and bad units refused with status 2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "run_whirl.hpp"

namespace {

const std::string whirl = WHIRL_BINARY;
const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";
// The paper study's example machine, set on the quick study (which has none): ω_n² = 1e5, g0 = 500 µm.
const std::string units = " --set units.g0=0.5e-3 --set units.m=10 --set units.i_b=2 --set units.Km=7.8125e-6";
const std::string small = " --set simulation.transient_periods=60 --set simulation.section_points=4";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  std::string f;
  while (std::getline(in, f, ','))
    out.push_back(f.empty() || !(std::isdigit(static_cast<unsigned char>(f[0])) || f[0] == '-') ? NAN : std::stod(f));
  return out;
}

TEST(UnitsCommand, SweepCsvAddsPhysicalColumnsAndKeepsTheOthers) {
  const std::string args = " sweep " + quick + " --controller pd --omega 0.3:0.32:2 --format csv --jobs 1" + small;
  const auto plain = whirl_test::run_captured(whirl + args, "units-plain");
  const auto machine = whirl_test::run_captured(whirl + args + units, "units-machine");
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(machine.status, 0) << machine.err;
  const auto a = lines(plain.out), b = lines(machine.out);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0], "omega,direction,class,period,x,y");
  EXPECT_EQ(b[0], "omega,direction,class,period,x,y,omega_rpm,omega_hz,x_um,y_um");
  const double rpm_per_omega = std::sqrt(1e5) * 60 / (2 * std::numbers::pi);
  for (std::size_t i = 1; i < a.size(); ++i) {
    EXPECT_EQ(b[i].substr(0, a[i].size()), a[i]) << "the nondimensional columns are the same";
    const std::vector<double> f = numbers(b[i]);  // omega, direction, class, period, x, y, rpm, Hz, x_um, y_um
    ASSERT_EQ(f.size(), 10u) << b[i];
    const double omega = f[0];
    EXPECT_NEAR(f[6], omega * rpm_per_omega, 1e-9 * omega * rpm_per_omega);
    EXPECT_NEAR(f[7] * 60, f[6], 1e-8 * f[6]);
    EXPECT_NEAR(f[8], f[4] * 500.0, 1e-8 * std::fabs(f[4] * 500.0) + 1e-12);
    EXPECT_NEAR(f[9], f[5] * 500.0, 1e-8 * std::fabs(f[5] * 500.0) + 1e-12);
  }
}

TEST(UnitsCommand, OrbitJsonHasPhysicalValuesAndLoads) {
  const auto run = whirl_test::run_captured(
      whirl + " orbit " + quick + " --controller pd --omega 0.3 --format json" + small + units, "units-orbit");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  ASSERT_TRUE(j.contains("physical"));
  const nlohmann::json& p = j["physical"];
  EXPECT_NEAR(p["omega_rpm"].get<double>(), 0.3 * std::sqrt(1e5) * 60 / (2 * std::numbers::pi), 1e-9);
  EXPECT_NEAR(p["max_radius_um"].get<double>(), j["max_radius"].get<double>() * 500.0, 1e-9);
  const nlohmann::json& loads = p["loads"];
  EXPECT_GT(loads["samples"].get<int>(), 0);
  EXPECT_NEAR(loads["physical"]["coil_max_A"].get<double>(), loads["coil_max"].get<double>() * 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(loads["i_max"].get<double>(), 3.0);

  const auto plain = whirl_test::run_captured(
      whirl + " orbit " + quick + " --controller pd --omega 0.3 --format json" + small, "units-orbit-plain");
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("physical"));
}

TEST(UnitsCommand, OrbitCsvAddsTimeDisplacementAndCurrents) {
  const auto run = whirl_test::run_captured(
      whirl + " orbit " + quick + " --controller pd --omega 0.3 --format csv" + small + units, "units-orbit-csv");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto l = lines(run.out);
  ASSERT_GT(l.size(), 2u);
  EXPECT_EQ(l[0], "tau,x,y,vx,vy,t_s,x_um,y_um,vx_m_s,vy_m_s,i_x_A,i_y_A");
  const std::vector<double> r = numbers(l[1]);
  ASSERT_EQ(r.size(), 12u);
  EXPECT_NEAR(r[5], r[0] / std::sqrt(1e5), 1e-9 * r[5] + 1e-15);
  EXPECT_NEAR(r[6], r[1] * 500.0, 1e-8 * std::fabs(r[6]) + 1e-12);
  // i_x = −(p x + d x') i_b with the quick study's PD gains (p = 1.255, d = 0.045).
  EXPECT_NEAR(r[10], -(1.255 * r[1] + 0.045 * r[3]) * 2.0, 1e-8);
}

TEST(UnitsCommand, BadUnitsAreRefusedWithStatusTwoNamingTheKey) {
  struct Case {
    std::string set, key;
  };
  for (const Case& c : {Case{" --set units.g0=0 --set units.m=1 --set units.i_b=1 --set units.omega_n=300", "units.g0"},
                        Case{" --set units.g0=1e-3 --set units.m=1 --set units.i_b=1", "units.Km or units.omega_n"},
                        Case{units + " --set units.omega_n=300", "units.omega_n must agree with units.Km"},
                        Case{" --set standards.vibration_zones=[0.3,0.5,0.4]", "standards.vibration_zones[2]"}}) {
    const auto run = whirl_test::run_captured(
        whirl + " orbit " + quick + " --controller pd --omega 0.3 --format json" + c.set, "units-bad");
    EXPECT_EQ(run.status, 2) << c.set << "\n" << run.err;
    EXPECT_NE(run.err.find(c.key), std::string::npos) << run.err;
  }
}

}  // namespace
