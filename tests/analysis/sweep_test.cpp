#include "analysis/sweep.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

std::vector<ChainSpec> small_chains() {
  std::vector<double> omegas;
  for (int i = 0; i < 10; ++i) omegas.push_back(0.38 + 0.012 * i);  // synchronous, rub, quasi-periodic
  const ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, 0.05, 0.045};
  return {{"pd", ControllerGains{}, Direction::up, omegas},
          {"pd", ControllerGains{}, Direction::down, omegas},
          {"tvs", tvs, Direction::up, omegas}};
}

SweepSettings small_settings() {
  SweepSettings settings;
  settings.simulation.transient_periods = 200;
  settings.simulation.section_points = 24;
  settings.classify.lyapunov.periods = 40;
  return settings;
}

TEST(Sweep, SectionPointsAreBitwiseIdenticalForOneAndTwoThreads) {
  const auto one = run_sweeps(RotorParams{}, small_chains(), small_settings(), 1);
  const auto two = run_sweeps(RotorParams{}, small_chains(), small_settings(), 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t c = 0; c < one.size(); ++c) {
    ASSERT_EQ(one[c].speeds.size(), two[c].speeds.size());
    for (std::size_t i = 0; i < one[c].speeds.size(); ++i) {
      const SpeedResult& a = one[c].speeds[i];
      const SpeedResult& b = two[c].speeds[i];
      EXPECT_EQ(a.classification.response, b.classification.response);
      ASSERT_EQ(a.section.size(), b.section.size());
      for (std::size_t k = 0; k < a.section.size(); ++k) EXPECT_TRUE((a.section[k].array() == b.section[k].array()).all());
      const double la = a.classification.lyapunov, lb = b.classification.lyapunov;
      EXPECT_TRUE(la == lb || (std::isnan(la) && std::isnan(lb))) << "Ω = " << a.Omega;
    }
  }
}

TEST(Sweep, ResultsAreInAscendingOmegaWhateverTheDirection) {
  auto chains = small_chains();
  chains.resize(2);
  const auto results = run_sweeps(RotorParams{}, chains, small_settings(), 2);
  for (const ChainResult& chain : results)
    for (std::size_t i = 0; i < chain.speeds.size(); ++i) EXPECT_EQ(chain.speeds[i].Omega, chain.spec.omegas[i]);
  // Started from rest, the lowest speed is the contact-free synchronous response in both directions' ends.
  EXPECT_TRUE(results[0].speeds.front().classification.response.synchronous());
  EXPECT_TRUE(results[1].speeds.front().classification.response.synchronous());
}

TEST(Sweep, ProgressCountsEverySpeed) {
  int last = 0, total = 0;
  run_sweeps(RotorParams{}, small_chains(), small_settings(), 2, [&](int done, int all) {
    EXPECT_EQ(done, last + 1);
    last = done;
    total = all;
  });
  EXPECT_EQ(last, 30);
  EXPECT_EQ(total, 30);
}

}  // namespace
}  // namespace whirl
