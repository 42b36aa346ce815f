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

// The cells drawn (placeholders of the empty levels have no height).
std::vector<Rect> drawn_cells(const Axes& ax) {
  std::vector<Rect> out;
  for (const auto& s : ax.series)
    if (const auto* r = std::get_if<RectSeries>(&s))
      for (const Rect& c : r->rects)
        if (c.y1 > c.y0) out.push_back(c);
  return out;
}

TEST(RunupSpectrogramFigure, CellsInsideTheRangeAndTheOrderLines) {
  SpectrogramInput in;
  in.columns = {{.omega_from = 0.5,
                 .omega_to = 0.6,
                 .omega_mid = 0.55,
                 .bin_width = 0.1,
                 .frequency = {-0.55, 0.0, 0.55, 5.0},
                 .power_db = {-200.0, -150.0, -20.0, -20.0}}};
  const Figure f = runup_spectrogram_figure(in);
  const Axes& ax = f.axes[0];
  const std::vector<Rect> rects = drawn_cells(ax);
  // −200 and −150 dB lie more than 60 dB below the strongest: left white; 5.0 lies beyond 3 Ω_max = 1.8.
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_DOUBLE_EQ(rects[0].y0, 0.5);
  EXPECT_DOUBLE_EQ(rects[0].y1, 0.6);
  EXPECT_DOUBLE_EQ(rects[0].x0, 0.5);  // a lone column spans its window
  EXPECT_DOUBLE_EQ(rects[0].x1, 0.6);
  EXPECT_EQ(count_of<LineSeries>(ax), 3);  // −Ω, Ω, 2Ω
  EXPECT_DOUBLE_EQ(*ax.y.max, 1.8);
  // Six 10 dB levels down from the strongest cell (−20 dB), the reference named once, on the loudest.
  ASSERT_EQ(count_of<RectSeries>(ax), 6);
  EXPECT_EQ(std::get<RectSeries>(ax.series[0]).label, "−80 … −70 dB");
  EXPECT_EQ(std::get<RectSeries>(ax.series[5]).label, "≥ −30 dB re g₀²");
  EXPECT_TRUE(ax.legend.reversed);
}

// Overlapping windows tile the speed axis: each column from half-way to its neighbours' middles.
TEST(RunupSpectrogramFigure, OverlappingColumnsTileTheAxisBetweenTheirMiddles) {
  SpectrogramInput in;
  for (double mid : {0.50, 0.52, 0.56})
    in.columns.push_back({.omega_from = mid - 0.05,
                          .omega_to = mid + 0.05,
                          .omega_mid = mid,
                          .bin_width = 0.1,
                          .frequency = {mid},
                          .power_db = {-20.0}});
  const std::vector<Rect> rects = drawn_cells(runup_spectrogram_figure(in).axes[0]);
  ASSERT_EQ(rects.size(), 3u);
  EXPECT_NEAR(rects[0].x0, 0.49, 1e-12);
  EXPECT_NEAR(rects[0].x1, 0.51, 1e-12);
  EXPECT_NEAR(rects[1].x0, 0.51, 1e-12);
  EXPECT_NEAR(rects[1].x1, 0.54, 1e-12);
  EXPECT_NEAR(rects[2].x0, 0.54, 1e-12);
  EXPECT_NEAR(rects[2].x1, 0.58, 1e-12);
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
