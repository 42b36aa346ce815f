#include "figure/census_figures.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

const ResponseClass synchronous{ResponseKind::periodic, 1};
const ResponseClass struck{ResponseKind::struck_stator, 0};

// The layers stack in the order given, each speed's cell from the layers below it up by its fraction, one
// rectangle per speed a layer is present at, and the speeds' cells tile the Ω axis.
TEST(CensusFigures, BasinChartStacksTheLayersSpeedBySpeed) {
  BasinChartInput in;
  in.omegas = {0.5, 1.0, 1.5};
  in.layers = {{"struck the stator", struck, 0, {0.25, 1.0, 0.0}}, {"period-1", synchronous, 0, {0.75, 0.0, 1.0}}};
  in.onset = 0.7;
  const Figure fig = basin_chart_figure(in, Preset::screen);
  ASSERT_EQ(fig.axes.size(), 1u);
  const Axes& ax = fig.axes[0];
  EXPECT_EQ(ax.y.min, 0.0);
  EXPECT_EQ(ax.y.max, 1.0);
  const auto* bottom = std::get_if<RectSeries>(&ax.series[0]);
  const auto* top = std::get_if<RectSeries>(&ax.series[1]);
  ASSERT_TRUE(bottom && top);
  EXPECT_EQ(bottom->label, "struck the stator");
  ASSERT_EQ(bottom->rects.size(), 2u);  // absent at 1.5
  ASSERT_EQ(top->rects.size(), 2u);     // absent at 1.0
  EXPECT_EQ(bottom->rects[0].y0, 0.0);
  EXPECT_EQ(bottom->rects[0].y1, 0.25);
  EXPECT_EQ(top->rects[0].y0, 0.25);
  EXPECT_EQ(top->rects[0].y1, 1.0);
  EXPECT_EQ(top->rects[1].y0, 0.0);  // nothing below it at 1.5
  EXPECT_EQ(bottom->rects[0].x0, 0.25);
  EXPECT_EQ(bottom->rects[0].x1, 0.75);
  EXPECT_EQ(bottom->rects[1].x0, 0.75);  // the next speed's cell starts where this one ends
  // The onset: a white casing under a dotted black line, the casing not in the legend.
  int casings = 0, onsets = 0;
  for (const Series& s : ax.series)
    if (const auto* m = std::get_if<MarkerLine>(&s)) {
      EXPECT_EQ(m->value, 0.7);
      casings += m->label.empty() && m->colour == palette::white;
      onsets += m->label == "onset (upward sweep)" && m->style == LineStyle::dotted;
    }
  EXPECT_EQ(casings, 1);
  EXPECT_EQ(onsets, 1);
}

// Branches of one class are told apart by lightness, the first in the class colour itself.
TEST(CensusFigures, FurtherBranchesOfAClassAreLighter) {
  EXPECT_EQ(basin_colour(synchronous, 0), class_colour(synchronous));
  const Colour second = basin_colour(synchronous, 1), third = basin_colour(synchronous, 2);
  EXPECT_GT(second.r + second.g + second.b,
            class_colour(synchronous).r + class_colour(synchronous).g + class_colour(synchronous).b);
  EXPECT_GT(third.r + third.g + third.b, second.r + second.g + second.b);
}

// A basin slice merges runs of one attractor along x into one rectangle, leaves cells outside the disc (−1)
// empty and draws the clearance circle; a second velocity is a second panel, labelled (b).
TEST(CensusFigures, BasinSliceColoursEachCellByItsAttractor) {
  BasinSliceInput in;
  in.Omega = 0.55;
  in.x = {-0.5, 0.0, 0.5};
  in.y = {-0.5, 0.0, 0.5};
  in.panels = {{0.0, 0.0, {-1, 0, -1, 1, 1, 0, -1, 0, -1}}, {0.0, 0.5, {-1, 0, -1, 0, 0, 0, -1, 0, -1}}};
  in.layers = {{"struck the stator", struck, 0, {}}, {"period-1", synchronous, 0, {}}};
  in.clearance = 0.5;
  const Figure fig = basin_slice_figure(in, Preset::screen);
  ASSERT_EQ(fig.axes.size(), 2u);
  EXPECT_EQ(fig.cols, 2);
  EXPECT_EQ(fig.axes[1].title, "(b) starts with (x′, y′) = (0, 0.5)");
  EXPECT_EQ(std::get_if<RectSeries>(&fig.axes[1].series[0])->rects.size(), 3u);  // rows of one attractor merge
  const Axes& ax = fig.axes[0];
  EXPECT_TRUE(ax.aspect_equal);
  const auto* strikes = std::get_if<RectSeries>(&ax.series[0]);
  const auto* orbit = std::get_if<RectSeries>(&ax.series[1]);
  ASSERT_TRUE(strikes && orbit);
  EXPECT_EQ(strikes->rects.size(), 3u);  // (0, −0.5), (0.5, 0), (0, 0.5)
  ASSERT_EQ(orbit->rects.size(), 1u);    // (−0.5, 0) and (0, 0) merged
  EXPECT_EQ(orbit->rects[0].x0, -0.75);
  EXPECT_EQ(orbit->rects[0].x1, 0.25);
  const auto* circle = std::get_if<CircleSeries>(&ax.series.back());
  ASSERT_TRUE(circle);
  EXPECT_EQ(circle->r, 0.5);
  EXPECT_EQ(circle->style, LineStyle::dashed);
}

}  // namespace
}  // namespace whirl
