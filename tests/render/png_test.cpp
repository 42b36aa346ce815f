#include <gtest/gtest.h>

#include <cmath>

#include "figure/builders.hpp"
#include "image_probe.hpp"
#include "render/cairo_renderer.hpp"
#include "render/layout.hpp"

namespace whirl {
namespace {

using test::DecodedPng;
using test::near_colour;

Figure plain_figure() {
  Figure f;
  f.width_pt = 200, f.height_pt = 150;
  Axes ax;
  ax.x.min = 0, ax.x.max = 10, ax.y.min = 0, ax.y.max = 10;
  f.axes.push_back(ax);
  return f;
}

TEST(RenderPng, DecodesWithTheSizeTheDpiGives) {
  Figure f = plain_figure();
  DecodedPng png(render_png(f, 144));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 400);
  EXPECT_EQ(png.height(), 300);
  DecodedPng default_dpi(render_png(f));
  EXPECT_EQ(default_dpi.width(), static_cast<int>(std::lround(200 * 200 / 72.0)));
}

TEST(RenderPng, BackgroundIsWhiteAndTheFrameIsBlack) {
  Figure f = plain_figure();
  DecodedPng png(render_png(f, 72));
  FigureLayout L = layout_figure(f);
  const Box& p = L.axes[0].plot;
  EXPECT_TRUE(png.is_white(1, 1));
  EXPECT_TRUE(png.is_white(static_cast<int>(p.x + p.w / 2), static_cast<int>(p.y + p.h / 2)));
  // The frame's left edge runs down the plot box.
  auto edge = png.at(static_cast<int>(std::floor(p.x)), static_cast<int>(p.y + p.h / 2));
  auto edge2 = png.at(static_cast<int>(std::ceil(p.x)), static_cast<int>(p.y + p.h / 2));
  EXPECT_TRUE(edge.r < 128 || edge2.r < 128);
}

TEST(RenderPng, KnownLineLandsOnTheExpectedPixels) {
  Figure f = plain_figure();
  f.style.line_width = 2;
  f.axes[0].series.push_back(LineSeries{
      .label = "", .x = {0, 10}, .y = {5, 5}, .colour = palette::vermillion, .data_label = "", .in_data = true});
  f.axes[0].series.push_back(LineSeries{
      .label = "", .x = {2.5, 2.5}, .y = {0, 10}, .colour = palette::blue, .data_label = "", .in_data = true});
  const double dpi = 144, s = dpi / 72;
  DecodedPng png(render_png(f, dpi));
  FigureLayout layout = layout_figure(f);
  const AxesLayout& L = layout.axes[0];
  int y5 = static_cast<int>(L.py(5) * s), x25 = static_cast<int>(L.px(2.5) * s);
  int xm = static_cast<int>(L.px(7.5) * s), ym = static_cast<int>(L.py(7.5) * s);
  EXPECT_TRUE(near_colour(png.at(xm, y5), 0xD5, 0x5E, 0x00)) << "horizontal line at y = 5";
  EXPECT_TRUE(png.is_white(xm, y5 - 6)) << "nothing 3 pt above it";
  EXPECT_TRUE(png.is_white(xm, y5 + 6));
  EXPECT_TRUE(near_colour(png.at(x25, ym), 0x00, 0x72, 0xB2)) << "vertical line at x = 2.5";
  EXPECT_TRUE(png.is_white(x25 + 6, ym));
}

TEST(RenderPng, ClearanceCircleHasTheRightRadiusInPixels) {
  OrbitInput in{.controller = controller_look(0, "PD"), .omega = 0.55, .clearance = 0.5, .pole_face = 0, .title = "-"};
  Figure f = orbit_figure(in);
  std::get<LineSeries>(f.axes[0].series.back()).x.clear();  // only the circle
  std::get<CircleSeries>(f.axes[0].series[0]).style = LineStyle::solid;
  const double dpi = 144, s = dpi / 72;
  DecodedPng png(render_png(f, dpi));
  FigureLayout layout = layout_figure(f);
  const AxesLayout& L = layout.axes[0];
  double cx = L.px(0) * s, cy = L.py(0) * s;
  double expected = (L.px(0.5) - L.px(0)) * s;
  EXPECT_NEAR(expected, (L.py(0) - L.py(0.5)) * s, 0.01) << "equal aspect";
  // Walk right, left, up and down from the centre to the first dark pixel.
  for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
    int r = 0;
    for (; r < 2 * expected; ++r) {
      auto p = png.at(static_cast<int>(cx + dx * r), static_cast<int>(cy + dy * r));
      if (p.r < 128) break;
    }
    EXPECT_NEAR(r, expected, 2.0) << "direction " << dx << "," << dy;
  }
}

TEST(RenderPng, DenseScatterIsRasterisedWhereThePointsAre) {
  Figure f = plain_figure();
  ScatterSeries s{.label = "", .colour = palette::blue, .data_label = "", .in_data = true};
  for (int i = 0; i < 20000; ++i) s.x.push_back(2 + 2.0 * (i % 100) / 100), s.y.push_back(2 + 2.0 * (i / 100) / 200);
  f.axes[0].series.push_back(s);
  DecodedPng png(render_png(f, 144));
  FigureLayout layout = layout_figure(f);
  const AxesLayout& L = layout.axes[0];
  EXPECT_TRUE(near_colour(png.at(static_cast<int>(L.px(3) * 2), static_cast<int>(L.py(3) * 2)), 0x00, 0x72, 0xB2));
  EXPECT_TRUE(png.is_white(static_cast<int>(L.px(7) * 2), static_cast<int>(L.py(7) * 2)));
}

TEST(RenderPng, SameFigureSameBytes) {
  OrbitInput in{
      .controller = controller_look(0, "PD"), .omega = 0.55, .x = {0.5, 0, -0.5, 0, 0.5}, .y = {0, 0.5, 0, -0.5, 0}};
  EXPECT_EQ(render_png(orbit_figure(in)), render_png(orbit_figure(in)));
}

}  // namespace
}  // namespace whirl
