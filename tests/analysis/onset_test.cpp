#include "analysis/onset.hpp"

#include <cmath>
#include <limits>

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

TEST(Onset, AnUnresolvedSpeedIsNeitherTheOnsetNorItsLowerBracket) {
  const ResponseClass p1{ResponseKind::periodic, 1}, qp{ResponseKind::quasi_periodic, 0};
  const ResponseClass unresolved{ResponseKind::unresolved, 0};
  Onset onset = onset_on_grid(chain_of({{0.40, p1}, {0.41, unresolved}, {0.42, p1}, {0.43, qp}}));
  EXPECT_TRUE(onset.found);
  EXPECT_DOUBLE_EQ(onset.last_synchronous, 0.42);
  EXPECT_DOUBLE_EQ(onset.first_grid, 0.43);
  onset = onset_on_grid(chain_of({{0.40, p1}, {0.41, unresolved}, {0.42, qp}}));
  EXPECT_DOUBLE_EQ(onset.last_synchronous, 0.40);
  EXPECT_DOUBLE_EQ(onset.first_grid, 0.42);
  EXPECT_FALSE(onset_on_grid(chain_of({{0.40, p1}, {0.41, unresolved}, {0.42, unresolved}})).found);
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

TEST(Onset, BisectionKeepsTheBracketInvariantAtEveryKnownOnset) {
  // For any onset inside the bracket: the answer is the first speed seen unsynchronous, at most tol above it.
  for (const double known : {0.42001, 0.42314, 0.425, 0.42999}) {
    for (const double tol : {1e-3, 1e-4, 1e-6}) {
      int steps = 0;
      const double onset = bisect_onset(
          0.42, 0.43, tol, [&](double Omega) { return Omega < known; }, &steps);
      EXPECT_GE(onset, known) << known << " " << tol;
      EXPECT_LE(onset - known, tol) << known << " " << tol;
      EXPECT_EQ(steps, static_cast<int>(std::ceil(std::log2(0.01 / tol) - 1e-12))) << tol;
    }
  }
  int steps = -1;
  EXPECT_DOUBLE_EQ(bisect_onset(
                       0.42, 0.4205, 1e-3, [](double) { return true; }, &steps),
                   0.4205);
  EXPECT_EQ(steps, 0) << "a bracket already narrower than tol is not bisected";
}

TEST(Onset, ASweepThatStartsUnsynchronousHasItsOnsetAtTheFirstSpeedAndNoBisection) {
  const ResponseClass p1{ResponseKind::periodic, 1}, qp{ResponseKind::quasi_periodic, 0};
  ChainResult chain = chain_of({{0.40, qp}, {0.41, p1}, {0.42, qp}});
  // No model call is made: find_onset would need real section points to bisect this chain.
  const Onset onset = find_onset(RotorParams{}, chain, SweepSettings{}, 1e-4);
  EXPECT_TRUE(onset.found);
  EXPECT_DOUBLE_EQ(onset.first_grid, 0.40);
  EXPECT_DOUBLE_EQ(onset.last_synchronous, 0.40);
  EXPECT_DOUBLE_EQ(onset.refined, 0.40);
  EXPECT_EQ(onset.bisection_steps, 0);
  const Onset none = onset_on_grid(chain_of({{0.1, p1}, {0.2, p1}}));
  EXPECT_FALSE(none.found);
  EXPECT_DOUBLE_EQ(none.last_synchronous, 0.2);
  // A downward chain is stored in ascending Ω too: its onset is still the first unsynchronous speed from below.
  chain = chain_of({{0.40, p1}, {0.41, p1}, {0.42, qp}});
  chain.spec.direction = Direction::down;
  EXPECT_DOUBLE_EQ(onset_on_grid(chain).first_grid, 0.42);
}

TEST(Onset, PdOnsetIsBisectedToTheNeimarkSackerPointWithinTheTolerance) {
  // docs/calibration.md: the PD period-1 orbit loses stability by a Neimark–Sacker bifurcation at 0.42497.
  // The bracket is the grid cell [0.42, 0.43]: 4 halvings reach 1e-3 (0.01 / 2^4 < 1e-3 ≤ 0.01 / 2^3), and
  // the answer is the first speed seen unsynchronous, at most the tolerance above the bifurcation — not the
  // grid speed 0.43, and not a bracket from any other grid cell.
  const double neimark_sacker = 0.42497, tol = 1e-3;
  SweepSettings settings;
  settings.simulation.transient_periods = 600;
  settings.simulation.section_points = 64;
  settings.classify.lyapunov.periods = 60;
  const std::vector<double> omegas{0.41, 0.42, 0.43, 0.44};
  const auto chains = run_sweeps(RotorParams{}, {{"pd", ControllerGains{}, Direction::up, omegas}}, settings, 1);
  const Onset onset = find_onset(RotorParams{}, chains[0], settings, tol);
  ASSERT_TRUE(onset.found);
  EXPECT_DOUBLE_EQ(onset.last_synchronous, 0.42);
  EXPECT_DOUBLE_EQ(onset.first_grid, 0.43);
  EXPECT_EQ(onset.bisection_steps, 4);
  EXPECT_GE(onset.refined, neimark_sacker - 1e-4);
  EXPECT_LE(onset.refined, neimark_sacker + tol);
}

TEST(Onset, TvsOnsetIsBisectedToItsNeimarkSackerPointWithinTheTolerance) {
  // docs/calibration.md: TVS keeps its period-1 orbit up to the Neimark–Sacker point 0.72777 sweeping up. The
  // chain reaches the cell [0.72, 0.73] by continuation from 0.50 (started from rest at 0.71 it lands on a
  // coexisting quasi-periodic response instead); 4 halvings reach 1e-3 from that cell.
  const double neimark_sacker = 0.72777, tol = 1e-3;
  SweepSettings settings;
  settings.simulation.transient_periods = 600;
  settings.simulation.section_points = 64;
  settings.classify.lyapunov.periods = 60;
  ControllerGains tvs;
  tvs.kind = ControllerKind::tvs;
  const auto chains =
      run_sweeps(RotorParams{}, {{"tvs", tvs, Direction::up, {0.50, 0.60, 0.66, 0.70, 0.72, 0.73}}}, settings, 1);
  const Onset onset = find_onset(RotorParams{}, chains[0], settings, tol);
  ASSERT_TRUE(onset.found);
  ASSERT_DOUBLE_EQ(onset.first_grid, 0.73);
  EXPECT_EQ(onset.bisection_steps, 4);
  EXPECT_GE(onset.refined, neimark_sacker - 1e-4);
  EXPECT_LE(onset.refined, neimark_sacker + tol);
}

}  // namespace
}  // namespace whirl

// A tolerance below the spacing of doubles (1e-300 at Ω ≈ 0.43, where adjacent doubles are 5.6e-17 apart)
// ends once the bracket's ends are adjacent doubles: the onset to the last bit, in about 50 halvings.
TEST(Onset, BisectionBelowTheSpacingOfDoublesEndsAtAdjacentDoubles) {
  const double truth = 0.4321;
  int steps = 0;
  const double onset = whirl::bisect_onset(
      0.42, 0.44, 1e-300, [&](double omega) { return omega < truth; }, &steps);
  EXPECT_LE(steps, 200);
  EXPECT_GE(steps, 40);
  EXPECT_LE(std::abs(onset - truth), 2.0 * std::numeric_limits<double>::epsilon());
  EXPECT_GE(onset, truth);  // hi: the first non-synchronous speed
}
