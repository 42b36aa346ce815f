#include "analysis/onset.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

TEST(Onset, BisectionFindsABifurcationPlacedAtAKnownSpeed) {
  // A test model whose response stops being synchronous exactly at Ω* = 0.43217.
  const double known = 0.43217;
  int evaluations = 0;
  auto synchronous = [&](double Omega) {
    ++evaluations;
    return Omega < known;
  };
  int steps = 0;
  const double onset = bisect_onset(0.42, 0.44, 1e-4, synchronous, &steps);
  EXPECT_GE(onset, known);
  EXPECT_LT(onset - known, 1e-4);
  EXPECT_EQ(steps, evaluations);
  EXPECT_EQ(steps, 8);  // 0.02 / 2^8 < 1e-4 ≤ 0.02 / 2^7
}

ChainResult chain_of(const std::vector<std::pair<double, ResponseClass>>& speeds) {
  ChainResult chain;
  for (const auto& [Omega, response] : speeds) {
    SpeedResult s;
    s.Omega = Omega;
    s.classification.response = response;
    chain.speeds.push_back(s);
    chain.spec.omegas.push_back(Omega);
  }
  return chain;
}

TEST(Onset, GridOnsetIsTheFirstUnsynchronousSpeed) {
  const ResponseClass p1{ResponseKind::periodic, 1}, p5{ResponseKind::periodic, 5};
  const ResponseClass qp{ResponseKind::quasi_periodic, 0};
  const ChainResult chain = chain_of({{0.40, p1}, {0.41, p1}, {0.42, qp}, {0.43, p5}, {0.44, p1}});
  const Onset onset = onset_on_grid(chain);
  EXPECT_TRUE(onset.found);
  EXPECT_DOUBLE_EQ(onset.last_synchronous, 0.41);
  EXPECT_DOUBLE_EQ(onset.first_grid, 0.42);
  EXPECT_EQ(onset.after, qp);
  EXPECT_FALSE(onset_on_grid(chain_of({{0.1, p1}, {0.2, p1}})).found);
}

TEST(Onset, RegimeIntervalsMergeRunsOfOneClass) {
  const ResponseClass p1{ResponseKind::periodic, 1}, st{ResponseKind::struck_stator, 0};
  const auto intervals = regime_intervals(chain_of({{0.1, p1}, {0.2, p1}, {0.3, st}, {0.4, st}, {0.5, p1}}));
  ASSERT_EQ(intervals.size(), 3u);
  EXPECT_DOUBLE_EQ(intervals[0].to, 0.2);
  EXPECT_EQ(intervals[1].response, st);
  EXPECT_DOUBLE_EQ(intervals[1].from, 0.3);
  EXPECT_DOUBLE_EQ(intervals[2].from, 0.5);
}

TEST(Onset, PdOnsetWithThePaperParametersLiesAtTheNeimarkSackerPoint) {
  // docs/calibration.md: PD is synchronous up to Ω ≈ 0.42 and loses the period-1 orbit near 0.425.
  std::vector<double> omegas{0.40, 0.41, 0.42, 0.43, 0.44};
  SweepSettings settings;
  settings.simulation.transient_periods = 600;
  settings.simulation.section_points = 64;
  settings.classify.lyapunov.periods = 60;
  const auto chains = run_sweeps(RotorParams{}, {{"pd", ControllerGains{}, Direction::up, omegas}}, settings, 1);
  const Onset onset = find_onset(RotorParams{}, chains[0], settings, 1e-3);
  ASSERT_TRUE(onset.found);
  EXPECT_DOUBLE_EQ(onset.first_grid, 0.43);
  EXPECT_GT(onset.refined, 0.42);
  EXPECT_LE(onset.refined, 0.43);
}

}  // namespace
}  // namespace whirl
