#pragma once
/// The 3D viewport's render target: a multisampled framebuffer the Renderer draws into, resolved into a
/// texture that the Viewport window shows with ImGui::Image. Needs a current GL 3.3 context. Not copyable.
#include <imgui.h>

#include "render/gl.h"

namespace seedwood::editor {

/// Allocates `texture` as a width x height RGBA8 texture, linear filtering, clamped: the resolved picture of
/// a ViewportTarget and the copies kept of it (app/thumbnail_renderer.h). Leaves no texture bound.
void allocateColorTexture(GLuint texture, int width, int height);

/// An offscreen colour + depth target of a given size, with a resolved RGBA8 texture: the viewport draws
/// into one, the thumbnails (app/thumbnail_renderer.h) into another and keep copies of its picture.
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
  /// Copies the resolved picture (after end()) into `texture`, allocated by allocateColorTexture at this
  /// target's size. Keeps the bound framebuffers.
  void copyTo(GLuint texture);
  /// Adds the resolved picture to `list` over [min, max], drawn opaque: blending is off for it (the picture
  /// covers what is under it; on a software renderer a blended full-viewport quad costs a read per pixel).
  void addImage(ImDrawList& list, ImVec2 min, ImVec2 max) const;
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
  GLuint copyFbo_ = 0;  ///< reads the resolved texture for copyTo
  int width_ = 0, height_ = 0, samples_ = 0;
};

}  // namespace seedwood::editor
