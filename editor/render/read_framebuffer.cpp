#include "render/read_framebuffer.h"

#include <cstring>

namespace seedwood::editor {

std::vector<uint8_t> readFramebufferRgba(GLuint framebuffer, int width, int height) {
  if (width <= 0 || height <= 0) return {};
  while (glGetError() != GL_NO_ERROR) {
  }  // errors from earlier calls must not fail this read
  GLint previousRead = 0, previousDraw = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);

  // OSMesa's default framebuffer has only a front buffer, a window's has a back one (framebuffer state).
  GLboolean doubleBuffered = GL_FALSE;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glGetBooleanv(GL_DOUBLEBUFFER, &doubleBuffered);

  // Resolve (or copy) into a plain RGBA8 framebuffer: glReadPixels refuses multisampled sources.
  GLuint resolveFbo = 0, resolveColor = 0;
  glGenFramebuffers(1, &resolveFbo);
  glGenRenderbuffers(1, &resolveColor);
  glBindRenderbuffer(GL_RENDERBUFFER, resolveColor);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
  glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor);
  std::vector<uint8_t> rgba;
  if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glReadBuffer(framebuffer != 0 ? GL_COLOR_ATTACHMENT0 : (doubleBuffered ? GL_BACK : GL_FRONT));
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    rgba.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    if (glGetError() != GL_NO_ERROR) rgba.clear();
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw));
  glDeleteFramebuffers(1, &resolveFbo);
  glDeleteRenderbuffers(1, &resolveColor);

  // GL rows go bottom-up; images go top-down.
  const size_t rowBytes = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> row(rowBytes);
  for (int y = 0; y < height / 2 && !rgba.empty(); ++y) {
    uint8_t* top = rgba.data() + static_cast<size_t>(y) * rowBytes;
    uint8_t* bottom = rgba.data() + static_cast<size_t>(height - 1 - y) * rowBytes;
    std::memcpy(row.data(), top, rowBytes);
    std::memcpy(top, bottom, rowBytes);
    std::memcpy(bottom, row.data(), rowBytes);
  }
  return rgba;
}

}  // namespace seedwood::editor
