#include "figure/builders.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace whirl {
namespace {

template <class T>
std::vector<const T*> all_of(const Axes& ax) {
  std::vector<const T*> out;
  for (const auto& s : ax.series)
    if (auto* p = std::get_if<T>(&s)) out.push_back(p);
  return out;
}

BifurcationInput small_bifurcation() {
  BifurcationInput in;
  in.controller = controller_look(0, "PD");
  in.onset = 0.42;
  for (double w : {0.30, 0.35, 0.40})
    in.omega.push_back(w), in.value.push_back(0.2), in.response_class.push_back(parse_response_class("period-1"));
  for (int k = 0; k < 5; ++k)
    in.omega.push_back(0.475), in.value.push_back(0.1 * k),
        in.response_class.push_back(parse_response_class("period-5"));
  in.omega.push_back(0.55), in.value.push_back(NAN), in.response_class.push_back(parse_response_class("struck-stator"));
  return in;
}

TEST(FigureBuilders, BifurcationDrawsPeriodicWindowsOnTopAndListsThemInCanonicalOrder) {
  Figure f = bifurcation_figure(small_bifurcation());
  ASSERT_EQ(f.axes.size(), 1u);
  auto layers = all_of<ScatterSeries>(f.axes[0]);
  ASSERT_EQ(layers.size(), 2u);
  // Drawn period-5 first, period-1 last (higher-period windows never hide under clouds); the legend reverses.
  EXPECT_EQ(layers[1]->label, "period-1");
  EXPECT_EQ(layers[1]->x.size(), 3u);
  EXPECT_EQ(layers[0]->label, "period-5");
  EXPECT_EQ(layers[0]->colour, class_colour(parse_response_class("period-5")));
  EXPECT_TRUE(f.axes[0].legend.reversed);
  auto markers = all_of<MarkerLine>(f.axes[0]);
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_DOUBLE_EQ(markers[0]->value, 0.42);
  EXPECT_TRUE(markers[0]->vertical);
  auto rugs = all_of<RectSeries>(f.axes[0]);  // the struck speed, which has no section points
  ASSERT_EQ(rugs.size(), 1u);
  EXPECT_EQ(rugs[0]->label, "struck-stator");
  EXPECT_EQ(f.axes[0].x.label, "Ω = ω/ω_n");
  EXPECT_EQ(f.axes[0].y.label, "x/g₀");
}

TEST(FigureBuilders, BifurcationLabelsSitAboveTheDataAndTheOnsetIsLabelledOnce) {
  auto in = small_bifurcation();
  in.bifurcations.push_back({0.4203, "Neimark–Sacker"});  // at the onset: one shared tag
  in.bifurcations.push_back({0.5, "period-doubling"});
  Figure f = bifurcation_figure(in);
  auto tags = all_of<TextAnnotation>(f.axes[0]);
  ASSERT_EQ(tags.size(), 2u);
  int onset_tags = 0;
  for (const auto* t : tags) {
    onset_tags += t->text.find("onset") != std::string::npos;
    EXPECT_GT(t->y, 0.4 + 1e-9) << t->text;  // above every data value (max 0.4)
    EXPECT_LT(t->y, *f.axes[0].y.max) << t->text;
  }
  EXPECT_EQ(onset_tags, 1);
  EXPECT_EQ(tags[0]->text, "Neimark–Sacker onset 0.42");
}

TEST(FigureBuilders, ABifurcationTagNearTheRightEdgeGoesLeftOfItsLine) {
  // The onset at 0.728 in a 0.38–0.8 window: a tag to the right of the line would run off the plot.
  auto in = small_bifurcation();
  in.onset = 0.49;
  in.bifurcations.push_back({0.49, "Neimark–Sacker"});
  Figure f = bifurcation_figure(in, Preset::journal_column, {{0.3, 0.5}});
  auto tags = all_of<TextAnnotation>(f.axes[1]);
  ASSERT_EQ(tags.size(), 1u);
  EXPECT_EQ(tags[0]->anchor, Anchor::centre_right);
  EXPECT_LT(tags[0]->dx_pt, 0);
  in.onset = 0.32;  // near the left edge: the tag stays right of its line
  in.bifurcations = {{0.32, "Neimark–Sacker"}};
  auto left = all_of<TextAnnotation>(bifurcation_figure(in, Preset::journal_column).axes[0]);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0]->anchor, Anchor::centre_left);
}

