#pragma once
#include "render/gl.h"

namespace seedwood::editor {

/// (Re)allocates a multisampled RGBA8 colour and depth-stencil renderbuffer pair at width x height and
/// attaches them to `fbo`, which is left bound. Shared by the offscreen context and the editor viewport.
inline void attachMultisampleStorage(GLuint fbo, GLuint color, GLuint depth, int samples, int width, int height) {
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
}

}  // namespace seedwood::editor
