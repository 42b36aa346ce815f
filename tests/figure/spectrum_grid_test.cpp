#include "figure/spectrum_grid.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "figure/builders.hpp"
#include "figure/figure.hpp"

namespace whirl {
namespace {

// Two speeds; a peak at ω = Ω of −5 dB, a −60 dB floor out to |ω| = 4, and a −45 dB side peak at ω = 2.5.
std::vector<CascadeSlice> two_slices() {
  std::vector<CascadeSlice> slices;
  for (const double omega : {0.5, 0.8}) {
    CascadeSlice s{.omega = omega, .frequency = {}, .power_db = {}};
    for (int i = -400; i <= 400; ++i) {
      const double f = i / 100.0;
      s.frequency.push_back(f);
      s.power_db.push_back(std::fabs(f - omega) < 1e-9 ? -5.0 : std::fabs(f - 2.5) < 1e-9 ? -45.0 : -60.0);
    }
    slices.push_back(s);
  }
  return slices;
}

TEST(SpectrumGrid, LevelsRunTheDynamicRangeDownFromTheLoudestFinitePower) {
  std::vector<CascadeSlice> slices = two_slices();
  slices[0].power_db[3] = -INFINITY;  // an exact zero's −∞ is no level
  const SpectrumLevels levels = spectrum_levels(slices, 80);
  EXPECT_EQ(levels.top, -5.0);
  EXPECT_EQ(levels.floor, -85.0);
  EXPECT_EQ(spectrum_levels({}, 80).top, 0.0);
}

TEST(SpectrumGrid, TrimmedFrequencyEndsTwelvePercentPastTheContentButNotPastTheData) {
  std::vector<CascadeSlice> slices = two_slices();
  // Content: 35 % of 80 dB above the −85 dB floor is −57 dB: the side peak at 2.5 counts, the −60 dB floor not.
  SpectrumLevels levels = spectrum_levels(slices, 80);
  EXPECT_DOUBLE_EQ(trimmed_max_frequency(slices, levels, 80), 1.12 * 2.5);
  // With 40 dB the side peak (−45 dB ≤ −45 + 14) is below the content level: the largest Ω (0.8) sets the end.
  levels = spectrum_levels(slices, 40);
  EXPECT_DOUBLE_EQ(trimmed_max_frequency(slices, levels, 40), 1.12 * 0.8);
  // Content at the data's end: the axis stops at the data (4), not 12 % past it.
  slices[1].power_db.back() = -1.0;
  levels = spectrum_levels(slices, 80);
  EXPECT_DOUBLE_EQ(trimmed_max_frequency(slices, levels, 80), 4.0);
  EXPECT_EQ(trimmed_max_frequency({}, SpectrumLevels{}, 80), 1.0);
}

TEST(SpectrumGrid, MaxPoolingKeepsTheLoudestSampleOfEachCellInsideTheWindow) {
  const CascadeSlice s{.omega = 1,
                       .frequency = {-1.0, 0.05, 0.1, 0.15, 0.55, 0.99, 1.0, 1.5},
                       .power_db = {0.0, -30.0, -10.0, -20.0, NAN, -7.0, -3.0, 5.0}};
  const FrequencyCells cells{.lo = 0, .width = 0.25, .count = 4};
  const std::vector<double> pooled = max_pooled(s, cells, 0, 1.0);
  ASSERT_EQ(pooled.size(), 4u);
  EXPECT_EQ(pooled[0], -10.0);         // 0.05, 0.1, 0.15: the loudest
  EXPECT_TRUE(std::isinf(pooled[1]));  // nothing in [0.25, 0.5)
  EXPECT_TRUE(std::isinf(pooled[2]));  // 0.55 is NaN: no sample
  EXPECT_EQ(pooled[3], -3.0);          // 0.99 and the window's end 1.0 (the last cell); 1.5 and −1 are outside
  EXPECT_EQ(cells.index(1.0), 3u);
  EXPECT_EQ(cells.index(0.2499), 0u);
}

// The waterfall's cells are those of its speeds (cell_edges) and pooled by max_pooled: the loudest cell of each
// column holds its synchronous peak.
TEST(SpectrumGrid, WaterfallColumnsAreTheSpeedsCellsAndHoldTheirPeaks) {
  WaterfallInput in{.controller = controller_look(0, "PD")};
  in.slices = two_slices();
  const Figure f = waterfall_figure(in);
  const std::vector<double> edges = cell_edges({0.5, 0.8});
  ASSERT_EQ(edges.size(), 3u);
  EXPECT_DOUBLE_EQ(edges[0], 0.35);
  EXPECT_DOUBLE_EQ(edges[2], 0.95);
  EXPECT_EQ(*f.axes[0].x.min, edges[0]);
  EXPECT_EQ(*f.axes[0].x.max, edges[2]);
  EXPECT_DOUBLE_EQ(*f.axes[0].y.max, 1.12 * 2.5);
  for (const auto& series : f.axes[0].series)
    if (const auto* r = std::get_if<RectSeries>(&series); r && r->label.starts_with("≥"))
      for (const Rect& c : r->rects) {
        if (c.x1 <= c.x0) continue;
        const double omega = c.x0 == edges[0] ? 0.5 : 0.8;
        EXPECT_LE(c.y0, omega);
        EXPECT_GT(c.y1, omega);
      }
}

TEST(CellEdges, HalfWayBetweenNeighboursMirroredAtTheEndsAndNarrowForOneValue) {
  const std::vector<double> e = cell_edges({1.0, 2.0, 4.0});
  ASSERT_EQ(e.size(), 4u);
  EXPECT_DOUBLE_EQ(e[0], 0.5);
  EXPECT_DOUBLE_EQ(e[1], 1.5);
  EXPECT_DOUBLE_EQ(e[2], 3.0);
  EXPECT_DOUBLE_EQ(e[3], 5.0);
  // One value: ±1 % of max(|v|, 1).
  const std::vector<double> one = cell_edges({0.55});
  ASSERT_EQ(one.size(), 2u);
  EXPECT_DOUBLE_EQ(one[0], 0.54);
  EXPECT_DOUBLE_EQ(one[1], 0.56);
  const std::vector<double> big = cell_edges({250.0});
  EXPECT_DOUBLE_EQ(big[0], 247.5);
  EXPECT_DOUBLE_EQ(big[1], 252.5);
  EXPECT_TRUE(cell_edges({}).empty());
}

}  // namespace
}  // namespace whirl
