#include "output/report_csv.hpp"

#include <algorithm>

#include <gtest/gtest.h>

namespace whirl {
namespace {

SpeedResult speed(double Omega, const std::string& cls, std::vector<State> section) {
  SpeedResult s;
  s.Omega = Omega;
  s.classification.response = parse_response_class(cls);
  s.section = std::move(section);
  return s;
}

ChainResult chain(Direction direction, std::vector<SpeedResult> speeds) {
  ChainResult c;
  c.spec.controller = "pd";
  c.spec.direction = direction;
  c.speeds = std::move(speeds);
  return c;
}

TEST(ReportCsv, SweepTableHasARowPerSectionPointAndAnEmptyOneWhereTheRotorStruck) {
  const ChainResult c = chain(
      Direction::up, {speed(0.4, "period-2", {State(0.1, -0.2, 0, 0), State(0.3, -0.4, 0, 0)}),
                      speed(0.45, "struck-stator", {}), speed(1.0 / 3.0, "chaotic", {State(1.0 / 7.0, 2.0, 0, 0)}),
                      speed(1.5, "period-1", {State(-1e-12, 2.5e-7, 0, 0)})});
  EXPECT_EQ(sweep_table_csv(c),
            "omega,direction,class,period,x,y\n"
            "0.4,up,period-2,2,0.1,-0.2\n"
            "0.4,up,period-2,2,0.3,-0.4\n"
            "0.45,up,struck-stator,,,\n"
            "0.3333333333,up,chaotic,,0.1428571429,2\n"
            "1.5,up,period-1,1,-1e-12,2.5e-07\n")
      << "10 significant digits, as printf's %.10g";
  EXPECT_EQ(sweep_table_csv(c, false).find("omega,"), std::string::npos) << "no header for a second sweep";
}

TEST(ReportCsv, BranchTableListsEveryArcPointOfEveryBranchInArcOrder) {
  StabilityPass pass;
  pass.ran = true;
  auto point = [](double Omega, double x, double max, bool stable) {
    BranchPoint p;
    p.Omega = Omega;
    p.point = State(x, -x, 0.0, 0.0);
    p.max_multiplier = max;
    p.stable = stable;
    return p;
  };
  pass.branch.points = {point(0.5, 0.1, 0.9, true), point(0.6, 0.2, 1.5, false), point(0.55, 0.3, 3.0, false)};
  ContinuedBranch two;
  two.period = 2;
  two.points = {point(0.58, 0.25, 0.95, true)};
  pass.doubled.push_back(two);
  EXPECT_EQ(branch_table_csv(pass),
            "branch,period,omega,x,y,max_multiplier,stable\n"
            "0,1,0.5,0.1,-0.1,0.9,1\n"
            "0,1,0.6,0.2,-0.2,1.5,0\n"
            "0,1,0.55,0.3,-0.3,3,0\n"
            "1,2,0.58,0.25,-0.25,0.95,1\n");
}

TEST(ReportCsv, MathieuTableHasOneRowPerGridCellFlaggingModuliAboveOne) {
  MathieuInput in;
  in.omega = {0.4, 0.5};
  in.p2 = {0.0, 0.1};
  in.max_multiplier = {0.9, 0.95, 1.0, 1.25};  // row-major in P2: only (Ω = 0.5, P2 = 0.1) above 1
  in.study_p2 = 0.05;
  EXPECT_EQ(mathieu_csv(in, "cap"),
            "# cap\n# omega is the speed ratio Ω = ω/ω_n; P2 the modulation depth of the stiffness\n"
            "# study P2 = 0.05\n"
            "omega,P2,max_multiplier_modulus,unstable\n"
            "0.4,0,0.9,0\n"
            "0.5,0,0.95,0\n"
            "0.4,0.1,1,0\n"
            "0.5,0.1,1.25,1\n");
}

TEST(ReportCsv, WaterfallTableKeepsThePlottedWindowAndAnEmptyRowForAStruckSpeed) {
  WaterfallInput in;
  in.slices = {CascadeSlice{0.5, {-2.0, -0.5, 0.0, 0.5, 2.0}, {-90.0, -40.0, -30.0, -20.0, -80.0}},
               CascadeSlice{0.6, {}, {}}};
  const std::string csv = waterfall_csv(in, 1.0, "cap");
  EXPECT_EQ(csv.substr(csv.find("omega,frequency")),
            "omega,frequency_over_omega_n,power_db\n"
            "0.5,-0.5,-40\n"
            "0.5,0,-30\n"
            "0.5,0.5,-20\n"
            "0.6,,\n");
  EXPECT_NE(csv.find("|frequency| <= 1 (the plotted window)"), std::string::npos);
}

TEST(ReportCsv, RegimeBandsTileTheSweepFromHalfWayBetweenSpeeds) {
  const ChainResult c = chain(Direction::down, {speed(0.4, "period-1", {}), speed(0.5, "period-1", {}),
                                                speed(0.6, "period-2", {}), speed(0.8, "chaotic", {})});
  const std::vector<RegimeBand> bands = bands_of(c);
  ASSERT_EQ(bands.size(), 3u);
  EXPECT_DOUBLE_EQ(bands[0].from, 0.4);
  EXPECT_DOUBLE_EQ(bands[0].to, 0.55);
  EXPECT_DOUBLE_EQ(bands[1].from, 0.55);
  EXPECT_DOUBLE_EQ(bands[1].to, 0.7);
  EXPECT_EQ(bands[1].response_class.label(), "period-2");
  EXPECT_DOUBLE_EQ(bands[2].to, 0.8);
  StudyResults results;
  ControllerResults r;
  r.spec.name = "pd";
  r.chains = {c};
  results.controllers = {r};
  const std::string csv = regimes_csv(results, "U = 1");
  EXPECT_NE(csv.find("to its neighbours. U = 1.\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("controller,direction,omega_from,omega_to,class\npd,down,0.4"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3 + 3) << "three comment/header lines, three bands";
}

}  // namespace
}  // namespace whirl
