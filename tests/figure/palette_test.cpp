#include "figure/palette.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>

#include "figure/builders.hpp"

namespace whirl {
namespace {

auto key(const Colour& c) { return std::tuple{c.r, c.g, c.b}; }

TEST(Palette, ControllersAreColouredByStudyOrderNotByName) {
  EXPECT_EQ(controller_look(0, "anything").colour, controller_colour(std::size_t{0}));
  EXPECT_EQ(controller_look(2, "PD (mean gain)").colour, controller_colour(std::size_t{2}));
  EXPECT_EQ(controller_colour(std::size_t{6}), controller_colour(std::size_t{0}));
  std::set<std::tuple<double, double, double>> first_six;
  for (std::size_t i = 0; i < 6; ++i) first_six.insert(key(controller_colour(i)));
  EXPECT_EQ(first_six.size(), 6u);
  EXPECT_EQ(controller_look(1, "my TVS").label, "my TVS");
}

TEST(Palette, NeighbouringControllersDifferInDashAndMarkerToo) {
  // The second channel survives grey-scale printing: the first four controllers differ in both.
  std::set<LineStyle> lines;
  std::set<MarkerShape> markers;
  for (std::size_t i = 0; i < 4; ++i)
    lines.insert(controller_look(i, "c").line), markers.insert(controller_look(i, "c").marker);
  EXPECT_EQ(lines.size(), 4u);
  EXPECT_EQ(markers.size(), 4u);
  EXPECT_EQ(controller_look(0, "c").line, LineStyle::solid);
}

TEST(Palette, ControllerLookIsTheSameInEveryBuilder) {
  const ControllerLook tvs = controller_look(1, "TVS");
  OrbitInput orbit{.controller = tvs, .omega = 0.55, .x = {0.1, 0.2}, .y = {0.0, 0.1}};
  Figure f = orbit_figure(orbit);
  const LineSeries* line = nullptr;
  for (const auto& s : f.axes[0].series)
    if (auto* l = std::get_if<LineSeries>(&s)) line = l;
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(line->colour, tvs.colour);
  MultipliersInput m{.curves = {{.controller = tvs, .omega = {0.5, 0.6}, .max_modulus = {0.5, 0.6}}}};
  const Figure mf = multipliers_figure(m);
  const auto& curve = std::get<LineSeries>(mf.axes[0].series[0]);
  EXPECT_EQ(curve.colour, tvs.colour);
  EXPECT_EQ(curve.style, tvs.line);
  EXPECT_EQ(curve.label, "TVS");
}

TEST(Palette, ResponseClassesHaveFixedDistinctColours) {
  std::set<std::tuple<double, double, double>> seen;
  for (std::string c : {"period-1", "period-2", "period-3", "period-4", "period-5", "period-6", "quasi-periodic",
                        "chaotic", "struck-stator", "diverged", "unresolved"})
    seen.insert(key(class_colour(parse_response_class(c))));
  EXPECT_EQ(seen.size(), 11u);
  EXPECT_EQ(class_colour(parse_response_class("period-1")), palette::blue);
  EXPECT_EQ(class_colour(parse_response_class("period-5")), palette::orange);
  EXPECT_EQ(class_colour(parse_response_class("period-16")), class_colour(parse_response_class("period-7")));
  EXPECT_EQ(class_colour({ResponseKind::unresolved}), palette::dark_grey);
  EXPECT_EQ(class_colour({ResponseKind::periodic, 0}), palette::dark_grey);  // no period: not a period-n colour
}

TEST(Palette, SequentialMapRunsDarkToLight) {
  auto luminance = [](Colour c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  double previous = -1;
  for (double t = 0; t <= 1.0001; t += 0.125) {
    double l = luminance(sequential_colour(t));
    EXPECT_GT(l, previous);
    previous = l;
  }
}

}  // namespace
}  // namespace whirl
