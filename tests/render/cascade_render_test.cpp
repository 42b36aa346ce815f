#include <gtest/gtest.h>

#include <cmath>

#include "figure/camera.hpp"
#include "figure/scene3d.hpp"
#include "image_probe.hpp"
#include "render/renderer3d.hpp"

namespace whirl {
namespace {

using test::DecodedPng;

// Spectra whose highest point in every slice sits at ω = Ω, with a weaker sub-harmonic at Ω/3.
CascadeInput synchronous_cascade() {
  CascadeInput in{.controller = controller_look(0, "PD")};
  for (int j = 0; j <= 24; ++j) {
    CascadeSlice s{.omega = 0.3 + 0.05 * j};
    for (int i = 0; i <= 300; ++i) {
      double f = 2.0 * i / 300;
      double p = -80;
      p = std::max(p, -40 - 5000 * (f - s.omega / 3) * (f - s.omega / 3));
      p = std::max(p, -2 - 5000 * (f - s.omega) * (f - s.omega));
      s.frequency.push_back(f);
      s.power_db.push_back(p);
    }
    in.slices.push_back(s);
  }
  in.max_frequency = 2.0;
  return in;
}

TEST(CascadeRender, IsNotBlank) {
  auto gl = make_osmesa_renderer();
  Scene3D scene = cascade_scene(synchronous_cascade());
  Render3DResult r = gl->render(scene, 320, 240);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(r.image.pixels.size(), 320u * 240u * 4u);
  int non_white = 0;
  for (std::size_t i = 0; i < r.image.pixels.size(); i += 4)
    non_white += r.image.pixels[i] < 200 || r.image.pixels[i + 1] < 200 || r.image.pixels[i + 2] < 200;
  EXPECT_GT(non_white, 320 * 240 / 10);
}

TEST(CascadeRender, SameSceneSameBytes) {
  auto gl = make_osmesa_renderer();
  Scene3D scene = cascade_scene(synchronous_cascade());
  ScenePng a = render_scene_png(scene, *gl, 72), b = render_scene_png(scene, *gl, 72);
  ASSERT_TRUE(a.ok()) << a.reason;
  EXPECT_EQ(a.png, b.png);
}

TEST(CascadeRender, HighestPeakIsWhereTheSynchronousLineIs) {
  auto gl = make_osmesa_renderer();
  Scene3D scene = cascade_scene(synchronous_cascade());
  const double dpi = 144, s = dpi / 72;
  ScenePng out = render_scene_png(scene, *gl, dpi);
  ASSERT_TRUE(out.ok()) << out.reason;
  DecodedPng png(out.png);
  ASSERT_TRUE(png.ok());
  auto vermillion_near = [&](const Vec3& p) {
    auto q = project(scene.camera, p, scene.width_pt, scene.height_pt);
    if (!q) return false;
    int cx = static_cast<int>(q->x * s), cy = static_cast<int>(q->y * s);
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) {
        auto px = png.at(cx + dx, cy + dy);
        if (px.r > 170 && px.g > 60 && px.g < 130 && px.b < 60) return true;
      }
    return false;
  };
  const Axis3D& fx = scene.axes[0];
  const Axis3D& om = scene.axes[1];
  const Axis3D& db = scene.axes[2];
  // The highest peak of the middle slice, Ω = 0.9 at ω = 0.9, −2 dB.
  Vec3 peak{to_box(fx, scene.size.x, 0.9), to_box(om, scene.size.y, 0.9), to_box(db, scene.size.z, -2)};
  EXPECT_TRUE(vermillion_near(peak)) << "synchronous line at the peak";
  // And the sub-harmonic peak of that slice is not on it.
  Vec3 sub{to_box(fx, scene.size.x, 0.3), to_box(om, scene.size.y, 0.9), to_box(db, scene.size.z, -40)};
  EXPECT_FALSE(vermillion_near(sub));
}

TEST(CascadeRender, NullRendererReportsWhyInsteadOfThrowing) {
  auto null = make_null_renderer();
  Scene3D scene = cascade_scene(synchronous_cascade());
  Render3DResult r = null->render(scene, 100, 100);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("unavailable"), std::string::npos);
  ScenePng png = render_scene_png(scene, *null);
  EXPECT_FALSE(png.ok());
  EXPECT_TRUE(png.png.empty());
  EXPECT_EQ(save_scene_png(scene, *null, "/tmp/never-written.png"), r.reason);
}

TEST(CascadeRender, OrbitAlongTauRenders) {
  auto gl = make_osmesa_renderer();
  Orbit3DInput in{.controller = controller_look(0, "PD"), .omega = 0.55};
  for (int i = 0; i < 500; ++i)
    in.tau.push_back(i * 0.05), in.x.push_back(0.5 * std::cos(0.55 * i * 0.05)),
        in.y.push_back(0.5 * std::sin(0.55 * i * 0.05));
  ScenePng out = render_scene_png(orbit_3d_scene(in), *gl, 72);
  ASSERT_TRUE(out.ok()) << out.reason;
  DecodedPng png(out.png);
  EXPECT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 480);
}

}  // namespace
}  // namespace whirl