TEST(FigureBuilders, ZoomWindowsAddPanelsWithTheirOwnValueRange) {
  auto in = small_bifurcation();
  Figure f = bifurcation_figure(in, Preset::journal_column, {{0.44, 0.5}});
  ASSERT_EQ(f.axes.size(), 2u);
  EXPECT_EQ(f.rows, 2);
  EXPECT_DOUBLE_EQ(*f.axes[1].x.min, 0.44);
  EXPECT_DOUBLE_EQ(*f.axes[1].x.max, 0.5);
  EXPECT_EQ(f.axes[0].title, "(a)");
  EXPECT_EQ(f.axes[1].title.substr(0, 3), "(b)");
  EXPECT_EQ(f.axes[1].legend.position, LegendPosition::none);  // one legend per figure
  EXPECT_TRUE(f.title.empty());                                // journal: the caption carries it
}

TEST(FigureBuilders, BifurcationZoomKeepsOnlyTheRangeAndDrawsUnstableBranchDashed) {
  auto in = small_bifurcation();
  in.zoom = Extent{0.44, 0.5};
  in.branches.push_back({{0.42, 0.5}, {0.2, 0.3}, false, 1});
  Figure f = bifurcation_figure(in);
  EXPECT_DOUBLE_EQ(*f.axes[0].x.min, 0.44);
  auto layers = all_of<ScatterSeries>(f.axes[0]);
  ASSERT_EQ(layers.size(), 1u);
  EXPECT_EQ(layers[0]->label, "period-5");
  EXPECT_TRUE(all_of<MarkerLine>(f.axes[0]).empty());  // the onset is outside the zoom
  auto lines = all_of<LineSeries>(f.axes[0]);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]->style, LineStyle::dashed);
  EXPECT_EQ(lines[0]->label, "period-1 branch, unstable");
}

TEST(FigureBuilders, BifurcationBranchesAreSolidWhereStableDashedWhereUnstableAndTheDoubledOneApart) {
  auto in = small_bifurcation();
  // A period-1 branch: stable, unstable past a fold, and a stable then unstable period-2 branch off it.
  in.branches.push_back({{0.40, 0.42}, {0.10, 0.12}, true, 1});
  in.branches.push_back({{0.42, 0.46, 0.44}, {0.12, 0.15, 0.90}, false, 1});
  in.branches.push_back({{0.41, 0.415}, {0.09, 0.08}, false, 1});  // a second unstable run: no second entry
  in.branches.push_back({{0.44, 0.47}, {0.05, 0.02}, true, 2});
  in.branches.push_back({{0.47, 0.49}, {0.02, 0.01}, false, 2});
  Figure f = bifurcation_figure(in);
  auto lines = all_of<LineSeries>(f.axes[0]);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0]->style, LineStyle::solid);
  EXPECT_EQ(lines[1]->style, LineStyle::dashed);
  EXPECT_EQ(lines[2]->style, LineStyle::dashed);
  EXPECT_EQ(lines[3]->style, LineStyle::dash_dot);
  EXPECT_EQ(lines[4]->style, LineStyle::dotted);
  EXPECT_EQ(lines[0]->label, "period-1 branch, stable");
  EXPECT_EQ(lines[1]->label, "period-1 branch, unstable");
  EXPECT_TRUE(lines[2]->label.empty());
  EXPECT_EQ(lines[2]->data_label, "period-1 branch, unstable");
  EXPECT_EQ(lines[3]->label, "period-2 branch, stable");
  EXPECT_EQ(lines[4]->label, "period-2 branch, unstable");
  // The dashed run turns back in Ω (a fold): drawn in arc order, not sorted.
  EXPECT_EQ(lines[1]->x, (std::vector<double>{0.42, 0.46, 0.44}));
  // The value range takes the branches in.
  EXPECT_GE(*f.axes[0].y.max, 0.90);
}

