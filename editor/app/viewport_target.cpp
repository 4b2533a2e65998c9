#include "app/viewport_target.h"

#include "render/multisample_storage.h"

#include <algorithm>
#include <cstdint>

namespace seedwood::editor {

void allocateColorTexture(GLuint texture, int width, int height) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

ViewportTarget::~ViewportTarget() { shutdown(); }

void ViewportTarget::begin(int width, int height, int samples) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  previousFbo_ = static_cast<GLuint>(previous);
  if (texture_ == 0) {
    glGenTextures(1, &texture_);
    glGenFramebuffers(1, &resolveFbo_);
    glGenFramebuffers(1, &msFbo_);
    glGenRenderbuffers(1, &msColor_);
    glGenRenderbuffers(1, &msDepth_);
  }
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  samples = std::clamp(samples, 0, static_cast<int>(maxSamples));
  if (samples != samples_ && width == width_ && height == height_) {
    samples_ = samples;
    attachMultisampleStorage(msFbo_, msColor_, msDepth_, samples_, width, height);
  }
  samples_ = samples;
  if (width != width_ || height != height_) {
    width_ = width;
    height_ = height;
    allocateColorTexture(texture_, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);

    attachMultisampleStorage(msFbo_, msColor_, msDepth_, samples_, width, height);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, msFbo_);
}

void ViewportTarget::end() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, previousFbo_);
}

void ViewportTarget::copyTo(GLuint texture) {
  GLint previousRead = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
  if (copyFbo_ == 0) glGenFramebuffers(1, &copyFbo_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, copyFbo_);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width_, height_);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
}

void ViewportTarget::shutdown() {
  if (copyFbo_ != 0) glDeleteFramebuffers(1, &copyFbo_);
  copyFbo_ = 0;
  if (texture_ == 0) return;
  glDeleteFramebuffers(1, &msFbo_);
  glDeleteFramebuffers(1, &resolveFbo_);
  glDeleteRenderbuffers(1, &msColor_);
  glDeleteRenderbuffers(1, &msDepth_);
  glDeleteTextures(1, &texture_);
  msFbo_ = resolveFbo_ = msColor_ = msDepth_ = texture_ = 0;
  width_ = height_ = 0;
}

void ViewportTarget::addImage(ImDrawList& list, ImVec2 min, ImVec2 max) const {
  if (texture_ == 0) return;
  // ImGui's OpenGL 3 backend runs user callbacks in order between its draw commands.
  list.AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
  list.AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), min, max, ImVec2(0, 1), ImVec2(1, 0));
  list.AddCallback([](const ImDrawList*, const ImDrawCmd*) { glEnable(GL_BLEND); }, nullptr);
}

}  // namespace seedwood::editor
