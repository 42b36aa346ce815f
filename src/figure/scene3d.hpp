// A 3D figure as plain data: geometry in a box [0, size.x] × [0, size.y] × [0, size.z], a camera and
// lights, and three axes that map data ranges onto the box edges. Renderers: src/render/renderer3d.hpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "figure/figure.hpp"

namespace whirl {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct Mesh3D {
  std::vector<Vec3> vertices;
  std::vector<Colour> colours;  // one per vertex
  std::vector<std::array<unsigned, 3>> triangles;
  bool lit = true;  // shaded by the scene's lights (normals from the triangles), else flat vertex colours
};

struct Polyline3D {
  std::vector<Vec3> points;
  Colour colour = palette::black;
  double width_pt = 1.0;
  bool on_top = false;  // drawn without depth test (always visible)
};

struct Light {
  Vec3 direction{0, 0, 1};  // towards the light, box coordinates
  double intensity = 0.7;
};

// Perspective camera looking from eye at target.
struct Camera {
  Vec3 eye{3, -3, 2}, target{0.5, 0.5, 0.5}, up{0, 0, 1};
  double fov_y_deg = 28;
  double near_plane = 0.1, far_plane = 50;
};

// An axis along one box edge: data [min, max] ↦ box [0, size]; the edge is the line through `edge`
// parallel to the axis (the axis' own coordinate of `edge` is ignored).
struct Axis3D {
  std::string label;  // markup
  double min = 0, max = 1;
  std::vector<Tick> ticks;
  Vec3 edge;
};

// A vertical colour bar beside a 3D scene: the sequential map from min (bottom) to max (top).
struct ColourBar {
  bool shown = false;
  std::string label;  // markup, e.g. "dB re g₀²"
  double min = 0, max = 1;
  std::vector<Tick> ticks;
};

struct Scene3D {
  double width_pt = 480, height_pt = 360;
  std::string title;
  Style style;
  Colour background = palette::white;
  Vec3 size{1, 1, 1};
  Camera camera;
  std::vector<Light> lights{{{-0.4, -0.6, 1.0}, 0.65}};
  double ambient = 0.4;
  std::vector<Mesh3D> meshes;
  std::vector<Polyline3D> lines;
  std::array<Axis3D, 3> axes;  // x, y, z
  ColourBar colour_bar;
  std::string note;  // a line under the scene (what a mark means), markup
};

// Cascade (waterfall): one spectrum per speed, stacked along Ω, height = dB.
struct CascadeSlice {
  double omega = 0;
  std::vector<double> frequency, power_db;
};
struct CascadeInput {
  ControllerLook controller;
  std::vector<CascadeSlice> slices;     // increasing Ω; a slice without points: the rotor struck the stator
  std::optional<double> max_frequency;  // ω/ω_n shown; unset: trimmed_max_frequency (spectrum_grid.hpp)
  double dynamic_range_db = 80;         // floor below the highest point
  std::string title;
};
// Box: x = ω/ω_n, y = Ω, z = dB. The synchronous line ω = Ω runs across the surface, struck speeds are
// black strips on the floor (not low amplitude), and a colour bar gives the dB scale. Without a set
// max_frequency the ω axis ends just past the highest frequency that rises 35 % of the dynamic range
// above the floor (and past the largest Ω).
Scene3D cascade_scene(const CascadeInput& in, Preset preset = Preset::screen);

// The whirl orbit unrolled along τ: x = τ, y = x, z = y, with the clearance circle at both ends.
struct Orbit3DInput {
  ControllerLook controller;
  double omega = 0;
  std::vector<double> tau, x, y;
  double clearance = 0.5;
  std::string title;
};
Scene3D orbit_3d_scene(const Orbit3DInput& in, Preset preset = Preset::screen);

// Box coordinate of data value v on an axis of the scene (linear).
double to_box(const Axis3D& axis, double box_size, double v);

}  // namespace whirl

namespace whirl {
// Light grid lines at the ticks on the floor (z = 0) and the back walls (x = 0, y = size.y), and the
// edges of those three faces: the depth cues of a journal 3D plot.
void add_box_grid(Scene3D& scene);
}  // namespace whirl