TEST(FigureBuilders, ComparisonStacksPanelsOnOneSpeedAxis) {
  auto a = small_bifurcation(), b = small_bifurcation();
  b.controller = controller_look(1, "TVS");
  b.omega.push_back(0.8), b.value.push_back(0.1), b.response_class.push_back(parse_response_class("period-1"));
  b.value[0] = 0.9;                                              // a larger excursion in the second panel only
  b.response_class[3] = parse_response_class("quasi-periodic");  // a class the top panel lacks
  Figure f = comparison_bifurcation_figure({a, b});
  ASSERT_EQ(f.axes.size(), 2u);
  EXPECT_EQ(f.rows, 2);
  EXPECT_DOUBLE_EQ(*f.axes[0].x.min, *f.axes[1].x.min);
  EXPECT_DOUBLE_EQ(*f.axes[0].x.max, 0.8);
  EXPECT_DOUBLE_EQ(*f.axes[0].y.min, *f.axes[1].y.min);  // shared value axis
  EXPECT_DOUBLE_EQ(*f.axes[0].y.max, *f.axes[1].y.max);
  EXPECT_GT(*f.axes[0].y.max, 0.9);
  EXPECT_FALSE(f.axes[0].x.tick_labels);
  EXPECT_TRUE(f.axes[1].x.tick_labels);
  EXPECT_EQ(f.axes[0].title, "(a) PD");
  EXPECT_EQ(f.axes[1].title, "(b) TVS");
  // One legend, on top, listing every class of both panels once.
  EXPECT_EQ(f.axes[1].legend.position, LegendPosition::none);
  std::set<std::string> listed;
  for (const auto* l : all_of<ScatterSeries>(f.axes[0])) EXPECT_TRUE(listed.insert(l->label).second) << l->label;
  EXPECT_EQ(listed, (std::set<std::string>{"period-1", "period-5", "quasi-periodic"}));
}

// The census's attractors are drawn over the class layers as one more scatter, listed once, and never taken for
// a class layer when the comparison gathers every panel's classes for its one legend (they once were: an
// out-of-bounds read that made compare-bifurcation-x's legend depend on the run).
TEST(FigureBuilders, CensusAttractorsAreOneScatterOverTheClassLayers) {
  auto a = small_bifurcation(), b = small_bifurcation();
  b.controller = controller_look(1, "TVS");
  b.response_class[3] = parse_response_class("quasi-periodic");
  for (BifurcationInput* in : {&a, &b}) in->census_omega = {0.35, 0.475}, in->census_value = {0.21, 0.3};
  const Figure single = bifurcation_figure(a);
  const auto layers = all_of<ScatterSeries>(single.axes[0]);
  ASSERT_EQ(layers.size(), 3u);
  EXPECT_EQ(layers.back()->label, "attractors found by the census");
  EXPECT_EQ(layers.back()->x, (std::vector<double>{0.35, 0.475}));
  EXPECT_EQ(layers.back()->shape, MarkerShape::diamond);
  const Figure f = comparison_bifurcation_figure({a, b});
  std::vector<std::string> listed;
  for (const auto* l : all_of<ScatterSeries>(f.axes[0])) listed.push_back(l->label);
  EXPECT_EQ(listed,
            (std::vector<std::string>{"quasi-periodic", "period-5", "period-1", "attractors found by the census"}));
}

TEST(FigureBuilders, OrbitIsEqualAspectWithClearanceAndPoleFace) {
  OrbitInput in{.controller = controller_look(0, "PD"),
                .omega = 0.55,
                .x = {0.52, 0, -0.52},
                .y = {0, 0.52, 0},
                .clearance = 0.5};
  Figure f = orbit_figure(in);
  const Axes& ax = f.axes[0];
  EXPECT_TRUE(ax.aspect_equal);
  auto circles = all_of<CircleSeries>(ax);
  ASSERT_EQ(circles.size(), 2u);
  EXPECT_DOUBLE_EQ(circles[0]->r, 1.0);
  EXPECT_DOUBLE_EQ(circles[1]->r, 0.5);
  EXPECT_EQ(circles[1]->style, LineStyle::dashed);
  EXPECT_DOUBLE_EQ(*ax.x.min, -*ax.x.max);
  EXPECT_DOUBLE_EQ(*ax.x.max, *ax.y.max);
  EXPECT_GE(*ax.x.max, 1.0);
  EXPECT_NE(f.title.find("0.55"), std::string::npos);
}

