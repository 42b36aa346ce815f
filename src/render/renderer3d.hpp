// 3D back ends: turn a plain-data Scene3D into RGBA pixels. OSMesa (software GL, llvmpipe) draws the
// geometry; the Cairo overlay (render_scene_png) adds tick labels, axis labels and the title, projecting
// 3D tick positions with the same camera matrices (figure/camera.hpp). A renderer that cannot draw
// returns a reason instead of throwing, so a report can still render every 2D figure.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "figure/scene3d.hpp"

namespace whirl {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // RGBA8, straight alpha, rows top to bottom
};

struct Render3DResult {
  RgbaImage image;     // valid when ok()
  std::string reason;  // why there is no image ("OSMesa: cannot create a context", "null renderer: …")
  bool ok() const { return reason.empty(); }
};

class Renderer3D {
 public:
  virtual ~Renderer3D() = default;
  virtual std::string name() const = 0;
  virtual Render3DResult render(const Scene3D& scene, int width_px, int height_px) = 0;
};

// Off-screen OpenGL through OSMesa (fixed-function GL, 2× supersampled). Thread-safe: renders are serialised.
// Deterministic: the same scene gives the same bytes; checked with LP_NUM_THREADS = 0, 1 and 4 (llvmpipe
// rasterises tiles independently), so the environment is left alone.
std::unique_ptr<Renderer3D> make_osmesa_renderer();
// Renders nothing and says so: "3D rendering unavailable (null renderer)".
std::unique_ptr<Renderer3D> make_null_renderer();

struct ScenePng {
  std::string png;     // PNG bytes when ok()
  std::string reason;  // else why not
  bool ok() const { return reason.empty(); }
};

// Geometry from the renderer, axes and text by Cairo, encoded as PNG at dpi.
ScenePng render_scene_png(const Scene3D& scene, Renderer3D& renderer, double dpi = 200);
// Writes the PNG; returns the reason on failure (nothing written), "" on success.
std::string save_scene_png(const Scene3D& scene, Renderer3D& renderer, const std::string& path, double dpi = 200);

}  // namespace whirl
