#include "figure/diff_figure.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "figure/builders.hpp"

namespace whirl {
namespace {

std::vector<ResponseClass> classes(std::initializer_list<const char*> labels) {
  std::vector<ResponseClass> out;
  for (const char* l : labels) out.push_back(parse_response_class(l));
  return out;
}

BifurcationOverlayInput overlay() {
  BifurcationOverlayInput in;
  in.label = "PD";
  in.old_layer = {
      {0.1, 0.2, 0.3, 0.3}, {0.01, 0.05, 0.2, 0.3}, classes({"period-1", "period-1", "period-2", "period-2"}), 0.25};
  in.new_layer = {{0.1, 0.2, 0.3, 0.4},
                  {0.02, 0.06, 0.25, std::nan("")},
                  classes({"period-1", "period-1", "quasi-periodic", "struck-stator"}),
                  0.22};
  return in;
}

TEST(DiffFigure, OldPointsAreOneGreyLayerBeneathTheNewOnesInTheirClassColours) {
  const Figure fig = bifurcation_overlay_figure(overlay());
  ASSERT_EQ(fig.axes.size(), 1u);
  const auto& series = fig.axes[0].series;
  const auto* old_points = std::get_if<ScatterSeries>(&series.at(0));
  ASSERT_NE(old_points, nullptr);
  EXPECT_EQ(old_points->colour.r, palette::grey.r);
  EXPECT_EQ(old_points->x.size(), 4u);
  std::vector<std::string> new_labels;
  for (const Series& s : series)
    if (const auto* p = std::get_if<ScatterSeries>(&s); p && p != old_points) {
      new_labels.push_back(p->label);
      EXPECT_EQ(p->colour,
                class_colour(parse_response_class(p->label.substr(5))));  // "new: period-1" → period-1's colour
      EXPECT_LT(p->size_scale, old_points->size_scale);                   // drawn inside the grey disc
    }
  EXPECT_EQ(new_labels, (std::vector<std::string>{"new: period-1", "new: quasi-periodic"}));
  EXPECT_EQ(fig.title, "PD: bifurcation diagram, old (grey) and new");
}

// The overlay reads like the report's own bifurcation diagram: the same axis labels ("x/g₀").
TEST(DiffFigure, HasTheReportBifurcationDiagramsAxisLabels) {
  const Figure overlay_fig = bifurcation_overlay_figure(overlay());
  BifurcationInput in;
  in.controller.label = "PD";
  in.omega = {0.1, 0.2};
  in.value = {0.01, 0.05};
  in.response_class = classes({"period-1", "period-1"});
  const Figure report_fig = bifurcation_figure(in);
  ASSERT_FALSE(report_fig.axes.empty());
  EXPECT_EQ(overlay_fig.axes[0].x.label, report_fig.axes[0].x.label);
  EXPECT_EQ(overlay_fig.axes[0].y.label, report_fig.axes[0].y.label);
  EXPECT_EQ(overlay_fig.axes[0].y.label, "x/g₀");
}

TEST(DiffFigure, MarksBothOnsetsAndTheNewStruckSpeedsAsARug) {
  const Figure fig = bifurcation_overlay_figure(overlay());
  std::vector<double> onsets;
  const RectSeries* rug = nullptr;
  for (const Series& s : fig.axes[0].series) {
    if (const auto* m = std::get_if<MarkerLine>(&s)) onsets.push_back(m->value);
    if (const auto* r = std::get_if<RectSeries>(&s)) rug = r;
  }
  EXPECT_EQ(onsets, (std::vector<double>{0.25, 0.22}));
  ASSERT_NE(rug, nullptr);
  ASSERT_EQ(rug->rects.size(), 1u);
  EXPECT_NEAR(rug->rects[0].x0, 0.35, 1e-12);  // one sweep step (0.1) wide around Ω = 0.4
  EXPECT_NEAR(rug->rects[0].x1, 0.45, 1e-12);
  EXPECT_LE(rug->rects[0].y1, *fig.axes[0].y.min + 0.05 * (*fig.axes[0].y.max - *fig.axes[0].y.min));
}

}  // namespace
}  // namespace whirl