TEST(FigureBuilders, SpectrumLabelsEveryPeakAboveItAndLeavesHeadRoom) {
  SpectrumInput in{.controller = controller_look(0, "PD"), .omega = 0.55};
  for (int i = 0; i <= 300; ++i) in.frequency.push_back(3.0 * i / 300), in.power_db.push_back(-80);
  in.peaks = {{0.55, -5, "Ω"}, {0.11, -30, "Ω/5"}, {0.22, -32, "2Ω/5"}, {0.66, -40, "6Ω/5"}};
  Figure f = spectrum_figure(in);
  auto texts = all_of<TextAnnotation>(f.axes[0]);
  ASSERT_EQ(texts.size(), 4u);
  for (const auto* t : texts) {
    double peak = 0;
    for (const auto& p : in.peaks)
      if (p.label == t->text) peak = p.power_db;
    EXPECT_GT(t->y, peak);
    EXPECT_LT(t->y, *f.axes[0].y.max);
  }
  EXPECT_LE(*f.axes[0].x.max, 5 * 0.55 + 1e-12);
  EXPECT_EQ(f.axes[0].x.label, "ω/ω_n");
}

TEST(FigureBuilders, SpectrumAxisReachesPastItsLastLabelledPeak) {
  SpectrumInput in{.controller = controller_look(0, "PD"), .omega = 0.475};
  for (int i = 0; i <= 600; ++i) in.frequency.push_back(4.0 * i / 600), in.power_db.push_back(-80);
  in.peaks = {{0.475, -5, "Ω"}, {2.565, -50, "27Ω/5"}};  // beyond 5Ω = 2.375
  Figure f = spectrum_figure(in);
  EXPECT_GT(*f.axes[0].x.max, 2.565 * 1.05);
  EXPECT_EQ(all_of<TextAnnotation>(f.axes[0]).size(), 2u);
}

TEST(FigureBuilders, FullSpectrumIsSymmetricAboutZero) {
  SpectrumInput in{.controller = controller_look(1, "TVS"), .omega = 0.55};
  for (int i = -100; i <= 100; ++i) in.frequency.push_back(i * 0.03), in.power_db.push_back(-60);
  in.peaks = {{0.55, -3, "Ω"}, {-0.55, -40, "−Ω"}};
  Figure f = full_spectrum_figure(in);
  EXPECT_DOUBLE_EQ(*f.axes[0].x.min, -*f.axes[0].x.max);
  bool zero_line = false;
  for (const auto* m : all_of<MarkerLine>(f.axes[0])) zero_line |= m->vertical && m->value == 0;
  EXPECT_TRUE(zero_line);
}

TEST(FigureBuilders, PoincareVelocityPlaneIsNotEqualAspect) {
  PoincareInput in{.controller = controller_look(0, "PD"),
                   .omega = 0.44,
                   .x = {0.1, 0.2},
                   .y = {0.3, 0.4},
                   .xdot = {-0.5, 0.7},
                   .plane = PoincarePlane::x_xdot};
  Figure f = poincare_figure(in);
  ASSERT_EQ(f.axes.size(), 1u);
  EXPECT_FALSE(f.axes[0].aspect_equal);
  EXPECT_EQ(f.axes[0].y.label.rfind("x′/g₀", 0), 0u);
  EXPECT_DOUBLE_EQ(std::get<ScatterSeries>(f.axes[0].series.back()).y[1], 0.7);
  in.plane = PoincarePlane::both;
  in.clearance = 0.5;
  Figure both = poincare_figure(in);
  ASSERT_EQ(both.axes.size(), 2u);
  EXPECT_EQ(both.cols, 2);
  EXPECT_TRUE(both.axes[0].aspect_equal);
  EXPECT_DOUBLE_EQ(both.width_pt, make_figure(Preset::screen).width_pt);
}

