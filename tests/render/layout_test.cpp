#include "render/layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "figure/builders.hpp"

namespace whirl {
namespace {

void expect_no_overlaps(const Figure& f, const std::string& what) {
  FigureLayout L = layout_figure(f);
  for (const auto& ax : L.axes) {
    for (const auto* boxes : {&ax.xtick_boxes, &ax.ytick_boxes})
      for (std::size_t i = 1; i < boxes->size(); ++i)
        EXPECT_FALSE((*boxes)[i - 1].intersects((*boxes)[i])) << what << ": tick labels " << i - 1 << " and " << i;
    for (const auto& b : ax.xtick_boxes) {
      EXPECT_GE(b.x, 0) << what;
      EXPECT_LE(b.x + b.w, f.width_pt) << what << ": x tick label clipped";
      EXPECT_LE(b.y + b.h, f.height_pt) << what;
    }
    for (const auto& b : ax.ytick_boxes) EXPECT_GE(b.x, 0) << what << ": y tick label clipped";
  }
}

BifurcationInput wide_range() {
  BifurcationInput in{.controller = controller_look(0, "PD")};
  for (int i = 0; i <= 100; ++i)
    in.omega.push_back(0.2 + 0.016 * i), in.value.push_back(-0.55 + 0.011 * i),
        in.response_class.push_back(parse_response_class("period-1"));
  return in;
}

TEST(TickLayout, MeasuredLabelsNeverOverlapInAnyPreset) {
  for (Preset p : {Preset::screen, Preset::journal_column, Preset::journal_page}) {
    expect_no_overlaps(bifurcation_figure(wide_range(), p), "bifurcation");
    SpectrumInput s{.controller = controller_look(0, "PD"),
                    .omega = 0.55,
                    .frequency = {0, 1, 2, 3},
                    .power_db = {-123.4, -50, -3, -80}};
    expect_no_overlaps(spectrum_figure(s, p), "spectrum");
    MathieuInput m{.controller = controller_look(1, "TVS"),
                   .omega = {0.2, 2.2},
                   .p2 = {0, 0.3},
                   .max_multiplier = {0.5, 0.5, 0.5, 0.5}};
    expect_no_overlaps(mathieu_figure(m, p), "mathieu");
  }
}

TEST(TickLayout, NarrowFigureStillHasNonOverlappingLabels) {
  Figure f = bifurcation_figure(wide_range());
  f.width_pt = 90, f.height_pt = 80;
  f.axes[0].x.min = 12345.678, f.axes[0].x.max = 12399.9;
  expect_no_overlaps(f, "narrow");
}

TEST(TickLayout, StackedPanelsShareTheirLeftEdge) {
  auto a = wide_range(), b = wide_range();
  for (double& v : b.value) v *= 1000;  // wider y tick labels
  FigureLayout L = layout_figure(comparison_bifurcation_figure({a, b}));
  ASSERT_EQ(L.axes.size(), 2u);
  EXPECT_DOUBLE_EQ(L.axes[0].plot.x, L.axes[1].plot.x);
  EXPECT_DOUBLE_EQ(L.axes[0].plot.w, L.axes[1].plot.w);
  EXPECT_LT(L.axes[0].plot.y + L.axes[0].plot.h, L.axes[1].plot.y);
}

TEST(TickLayout, EqualAspectMakesUnitsEqualOnBothAxes) {
  OrbitInput in{.controller = controller_look(0, "PD"), .omega = 0.5, .x = {0.5, -0.5}, .y = {0, 0}};
  FigureLayout layout = layout_figure(orbit_figure(in));
  const AxesLayout& L = layout.axes[0];
  EXPECT_NEAR(L.px(1) - L.px(0), L.py(0) - L.py(1), 1e-9);
}

}  // namespace
}  // namespace whirl

#include "sample_figures.hpp"

