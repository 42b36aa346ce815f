// The renderer that draws nothing: for tests and for machines without OSMesa.
#include "render/renderer3d.hpp"

namespace whirl {
namespace {

class NullRenderer final : public Renderer3D {
 public:
  std::string name() const override { return "null"; }
  Render3DResult render(const Scene3D&, int, int) override { return {{}, "3D rendering unavailable (null renderer)"}; }
};

}  // namespace

std::unique_ptr<Renderer3D> make_null_renderer() { return std::make_unique<NullRenderer>(); }

}  // namespace whirl