TEST(FigureBuilders, RegimeStripHasOneRowPerControllerColouredByClass) {
  RegimeStripInput in;
  in.rows.push_back(
      {controller_look(0, "PD"),
       Direction::up,
       {{0.2, 0.42, parse_response_class("period-1")}, {0.42, 0.5, parse_response_class("quasi-periodic")}},
       0.42});
  in.rows.push_back({controller_look(1, "TVS"), Direction::down, {{0.2, 0.7, parse_response_class("period-1")}}, 0.7});
  Figure f = regime_strip_figure(in);
  ASSERT_EQ(f.axes[0].y.ticks.size(), 2u);
  EXPECT_EQ(f.axes[0].y.ticks[0].label, "PD ↑");
  EXPECT_EQ(f.axes[0].y.ticks[1].label, "TVS ↓");
  EXPECT_GT(f.axes[0].y.ticks[0].value, f.axes[0].y.ticks[1].value);  // first row on top
  auto bands = all_of<RectSeries>(f.axes[0]);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_EQ(bands[0]->rects.size(), 2u);  // period-1 in both rows
  EXPECT_EQ(bands[0]->rects[0].colour, class_colour(parse_response_class("period-1")));
}

TEST(FigureBuilders, RegimeStripKeepsSingleSpeedRegimesVisibleAndDrawsThePaperIntervals) {
  RegimeStripInput in;
  in.rows.push_back({controller_look(0, "PD"),
                     Direction::up,
                     {{0.2, 0.4745, parse_response_class("period-1")},
                      {0.4745, 0.4750, parse_response_class("period-5")},
                      {0.475, 1.0, parse_response_class("chaotic")},
                      {1.5, 1.8, parse_response_class("diverged")}},
                     std::nullopt});
  in.paper = {{{0.42, 0.46, parse_response_class("period-2")}}};
  in.omega_range = Extent{0.2, 1.0};
  Figure f = regime_strip_figure(in);
  std::set<std::string> legend;
  double p5_width = 0;
  bool paper_bar = false;
  for (const auto* r : all_of<RectSeries>(f.axes[0])) {
    if (!r->label.empty()) legend.insert(r->label);
    if (r->label == "period-5") p5_width = r->rects[0].x1 - r->rects[0].x0;
    for (const auto& rect : r->rects)
      paper_bar |= rect.colour == class_colour(parse_response_class("period-2")) && rect.x0 == 0.42;
  }
  EXPECT_GE(p5_width, 0.008 * 0.8 - 1e-12);  // widened from 0.0005 to stay visible
  EXPECT_FALSE(legend.count("diverged"));    // outside the range: not drawn, not listed
  EXPECT_TRUE(legend.count("period-5"));
  EXPECT_TRUE(paper_bar);
}

TEST(FigureBuilders, JournalPresetsDrawNoTitleAndKeepLegendsOffThePlot) {
  OrbitInput orbit{.controller = controller_look(0, "PD"), .omega = 0.475, .x = {0.4, 0, -0.4}, .y = {0, 0.4, 0}};
  for (Preset p : {Preset::journal_column, Preset::journal_page}) {
    Figure f = orbit_figure(orbit, p);
    EXPECT_TRUE(f.title.empty());
    EXPECT_EQ(f.axes[0].legend.position, LegendPosition::above);
  }
  EXPECT_FALSE(orbit_figure(orbit, Preset::screen).title.empty());
  orbit.title = "given";
  EXPECT_EQ(orbit_figure(orbit, Preset::journal_column).title, "given");
}

