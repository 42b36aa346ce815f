// The one file that owns an OpenGL context: OSMesa, software (llvmpipe), legacy fixed-function GL.
// libOSMesa is opened on the first 3D render, not linked: it brings libLLVM, whose loading and static
// start-up cost every whirl process tens of milliseconds (docs/architecture.md), and most commands draw no
// 3D scene. The headers give only the types of the functions looked up.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "figure/camera.hpp"
#include "render/renderer3d.hpp"

namespace whirl {
namespace {

constexpr int supersample = 2;  // OSMesa has no MSAA: draw at 2× and box-filter down

std::mutex gl_mutex;  // one context current at a time; 3D figures are few

// The OSMesa and GL entry points this renderer calls, looked up in the library once.
struct GlApi {
  decltype(&::OSMesaCreateContextExt) OSMesaCreateContextExt = nullptr;
  decltype(&::OSMesaMakeCurrent) OSMesaMakeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) OSMesaDestroyContext = nullptr;
  decltype(&::glViewport) glViewport = nullptr;
  decltype(&::glClearColor) glClearColor = nullptr;
  decltype(&::glClear) glClear = nullptr;
  decltype(&::glMatrixMode) glMatrixMode = nullptr;
  decltype(&::glLoadMatrixd) glLoadMatrixd = nullptr;
  decltype(&::glEnable) glEnable = nullptr;
  decltype(&::glDisable) glDisable = nullptr;
  decltype(&::glDepthFunc) glDepthFunc = nullptr;
  decltype(&::glBlendFunc) glBlendFunc = nullptr;
  decltype(&::glShadeModel) glShadeModel = nullptr;
  decltype(&::glPolygonOffset) glPolygonOffset = nullptr;
  decltype(&::glBegin) glBegin = nullptr;
  decltype(&::glEnd) glEnd = nullptr;
  decltype(&::glColor4d) glColor4d = nullptr;
  decltype(&::glVertex3d) glVertex3d = nullptr;
  decltype(&::glLineWidth) glLineWidth = nullptr;
  decltype(&::glFinish) glFinish = nullptr;
  std::string reason;  // why the library could not be used ("" when every entry point was found)
};

template <class F>
void look_up(void* library, const char* name, F& entry, std::string& reason) {
  entry = reinterpret_cast<F>(dlsym(library, name));
  if (!entry && reason.empty()) reason = std::string("OSMesa: ") + name + " not found in " WHIRL_OSMESA_LIBRARY;
}

// Opened on first use and kept for the process (OSMesa is not meant to be unloaded). The configured
// library first, then the soname, so a build folder moved to a machine with only the runtime package works.
const GlApi& gl_api() {
  static const GlApi api = [] {
    GlApi a;
    void* library = dlopen(WHIRL_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!library) library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!library) {
      const char* error = dlerror();
      a.reason = std::string("OSMesa: cannot load " WHIRL_OSMESA_LIBRARY) + (error ? std::string(": ") + error : "");
      return a;
    }
#define WHIRL_GL_ENTRY(name) look_up(library, #name, a.name, a.reason)
    WHIRL_GL_ENTRY(OSMesaCreateContextExt);
    WHIRL_GL_ENTRY(OSMesaMakeCurrent);
    WHIRL_GL_ENTRY(OSMesaDestroyContext);
    WHIRL_GL_ENTRY(glViewport);
    WHIRL_GL_ENTRY(glClearColor);
    WHIRL_GL_ENTRY(glClear);
    WHIRL_GL_ENTRY(glMatrixMode);
    WHIRL_GL_ENTRY(glLoadMatrixd);
    WHIRL_GL_ENTRY(glEnable);
    WHIRL_GL_ENTRY(glDisable);
    WHIRL_GL_ENTRY(glDepthFunc);
    WHIRL_GL_ENTRY(glBlendFunc);
    WHIRL_GL_ENTRY(glShadeModel);
    WHIRL_GL_ENTRY(glPolygonOffset);
    WHIRL_GL_ENTRY(glBegin);
    WHIRL_GL_ENTRY(glEnd);
    WHIRL_GL_ENTRY(glColor4d);
    WHIRL_GL_ENTRY(glVertex3d);
    WHIRL_GL_ENTRY(glLineWidth);
    WHIRL_GL_ENTRY(glFinish);
#undef WHIRL_GL_ENTRY
    return a;
  }();
  return api;
}

struct Normal {
  double x = 0, y = 0, z = 0;
};

// Per-vertex colours shaded by the scene's lights (two-sided Lambert + ambient), computed on the CPU so
// the result does not depend on GL lighting state.
std::vector<Colour> shade(const Scene3D& s, const Mesh3D& m) {
  if (!m.lit) return m.colours;
  std::vector<Normal> n(m.vertices.size());
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    Normal f{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};  // area-weighted
    for (unsigned i : t) n[i].x += f.x, n[i].y += f.y, n[i].z += f.z;
  }
  std::vector<Colour> out(m.colours);
  for (std::size_t i = 0; i < out.size() && i < n.size(); ++i) {
    double len = std::sqrt(n[i].x * n[i].x + n[i].y * n[i].y + n[i].z * n[i].z);
    double k = s.ambient;
    if (len > 0)
      for (const auto& l : s.lights) {
        double ll =
            std::sqrt(l.direction.x * l.direction.x + l.direction.y * l.direction.y + l.direction.z * l.direction.z);
        if (ll == 0) continue;
        double d = (n[i].x * l.direction.x + n[i].y * l.direction.y + n[i].z * l.direction.z) / (len * ll);
        k += l.intensity * std::fabs(d);
      }
    k = std::min(k, 1.15);
    out[i].r = std::min(1.0, out[i].r * k), out[i].g = std::min(1.0, out[i].g * k),
    out[i].b = std::min(1.0, out[i].b * k);
  }
  return out;
}

