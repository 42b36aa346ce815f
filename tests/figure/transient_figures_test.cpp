#include "figure/transient_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

namespace whirl {
namespace {

template <class T>
int count_of(const Axes& ax) {
  int n = 0;
  for (const Series& s : ax.series) n += std::holds_alternative<T>(s) ? 1 : 0;
  return n;
}

TEST(RunupRadiusFigure, OneLinePerRateOverTheSteadyRadiusWithTheStrikesMarked) {
  RunupRadiusInput in;
  in.ramps = {{1e-4, {0.1, 0.2, 0.3}, {0.1, 0.3, 0.9}, 0.3}, {1e-2, {0.1, 0.2, 0.3}, {0.1, 0.2, 0.25}, std::nan("")}};
  in.steady = {{"up", {0.1, 0.3}, {0.1, 0.8}}, {"down", {0.1, 0.3}, {0.1, 0.8}}};
  const Figure f = runup_radius_figure(in);
  ASSERT_EQ(f.axes.size(), 1u);
  const Axes& ax = f.axes[0];
  EXPECT_EQ(count_of<LineSeries>(ax), 2);
  EXPECT_EQ(count_of<ScatterSeries>(ax), 3);  // the two steady directions and the one strike
  EXPECT_EQ(count_of<MarkerLine>(ax), 1);     // the clearance
  const auto& first = std::get<LineSeries>(ax.series[3]);
  EXPECT_EQ(first.label, "dΩ/dτ = 1e-04");
  EXPECT_EQ(first.y, (std::vector<double>{0.1, 0.3, 0.9}));
}

TEST(RunupSpectrogramFigure, CellsInsideTheRangeAndTheOrderLines) {
  SpectrogramInput in;
  in.columns = {{0.5, 0.6, 0.1, {-0.55, 0.0, 0.55, 5.0}, {-200.0, -150.0, -20.0, -20.0}}};
  const Figure f = runup_spectrogram_figure(in);
  const Axes& ax = f.axes[0];
  const auto& rects = std::get<RectSeries>(ax.series[0]).rects;
  // −200 and −150 dB lie more than 60 dB below the strongest: left white; 5.0 lies beyond 3 Ω_max = 1.8.
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_DOUBLE_EQ(rects[0].y0, 0.5);
  EXPECT_DOUBLE_EQ(rects[0].y1, 0.6);
  EXPECT_EQ(count_of<LineSeries>(ax), 3);  // −Ω, Ω, 2Ω
  EXPECT_DOUBLE_EQ(*ax.y.max, 1.8);
}

TEST(DropFigures, OrbitInSegmentsAfterTheDropAndTwoPanelsAgainstTime) {
  DropInput in;
  in.tau_drop = 1.0;
  for (int i = 0; i < 100; ++i) {
    in.tau.push_back(0.1 * i);
    in.x.push_back(0.0);
    in.y.push_back(-0.005 * i);
    in.contact_force.push_back(0.0);
  }
  in.whirl_frequency = std::nan("");
  in.settled = "bouncing";
  const Figure orbit = drop_orbit_figure(in);
  EXPECT_EQ(count_of<LineSeries>(orbit.axes[0]), 1 + 6);  // before the drop, then six segments
  EXPECT_EQ(orbit.axes[0].title, "settled: bouncing");
  const Figure time = drop_time_figure(in);
  ASSERT_EQ(time.axes.size(), 2u);
  EXPECT_EQ(time.rows, 2);
  EXPECT_EQ(time.axes[0].title, "(a) radius — settled: bouncing");
}

}  // namespace
}  // namespace whirl