TEST(FigureBuilders, ContactHasRadiusAndFractionPanels) {
  ContactInput in{.curves = {{controller_look(0, "PD"), {0.3, 0.4}, {0.2, 0.51}, {0, 0.4}},
                             {controller_look(1, "my TVS"), {0.3, 0.4}, {0.2, 0.3}, {0, 0.1}}},
                  .clearance = 0.5};
  Figure f = contact_figure(in);
  ASSERT_EQ(f.axes.size(), 2u);
  auto m = all_of<MarkerLine>(f.axes[0]);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0]->value, 0.5);
  EXPECT_DOUBLE_EQ(*f.axes[1].y.max, 1.05);
  EXPECT_EQ(f.axes[0].y.label, "max r/g₀");
  // Each controller once in the legend, with its own dash; the lower panel repeats no entries.
  auto lines = all_of<LineSeries>(f.axes[0]);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1]->label, "my TVS");
  EXPECT_NE(lines[0]->style, lines[1]->style);
  for (const auto* l : all_of<LineSeries>(f.axes[1])) EXPECT_TRUE(l->label.empty());
}

TEST(FigureBuilders, MathieuShadesUnstableCellsMergedAlongOmega) {
  MathieuInput in{.controller = controller_look(1, "TVS"), .omega = {1.0, 1.1, 1.2, 1.3}, .p2 = {0.0, 0.1}};
  in.max_multiplier = {0.9, 0.9, 0.9, 0.9, 0.9, 1.2, 1.3, 0.9};
  in.study_p2 = 0.05;
  Figure f = mathieu_figure(in);
  auto cells = all_of<RectSeries>(f.axes[0]);
  ASSERT_EQ(cells.size(), 1u);
  ASSERT_EQ(cells[0]->rects.size(), 1u);
  EXPECT_NEAR(cells[0]->rects[0].x0, 1.05, 1e-12);
  EXPECT_NEAR(cells[0]->rects[0].x1, 1.25, 1e-12);
  EXPECT_NEAR(cells[0]->rects[0].y0, 0.05, 1e-12);
  auto line = all_of<MarkerLine>(f.axes[0]);
  ASSERT_EQ(line.size(), 1u);
  EXPECT_FALSE(line[0]->vertical);
  EXPECT_DOUBLE_EQ(line[0]->value, 0.05);
}

TEST(FigureBuilders, MultipliersDrawTheUnitLine) {
  MultipliersInput in{.curves = {{controller_look(0, "PD"), false, {0.3, 0.4}, {0.5, 1.2}},
                                 {controller_look(0, "PD"), true, {0.3, 0.4}, {0.5, 1.3}}}};
  Figure f = multipliers_figure(in);
  auto m = all_of<MarkerLine>(f.axes[0]);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(m[0]->value, 1.0);
  EXPECT_GT(*f.axes[0].y.max, 1.3);
  // The swept orbits and the continued branch of one controller are two legend entries, not "PD, PD".
  auto lines = all_of<LineSeries>(f.axes[0]);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0]->label, lines[1]->label);
  EXPECT_EQ(lines[1]->style, LineStyle::dotted);
}

TEST(FigureBuilders, ClippedMultipliersKeepTheUnitLineAndMarkWhereTheBranchLeaves) {
  // A continued branch that runs from 0.5 up to 11 and back: with clip = 1.5 the axis stops at 1.5, one triangle
  // sits on the top edge where the branch crosses it upwards (Ω = 0.5), and the tag gives the largest modulus.
  MultipliersInput in{
      .curves = {{controller_look(0, "TVS"), true, {0.3, 0.4, 0.5, 0.6, 0.7}, {0.5, 0.9, 4.0, 11.0, 0.8}}},
      .clip = 1.5};
  Figure f = multipliers_figure(in, Preset::journal_column);
  EXPECT_DOUBLE_EQ(*f.axes[0].y.max, 1.5);
  auto marks = all_of<ScatterSeries>(f.axes[0]);
  ASSERT_EQ(marks.size(), 1u);
  ASSERT_EQ(marks[0]->x.size(), 1u);
  EXPECT_DOUBLE_EQ(marks[0]->x[0], 0.5);
  EXPECT_DOUBLE_EQ(marks[0]->y[0], 1.5);
  EXPECT_NE(marks[0]->label.find("clipped"), std::string::npos);
  auto tags = all_of<TextAnnotation>(f.axes[0]);
  ASSERT_EQ(tags.size(), 1u);
  EXPECT_EQ(tags[0]->text, "max |μ_F| = 11.0");
  EXPECT_DOUBLE_EQ(tags[0]->x, 0.6);
  // Unclipped, the same branch stretches the axis past 11.
  in.clip.reset();
  EXPECT_GT(*multipliers_figure(in).axes[0].y.max, 11.0);
}

