#include "figure/map_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace whirl {

namespace {

std::vector<ResponseClass> classes(std::initializer_list<const char*> labels) {
  std::vector<ResponseClass> out;
  for (const char* l : labels) out.push_back(parse_response_class(l));
  return out;
}

RegimeMapInput two_rows() {
  RegimeMapInput in;
  in.param_label = "P_2";
  in.param_key = "controller.tvs.P2";
  in.values = {0.0, 0.1};
  in.omega = {0.5, 0.6, 0.7, 0.8};
  in.response_class = classes({"period-1", "period-1", "struck-stator", "struck-stator", "period-1", "quasi-periodic",
                               "quasi-periodic", "period-1"});
  in.onsets = {{Direction::up, {0.0, 0.1}, {0.65, 0.55}}, {Direction::down, {0.0, 0.1}, {0.62, std::nan("")}}};
  in.mathieu_unstable = {false, false, false, false, false, false, true, true};
  in.natural_frequency = {0.85, 0.85};
  in.study_value = 0.05;
  return in;
}

const RectSeries* rects_labelled(const Axes& ax, const std::string& label) {
  for (const Series& s : ax.series)
    if (const auto* r = std::get_if<RectSeries>(&s); r && r->label == label) return r;
  return nullptr;
}

TEST(RegimeMapFigure, CellsMergeAlongOmegaAndStruckBandsHaveTheirOwnSeries) {
  const Figure fig = regime_map_figure(two_rows());
  ASSERT_EQ(fig.axes.size(), 1u);
  const Axes& ax = fig.axes[0];
  const RectSeries* synchronous = rects_labelled(ax, "period-1");
  const RectSeries* struck = rects_labelled(ax, "struck the stator");
  const RectSeries* quasi = rects_labelled(ax, "quasi-periodic");
  ASSERT_TRUE(synchronous && struck && quasi);
  EXPECT_EQ(synchronous->rects.size(), 3u);  // row 0: one run of two cells; row 1: two single cells
  ASSERT_EQ(struck->rects.size(), 1u);
  // Edges half-way between grid speeds, the last cell extended by half a step.
  EXPECT_DOUBLE_EQ(struck->rects[0].x0, 0.65);
  EXPECT_DOUBLE_EQ(struck->rects[0].x1, 0.85);
  EXPECT_DOUBLE_EQ(struck->rects[0].y0, -0.05);
  EXPECT_DOUBLE_EQ(struck->rects[0].y1, 0.05);
  EXPECT_NE(struck->rects[0].colour, synchronous->rects[0].colour);
  const RectSeries* mathieu = rects_labelled(ax, "Mathieu-unstable (contact-free)");
  ASSERT_TRUE(mathieu);
  ASSERT_EQ(mathieu->rects.size(), 1u);
  EXPECT_DOUBLE_EQ(mathieu->rects[0].x0, 0.65);
  EXPECT_DOUBLE_EQ(mathieu->rects[0].y0, 0.05);
}

TEST(RegimeMapFigure, OnsetCurvesAndTheNaturalFrequencyAreLinesOverTheCells) {
  const Figure fig = regime_map_figure(two_rows());
  const Axes& ax = fig.axes[0];
  int onset_lines = 0;
  bool natural = false;
  std::size_t last_rect = 0, first_line = ax.series.size();
  for (std::size_t i = 0; i < ax.series.size(); ++i) {
    if (std::holds_alternative<RectSeries>(ax.series[i])) last_rect = i;
    if (const auto* line = std::get_if<LineSeries>(&ax.series[i])) {
      first_line = std::min(first_line, i);
      if (line->label.starts_with("onset")) {
        ++onset_lines;
        EXPECT_EQ(line->y, (std::vector<double>{0.0, 0.1}));
      }
      if (line->label.starts_with("√")) natural = true;
    }
  }
  EXPECT_EQ(onset_lines, 2);
  EXPECT_TRUE(natural);
  EXPECT_LT(last_rect, first_line);  // drawn after (over) every cell
  EXPECT_DOUBLE_EQ(*ax.y.min, -0.05);
  EXPECT_DOUBLE_EQ(*ax.x.max, 0.85);
}

}  // namespace
}  // namespace whirl
