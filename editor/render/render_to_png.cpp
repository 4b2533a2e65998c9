#include "render/render_to_png.h"

#include "render/image_io.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"

namespace seedwood::editor {

bool renderToPng(const core::Mesh& mesh, const core::Camera& cam, const RenderSettings& settings, int width,
                 int height, const std::string& path, std::string* error) {
  OffscreenContext context;
  if (!context.create(width, height, error)) return false;
  bool ok = false;
  {
    Renderer renderer;  // destroyed while the context is still current
    if (renderer.init(error)) {
      renderer.draw(mesh, cam, width, height, settings);
      ok = writePng(path, width, height, context.readRgba(), error);
    }
  }
  return ok;
}

}  // namespace seedwood::editor
