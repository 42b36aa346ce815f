#include <gtest/gtest.h>

#include <cmath>

#include "figure/camera.hpp"
#include "figure/scene3d.hpp"

namespace whirl {
namespace {

CascadeInput synthetic_cascade() {
  CascadeInput in{.controller = controller_look(0, "PD")};
  for (int j = 0; j <= 20; ++j) {
    CascadeSlice s{.omega = 0.2 + 0.05 * j};
    for (int i = 0; i <= 200; ++i) {
      double f = 3.0 * i / 200;
      s.frequency.push_back(f);
      s.power_db.push_back(std::max(-80.0, -5 - 4000 * (f - s.omega) * (f - s.omega)));
    }
    in.slices.push_back(s);
  }
  return in;
}

TEST(CascadeScene, SurfaceHasOneRowPerSpeedAndTheSynchronousLineFollowsOmega) {
  Scene3D s = cascade_scene(synthetic_cascade());
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].vertices.size() % 21, 0u);
  const Polyline3D* sync = nullptr;
  for (const auto& l : s.lines)
    if (l.colour == palette::vermillion) sync = &l;
  ASSERT_NE(sync, nullptr);
  ASSERT_EQ(sync->points.size(), 21u);
  for (std::size_t j = 0; j < 21; ++j) {
    double omega = 0.2 + 0.05 * j;
    EXPECT_NEAR(sync->points[j].x, omega / s.axes[0].max * s.size.x, 0.01);
    EXPECT_NEAR(sync->points[j].y, to_box(s.axes[1], s.size.y, omega), 1e-12);
    EXPECT_GT(sync->points[j].z, 0.95 * s.size.z);  // the synchronous peak is the top of each slice
  }
  EXPECT_EQ(s.axes[0].label, "ω/ω_n");
  EXPECT_EQ(s.axes[1].label, "Ω");
}

TEST(CascadeScene, FrequencyAxisIsTrimmedToTheContentAndHasAColourBar) {
  // Content reaches Ω = 1.2 (the synchronous peak); the spectra run to 3: the axis must not.
  Scene3D s = cascade_scene(synthetic_cascade());
  EXPECT_GT(s.axes[0].max, 1.2);
  EXPECT_LT(s.axes[0].max, 1.5);
  EXPECT_TRUE(s.colour_bar.shown);
  EXPECT_DOUBLE_EQ(s.colour_bar.max, s.axes[2].max);
  EXPECT_DOUBLE_EQ(s.colour_bar.min, s.axes[2].min);
}

TEST(CascadeScene, StruckSpeedsAreBlackStripsNotLowAmplitude) {
  CascadeInput in = synthetic_cascade();
  in.slices[5].frequency.clear(), in.slices[5].power_db.clear();
  Scene3D s = cascade_scene(in);
  const std::size_t bins = s.meshes[0].vertices.size() / in.slices.size();
  EXPECT_EQ(s.meshes[0].colours[5 * bins + 3], class_colour(parse_response_class("struck-stator")));
  EXPECT_NE(s.meshes[0].colours[4 * bins + 3], class_colour(parse_response_class("struck-stator")));
  bool strip = false;
  for (const auto& l : s.lines)
    strip |= l.colour == class_colour(parse_response_class("struck-stator")) && l.points.size() == 2 &&
             std::fabs(l.points[0].y - to_box(s.axes[1], s.size.y, in.slices[5].omega)) < 1e-12;
  EXPECT_TRUE(strip);
  EXPECT_FALSE(s.note.empty());
}

TEST(CascadeScene, CameraProjectsTargetToTheImageCentre) {
  Scene3D s = cascade_scene(synthetic_cascade());
  auto p = project(s.camera, s.camera.target, 400, 300);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 200, 1e-9);
  EXPECT_NEAR(p->y, 150, 1e-9);
  auto up = project(s.camera, {s.camera.target.x, s.camera.target.y, s.camera.target.z + 0.1}, 400, 300);
  EXPECT_LT(up->y, p->y);  // +z is up in the image
}

TEST(CascadeScene, OrbitUnrolledAlongTauWithClearanceCircles) {
  Orbit3DInput in{.controller = controller_look(0, "PD"), .omega = 0.55};
  for (int i = 0; i < 100; ++i)
    in.tau.push_back(i * 0.1), in.x.push_back(0.5 * std::cos(i * 0.055)), in.y.push_back(0.5 * std::sin(i * 0.055));
  Scene3D s = orbit_3d_scene(in);
  EXPECT_EQ(s.axes[0].label, "τ");
  EXPECT_EQ(s.lines.back().points.size(), 100u);
  EXPECT_EQ(s.lines.back().colour, controller_look(0, "PD").colour);
  EXPECT_NEAR(s.lines.back().points.back().x, s.size.x, 1e-12);
}

}  // namespace
}  // namespace whirl
