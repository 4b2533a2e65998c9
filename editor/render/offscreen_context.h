#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/gl.h"

namespace seedwood::editor {

/// A headless GL 3.3 core context (OSMesa, software) with a width x height render target: a multisampled
/// framebuffer (4x unless asked otherwise) when the driver has one (resolved on read), else OSMesa's own
/// buffer. Not copyable.
class OffscreenContext {
 public:
  OffscreenContext() = default;
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;
  ~OffscreenContext();  ///< destroy()

  /// Creates the context, makes it current, loads glad through OSMesaGetProcAddress and binds the render
  /// target. `samples` ≤ 1: OSMesa's own single-sampled buffer (the editor's UI host: ImGui anti-aliases its
  /// own edges, and a 4x UI target cost 120 ms a frame at 1600x900 on llvmpipe). Returns false with `*error`
  /// set on failure (then nothing is left allocated).
  [[nodiscard]] bool create(int width, int height, std::string* error, int samples = 4);
  /// Frees the framebuffer and the context. Safe to call twice.
  void destroy();
  /// Binds the render target as the draw framebuffer (create() already did; call again after binding others).
  void bindFramebuffer() const;
  /// The image drawn so far, RGBA8, rows top-down (flipped from GL's bottom-up). Empty if not created.
  [[nodiscard]] std::vector<uint8_t> readRgba() const;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] int samples() const { return samples_; }  ///< MSAA samples of the render target, 1 = none

 private:
  void* context_ = nullptr;        ///< OSMesaContext, kept opaque so this header does not pull in osmesa.h
  std::vector<uint8_t> osmesaBuffer_;
  GLuint fbo_ = 0, colorRb_ = 0, depthRb_ = 0;  ///< multisampled target; 0 when rendering to OSMesa's buffer
  int width_ = 0, height_ = 0, samples_ = 1;
};

}  // namespace seedwood::editor
