#pragma once
/// The 3D viewport's render target: a multisampled framebuffer the Renderer draws into, resolved into a
/// texture that the Viewport window shows with ImGui::Image. Needs a current GL 3.3 context. Not copyable.
#include "render/gl.h"

namespace seedwood::editor {

/// An offscreen colour + depth target of a given size, with a resolved RGBA8 texture.
class ViewportTarget {
 public:
  ViewportTarget() = default;
  ViewportTarget(const ViewportTarget&) = delete;
  ViewportTarget& operator=(const ViewportTarget&) = delete;
  ~ViewportTarget();  ///< shutdown(); the context must still be current if anything was created

  /// (Re)allocates storage for width x height pixels (> 0) when the size changed; the texture id is kept,
  /// so ImGui draw lists recorded this frame stay valid. Binds the multisampled framebuffer for drawing.
  void begin(int width, int height, int samples = 4);
  /// Resolves what was drawn into the texture and binds again the framebuffer bound before begin().
  void end();
  /// The resolved colour texture (0 before the first begin()).
  [[nodiscard]] GLuint texture() const { return texture_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// Frees every GL object. Safe to call twice.
  void shutdown();

 private:
  GLuint msFbo_ = 0, msColor_ = 0, msDepth_ = 0;
  GLuint resolveFbo_ = 0, texture_ = 0;
  GLuint previousFbo_ = 0;
  int width_ = 0, height_ = 0, samples_ = 0;
};

}  // namespace seedwood::editor