namespace whirl {
namespace {

// The legend must never cover data: every legend box lies outside every plot box of its figure.
TEST(Layout, LegendsNeverOverlapThePlotInAnyPreset) {
  for (Preset preset : {Preset::screen, Preset::journal_column, Preset::journal_page})
    for (const auto& [kind, fig] : test::every_2d_figure(preset)) {
      const FigureLayout L = layout_figure(fig);
      for (std::size_t a = 0; a < L.axes.size(); ++a)
        for (const Box& legend : L.axes[a].legend_boxes) {
          EXPECT_GE(legend.x, 0) << kind;
          EXPECT_LE(legend.x + legend.w, fig.width_pt + 0.01) << kind << ": legend clipped";
          for (const auto& other : L.axes) EXPECT_FALSE(legend.intersects(other.plot)) << kind << " panel " << a;
        }
    }
}

TEST(Layout, AboveLegendBoxesAreMeasuredPerEntry) {
  Figure contact;
  for (const auto& [kind, fig] : test::every_2d_figure(Preset::journal_column))
    if (kind == "contact") contact = fig;  // two controllers → two entries
  const FigureLayout L = layout_figure(contact);
  ASSERT_EQ(L.axes[0].legend_boxes.size(), 2u);
  EXPECT_FALSE(L.axes[0].legend_boxes[0].intersects(L.axes[0].legend_boxes[1]));
  EXPECT_TRUE(L.axes[1].legend_boxes.empty());  // the lower panel repeats no legend
}

TEST(Layout, JournalFiguresHaveTheJournalWidthExactly) {
  for (const auto& [kind, fig] : test::every_2d_figure(Preset::journal_column))
    EXPECT_DOUBLE_EQ(fig.width_pt, 252) << kind;
  for (const auto& [kind, fig] : test::every_2d_figure(Preset::journal_page))
    EXPECT_NEAR(fig.width_pt, 515.52, 1e-9) << kind;
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

TEST(Layout, EveryKindKeepsItsTickLabelsInsideTheFigure) {
  for (Preset preset : {Preset::screen, Preset::journal_column, Preset::journal_page})
    for (const auto& [kind, fig] : test::every_2d_figure(preset)) expect_no_overlaps(fig, kind);
}

// The figure layer's plot-box estimate (estimated_layout, the one layout computation with estimated text widths)
// against the box the renderer draws (the same computation with Cairo's widths): heights and tops agree exactly,
// the left edge and width up to the tick labels' measured widths.
TEST(PlotBoxEstimate, IsTheDrawnBoxUpToTheMeasuredTickLabels) {
  BifurcationInput tagged = wide_range();
  tagged.onset = 1.1;
  BifurcationInput wider = tagged;
  for (double& v : wider.value) v *= 1000;
  const SpectrumInput spectrum{.controller = controller_look(0, "PD"),
                               .omega = 0.55,
                               .frequency = {0, 0.5, 0.55, 0.6, 1.1, 1.65, 2},
                               .power_db = {-80, -60, -3, -60, -40, -45, -80},
                               .peaks = {{.frequency = 0.55, .power_db = -3, .label = "Ω"},
                                         {.frequency = 1.1, .power_db = -40, .label = "2Ω"},
                                         {.frequency = 1.65, .power_db = -45, .label = "3Ω"}}};
  double worst = 0;
  for (Preset p : {Preset::screen, Preset::journal_column}) {
    for (const auto& [what, fig] : std::vector<std::pair<std::string, Figure>>{
             {"spectrum", spectrum_figure(spectrum, p)},
             {"full spectrum", full_spectrum_figure(spectrum, p)},
             {"bifurcation", bifurcation_figure(tagged, p, {{0.6, 1.2}})},
             {"comparison", comparison_bifurcation_figure({tagged, wider}, p)}}) {
      const FigureLayout estimate = estimated_layout(fig), drawn = layout_figure(fig);
      ASSERT_EQ(estimate.axes.size(), drawn.axes.size());
      for (std::size_t i = 0; i < drawn.axes.size(); ++i) {
        const Box &e = estimate.axes[i].plot, &d = drawn.axes[i].plot;
        EXPECT_DOUBLE_EQ(e.y, d.y) << what << " panel " << i;
        EXPECT_DOUBLE_EQ(e.h, d.h) << what << " panel " << i;
        EXPECT_NEAR(e.x, d.x, 3.0) << what << " panel " << i;
        EXPECT_NEAR(e.w, d.w, 3.0) << what << " panel " << i;
        worst = std::max({worst, std::fabs(e.x - d.x), std::fabs(e.w - d.w)});
      }
    }
  }
  RecordProperty("worst_horizontal_difference_pt", std::to_string(worst));
}

// The bifurcation diagram's label band is sized in points in the box the figure is drawn in: one row of tags
// takes 1.35 tag heights, so the onset tag's centre sits half of that below the drawn plot's top.
TEST(PlotBoxEstimate, BifurcationTagsSitInTheirBandOfTheDrawnPlot) {
  BifurcationInput in = wide_range();
  in.onset = 1.1;
  for (Preset p : {Preset::screen, Preset::journal_column}) {
    const Figure fig = bifurcation_figure(in, p);
    const FigureLayout drawn = layout_figure(fig);
    const TextAnnotation* tag = nullptr;
    for (const auto& s : fig.axes[0].series)
      if (const auto* t = std::get_if<TextAnnotation>(&s); t && t->text.starts_with("onset")) tag = t;
    ASSERT_NE(tag, nullptr);
    const AxesLayout& L = drawn.axes[0];
    EXPECT_NEAR(L.py(tag->y) - L.plot.y, 0.5 * 1.35 * 0.85 * fig.style.font_size, 1e-9);
  }
}

}  // namespace
}  // namespace whirl