TEST(FigureLegends, AZoomedPanelListsOnlyTheSeriesItShows) {
  Figure f;
  Axes ax;
  ax.x.min = 0.4, ax.x.max = 0.6;
  ax.y.min = 0.0, ax.y.max = 1.0;
  ax.series.push_back(ScatterSeries{.label = "period-5", .x = {0.4747}, .y = {0.5}});
  ax.series.push_back(ScatterSeries{.label = "period-3", .x = {1.8, 1.9}, .y = {0.5, 0.5}});
  ax.series.push_back(LineSeries{.label = "branch", .x = {0.3, 0.7}, .y = {2.0, 2.0}});  // above the panel
  ax.series.push_back(MarkerLine{.label = "onset", .vertical = true, .value = 0.425});
  ax.series.push_back(MarkerLine{.label = "paper onset", .vertical = true, .value = 0.70});
  ax.series.push_back(RectSeries{.label = "struck", .rects = {{0.5, 0.68, 0.0, 0.1, palette::black}}});
  f.axes.push_back(ax);
  drop_hidden_legend_entries(f);
  std::vector<std::string> labels;
  for (const Series& s : f.axes[0].series)
    std::visit(
        [&](const auto& v) {
          if constexpr (requires { v.label; })
            if (!v.label.empty()) labels.push_back(v.label);
        },
        s);
  EXPECT_EQ(labels, (std::vector<std::string>{"period-5", "onset", "struck"}));
  // A hidden series keeps its name in the figure's data.
  EXPECT_EQ(std::get<ScatterSeries>(f.axes[0].series[1]).data_label, "period-3");
}

TEST(FigureLegends, EveryPanelOfAMultiPanelFigureIsLettered) {
  Figure f;
  f.axes.resize(3);
  f.axes[1].title = "(b) 0.38 ≤ Ω ≤ 0.80";
  f.axes[2].title = "at rest";
  label_panels(f);
  EXPECT_EQ(f.axes[0].title, "(a)");
  EXPECT_EQ(f.axes[1].title, "(b) 0.38 ≤ Ω ≤ 0.80");
  EXPECT_EQ(f.axes[2].title, "(c) at rest");
  Figure one;
  one.axes.resize(1);
  label_panels(one);
  EXPECT_EQ(one.axes[0].title, "");
}

TEST(FigurePresets, SetSizeFontAndLinesTogether) {
  Figure col = make_figure(Preset::journal_column);
  EXPECT_DOUBLE_EQ(col.width_pt, 252);
  EXPECT_DOUBLE_EQ(col.style.font_size, 8);
  EXPECT_DOUBLE_EQ(col.style.axis_width, 0.5);
  Figure page = make_figure(Preset::journal_page);
  EXPECT_NEAR(page.width_pt, 7.16 * 72, 1e-9);
  EXPECT_EQ(preset_from_name("journal-page"), Preset::journal_page);
  EXPECT_FALSE(preset_from_name("poster"));
  EXPECT_EQ(resolve_title("-", "default", Preset::screen), "");
  EXPECT_EQ(resolve_title("", "default", Preset::screen), "default");
  EXPECT_EQ(resolve_title("", "default", Preset::journal_column), "");
  EXPECT_EQ(resolve_title("given", "default", Preset::journal_page), "given");
}

TEST(FigureLimits, DataExtentPaddedWhenUnset) {
  Axes ax;
  ax.series.push_back(LineSeries{.label = "", .x = {0, 10}, .y = {1, NAN}, .data_label = "", .in_data = true});
  Extent e = resolved_limits(ax, true);
  EXPECT_NEAR(e.lo, -0.4, 1e-12);
  EXPECT_NEAR(e.hi, 10.4, 1e-12);
  ax.x.min = 2;
  EXPECT_DOUBLE_EQ(resolved_limits(ax, true).lo, 2);
}

}  // namespace
}  // namespace whirl