class OsmesaRenderer final : public Renderer3D {
 public:
  std::string name() const override { return "osmesa"; }

  Render3DResult render(const Scene3D& s, int width_px, int height_px) override {
    if (width_px <= 0 || height_px <= 0) return {{}, "OSMesa: empty image requested"};
    const int W = width_px * supersample, H = height_px * supersample;
    if (W > 16384 || H > 16384)
      return {{}, "OSMesa: image too large (" + std::to_string(W) + "×" + std::to_string(H) + ")"};
    const GlApi& gl = gl_api();
    if (!gl.reason.empty()) return {{}, gl.reason};
    std::lock_guard lock(gl_mutex);
    OSMesaContext ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx) return {{}, "OSMesa: cannot create an off-screen GL context"};
    std::vector<std::uint8_t> buffer(static_cast<std::size_t>(W) * H * 4);
    if (!gl.OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, W, H)) {
      gl.OSMesaDestroyContext(ctx);
      return {{}, "OSMesa: cannot make the context current"};
    }
    draw(gl, s, W, H, static_cast<double>(W) / s.width_pt);
    gl.glFinish();
    gl.OSMesaDestroyContext(ctx);

    Render3DResult result;
    result.image.width = width_px, result.image.height = height_px;
    result.image.pixels.resize(static_cast<std::size_t>(width_px) * height_px * 4);
    // OSMesa's row 0 is the bottom row; flip while box-filtering.
    for (int y = 0; y < height_px; ++y)
      for (int x = 0; x < width_px; ++x)
        for (int c = 0; c < 4; ++c) {
          unsigned sum = 0;
          for (int j = 0; j < supersample; ++j)
            for (int i = 0; i < supersample; ++i) {
              int sy = H - 1 - (y * supersample + j), sx = x * supersample + i;
              sum += buffer[(static_cast<std::size_t>(sy) * W + sx) * 4 + c];
            }
          result.image.pixels[(static_cast<std::size_t>(y) * width_px + x) * 4 + c] =
              static_cast<std::uint8_t>((sum + supersample * supersample / 2) / (supersample * supersample));
        }
    return result;
  }

 private:
  static void draw(const GlApi& gl, const Scene3D& s, int W, int H, double px_per_pt) {
    gl.glViewport(0, 0, W, H);
    gl.glClearColor(static_cast<GLclampf>(s.background.r), static_cast<GLclampf>(s.background.g),
                    static_cast<GLclampf>(s.background.b), 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glMatrixMode(GL_PROJECTION);
    Eigen::Matrix4d proj = projection_matrix(s.camera, static_cast<double>(W) / H);
    gl.glLoadMatrixd(proj.data());  // Eigen is column-major, as GL expects
    gl.glMatrixMode(GL_MODELVIEW);
    Eigen::Matrix4d view = view_matrix(s.camera);
    gl.glLoadMatrixd(view.data());
    gl.glDisable(GL_LIGHTING);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LEQUAL);
    gl.glEnable(GL_BLEND);
    gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.glShadeModel(GL_SMOOTH);

    // Surfaces pushed back a little so that lines lying on them win the depth test.
    gl.glEnable(GL_POLYGON_OFFSET_FILL);
    gl.glPolygonOffset(1.0f, 2.0f);
    for (const auto& m : s.meshes) {
      auto colours = shade(s, m);
      gl.glBegin(GL_TRIANGLES);
      for (const auto& t : m.triangles)
        for (unsigned i : t) {
          const Colour& c = colours[i];
          gl.glColor4d(c.r, c.g, c.b, c.a);
          gl.glVertex3d(m.vertices[i].x, m.vertices[i].y, m.vertices[i].z);
        }
      gl.glEnd();
    }
    gl.glDisable(GL_POLYGON_OFFSET_FILL);

    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) gl.glDisable(GL_DEPTH_TEST);
      for (const auto& l : s.lines) {
        if (l.on_top != (pass == 1) || l.points.size() < 2) continue;
        gl.glLineWidth(static_cast<GLfloat>(std::max(1.0, l.width_pt * px_per_pt)));
        gl.glColor4d(l.colour.r, l.colour.g, l.colour.b, l.colour.a);
        gl.glBegin(GL_LINE_STRIP);
        for (const auto& p : l.points) gl.glVertex3d(p.x, p.y, p.z);
        gl.glEnd();
      }
    }
  }
};

}  // namespace

std::unique_ptr<Renderer3D> make_osmesa_renderer() { return std::make_unique<OsmesaRenderer>(); }

}  // namespace whirl
