// 3D scenes: the cascade (waterfall) of spectra against Ω and the whirl orbit unrolled along τ.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "figure/builders.hpp"
#include "figure/naming.hpp"
#include "figure/scene3d.hpp"
#include "figure/spectrum_grid.hpp"
#include "figure/ticks.hpp"

namespace whirl {

double to_box(const Axis3D& axis, double box_size, double v) {
  return (v - axis.min) / (axis.max - axis.min) * box_size;
}

void add_box_grid(Scene3D& s) {
  const Colour grid = rgb_hex(0xD0D0D0), edge = rgb_hex(0x808080);
  const double w = 0.5 * s.style.axis_width;
  auto line = [&](Vec3 a, Vec3 b, Colour c, double width) { s.lines.push_back({{a, b}, c, width, false}); };
  const auto& [ax, ay, az] = s.axes;
  for (const auto& t : ax.ticks) {
    double x = to_box(ax, s.size.x, t.value);
    line({x, 0, 0}, {x, s.size.y, 0}, grid, w);
    line({x, s.size.y, 0}, {x, s.size.y, s.size.z}, grid, w);
  }
  for (const auto& t : ay.ticks) {
    double y = to_box(ay, s.size.y, t.value);
    line({0, y, 0}, {s.size.x, y, 0}, grid, w);
    line({0, y, 0}, {0, y, s.size.z}, grid, w);
  }
  for (const auto& t : az.ticks) {
    double z = to_box(az, s.size.z, t.value);
    line({0, 0, z}, {0, s.size.y, z}, grid, w);
    line({0, s.size.y, z}, {s.size.x, s.size.y, z}, grid, w);
  }
  const double X = s.size.x, Y = s.size.y, Z = s.size.z, e = s.style.axis_width;
  line({0, 0, 0}, {X, 0, 0}, edge, e);
  line({X, 0, 0}, {X, Y, 0}, edge, e);
  line({0, 0, 0}, {0, Y, 0}, edge, e);
  line({0, Y, 0}, {X, Y, 0}, edge, e);
  line({0, 0, 0}, {0, 0, Z}, edge, e);
  line({0, Y, 0}, {0, Y, Z}, edge, e);
  line({X, Y, 0}, {X, Y, Z}, edge, e);
  line({0, 0, Z}, {0, Y, Z}, edge, e);
  line({0, Y, Z}, {X, Y, Z}, edge, e);
}

namespace {

Scene3D base_scene(Preset preset) {
  Figure f = make_figure(preset);
  Scene3D s;
  s.style = f.style;
  s.width_pt = f.width_pt;
  s.height_pt = f.width_pt * 0.72;
  return s;
}

}  // namespace

Scene3D cascade_scene(const CascadeInput& in, Preset preset) {
  Scene3D s = base_scene(preset);
  s.title = resolve_title(in.title, in.controller.label + ": cascade of spectra of x", preset);
  s.size = {1.6, 1.2, 0.55};
  const SpectrumLevels levels = spectrum_levels(in.slices, in.dynamic_range_db);
  const double top = levels.top, floor = levels.floor;
  double fmax = in.max_frequency ? *in.max_frequency : trimmed_max_frequency(in.slices, levels, in.dynamic_range_db);
  if (!(fmax > 0)) fmax = 1;
  double wlo = in.slices.empty() ? 0 : in.slices.front().omega, whi = in.slices.empty() ? 1 : in.slices.back().omega;
  if (!(whi > wlo)) whi = wlo + 1;

  // Columns: the surface's vertices sit at bins nodes b·fmax/(bins − 1), each holding its spectrum max-pooled over
  // the cell around it.
  std::size_t bins = 0;
  for (const auto& sl : in.slices) bins = std::max(bins, sl.frequency.size());
  bins = std::clamp<std::size_t>(bins, 2, 320);
  const double node_step = fmax / static_cast<double>(bins - 1);
  const FrequencyCells cells{.lo = -0.5 * node_step, .width = node_step, .count = bins};
  std::vector<std::vector<double>> grid(in.slices.size());
  for (std::size_t j = 0; j < in.slices.size(); ++j) {
    grid[j] = max_pooled(in.slices[j], cells, 0, fmax);
    for (std::size_t b = 1; b < bins; ++b)  // empty cells (coarse spectra) take their left neighbour
      if (!std::isfinite(grid[j][b])) grid[j][b] = grid[j][b - 1];
    for (double& v : grid[j]) v = std::max(v, floor);
  }

  s.axes[0] = {.label = "ω/ω_n", .min = 0, .max = fmax, .ticks = nice_ticks(0, fmax, 6), .edge = {0, 0, 0}};
  s.axes[1] = {.label = "Ω", .min = wlo, .max = whi, .ticks = nice_ticks(wlo, whi, 6), .edge = {s.size.x, 0, 0}};
  s.axes[2] = {.label = "dB", .min = floor, .max = top, .ticks = nice_ticks(floor, top, 5), .edge = {0, 0, 0}};
  s.colour_bar = {.shown = true, .label = "dB re g₀²", .min = floor, .max = top, .ticks = nice_ticks(floor, top, 5)};
  add_box_grid(s);
  std::vector<bool> struck(in.slices.size());
  for (std::size_t j = 0; j < in.slices.size(); ++j) struck[j] = in.slices[j].frequency.empty();

  auto bx = [&](std::size_t b) { return static_cast<double>(b) / static_cast<double>(bins - 1) * s.size.x; };
  auto by = [&](std::size_t j) { return to_box(s.axes[1], s.size.y, in.slices[j].omega); };
  auto bz = [&](double db) { return to_box(s.axes[2], s.size.z, db); };
  Mesh3D mesh;
  for (std::size_t j = 0; j < in.slices.size(); ++j)
    for (std::size_t b = 0; b < bins; ++b) {
      mesh.vertices.push_back({bx(b), by(j), bz(grid[j][b])});
      mesh.colours.push_back(struck[j] ? class_colour({ResponseKind::struck_stator})
                                       : sequential_colour((grid[j][b] - floor) / (top - floor)));
    }
  for (std::size_t j = 0; j + 1 < in.slices.size(); ++j)
    for (std::size_t b = 0; b + 1 < bins; ++b) {
      auto i0 = static_cast<unsigned>(j * bins + b), i1 = i0 + 1, i2 = static_cast<unsigned>(i0 + bins), i3 = i2 + 1;
      mesh.triangles.push_back({i0, i1, i3});
      mesh.triangles.push_back({i0, i3, i2});
    }
  s.meshes.push_back(std::move(mesh));

  std::size_t every = std::max<std::size_t>(1, (in.slices.size() + 39) / 40);
  for (std::size_t j = 0; j < in.slices.size(); j += every) {
    Polyline3D p{.points = {}, .colour = rgb_hex(0x303030), .width_pt = 0.45 * s.style.line_width, .on_top = false};
    for (std::size_t b = 0; b < bins; ++b) p.points.push_back({bx(b), by(j), bz(grid[j][b]) + 0.002});
    s.lines.push_back(std::move(p));
  }
  // Struck speeds: a thick black line across the floor, so a gap never reads as a quiet spectrum.
  bool any_struck = false;
  for (std::size_t j = 0; j < in.slices.size(); ++j) {
    if (!struck[j]) continue;
    any_struck = true;
    s.lines.push_back(Polyline3D{.points = {{0, by(j), 0.003}, {s.size.x, by(j), 0.003}},
                                 .colour = class_colour({ResponseKind::struck_stator}),
                                 .width_pt = 1.8 * s.style.line_width,
                                 .on_top = false});
  }
  if (any_struck) s.note = "black strips on the floor: the rotor struck the stator (no spectrum)";
  Polyline3D sync{.points = {}, .colour = palette::vermillion, .width_pt = 1.6 * s.style.line_width, .on_top = false};
  for (std::size_t j = 0; j < in.slices.size(); ++j) {
    double w = in.slices[j].omega;
    if (w < 0 || w > fmax) continue;
    sync.points.push_back({w / fmax * s.size.x, by(j), bz(grid[j][cells.index(w)]) + 0.006});
  }
  if (sync.points.size() >= 2) s.lines.push_back(std::move(sync));

  s.camera.target = {0.5 * s.size.x, 0.5 * s.size.y, 0.2 * s.size.z};
  s.camera.eye = {s.camera.target.x + 1.75, s.camera.target.y - 3.1, s.camera.target.z + 2.0};
  s.camera.fov_y_deg = 30;
  return s;
}

Scene3D orbit_3d_scene(const Orbit3DInput& in, Preset preset) {
  Scene3D s = base_scene(preset);
  s.title =
      resolve_title(in.title, in.controller.label + ": whirl orbit along τ, Ω = " + format_omega(in.omega), preset);
  s.size = {2.0, 0.8, 0.8};
  double extent = in.clearance;
  for (std::size_t i = 0; i < in.x.size() && i < in.y.size(); ++i)
    if (std::isfinite(in.x[i]) && std::isfinite(in.y[i]))
      extent = std::max({extent, std::fabs(in.x[i]), std::fabs(in.y[i])});
  extent *= 1.1;
  double t0 = in.tau.empty() ? 0 : in.tau.front(), t1 = in.tau.empty() ? 1 : in.tau.back();
  if (!(t1 > t0)) t1 = t0 + 1;
  s.axes[0] = {.label = "τ", .min = t0, .max = t1, .ticks = nice_ticks(t0, t1, 6), .edge = {0, 0, 0}};
  s.axes[1] = {.label = "x/g₀",
               .min = -extent,
               .max = extent,
               .ticks = nice_ticks(-extent, extent, 5),
               .edge = {s.size.x, 0, 0}};
  s.axes[2] = {
      .label = "y/g₀", .min = -extent, .max = extent, .ticks = nice_ticks(-extent, extent, 5), .edge = {0, 0, 0}};
  add_box_grid(s);
  auto point = [&](double t, double x, double y) {
    return Vec3{to_box(s.axes[0], s.size.x, t), to_box(s.axes[1], s.size.y, x), to_box(s.axes[2], s.size.z, y)};
  };
  for (double t : {t0, t1}) {
    Polyline3D circle{.points = {}, .colour = palette::grey, .width_pt = 0.8 * s.style.line_width, .on_top = false};
    for (int k = 0; k <= 96; ++k) {
      double a = 2 * std::numbers::pi * k / 96;
      circle.points.push_back(point(t, in.clearance * std::cos(a), in.clearance * std::sin(a)));
    }
    s.lines.push_back(std::move(circle));
  }
  Polyline3D shadow{.points = {}, .colour = rgb_hex(0xBBBBBB), .width_pt = 0.6 * s.style.line_width, .on_top = false};
  Polyline3D path{.points = {}, .colour = in.controller.colour, .width_pt = 1.1 * s.style.line_width, .on_top = false};
  for (std::size_t i = 0; i < in.tau.size() && i < in.x.size() && i < in.y.size(); ++i) {
    if (!std::isfinite(in.x[i]) || !std::isfinite(in.y[i])) continue;
    path.points.push_back(point(in.tau[i], in.x[i], in.y[i]));
    Vec3 floor_point = path.points.back();
    floor_point.z = 0.001;
    shadow.points.push_back(floor_point);
  }
  s.lines.push_back(std::move(shadow));
  s.lines.push_back(std::move(path));
  s.camera.target = {0.5 * s.size.x, 0.5 * s.size.y, 0.5 * s.size.z};
  s.camera.eye = {s.camera.target.x + 1.6, s.camera.target.y - 3.4, s.camera.target.z + 1.7};
  s.camera.fov_y_deg = 30;
  return s;
}

}  // namespace whirl
