#include "render/offscreen_context.h"

#include "render/multisample_storage.h"

// After glad (gl.h): osmesa.h's own include of GL/gl.h is then skipped, and glad's GLAPI macros are used.
#include <GL/osmesa.h>

#include "render/read_framebuffer.h"

namespace seedwood::editor {
namespace {


OSMesaContext osmesa(void* context) { return static_cast<OSMesaContext>(context); }

}  // namespace

OffscreenContext::~OffscreenContext() { destroy(); }

bool OffscreenContext::create(int width, int height, std::string* error, int wantedSamples) {
  destroy();
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    if (error) *error = "OffscreenContext: invalid size " + std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    if (error) *error = "OffscreenContext: OSMesaCreateContextAttribs failed (no GL 3.3 core profile in OSMesa?)";
    return false;
  }
  context_ = context;
  osmesaBuffer_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(context, osmesaBuffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    if (error) *error = "OffscreenContext: OSMesaMakeCurrent failed";
    destroy();
    return false;
  }
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)) == 0 || !GLAD_GL_VERSION_3_3) {
    if (error) *error = "OffscreenContext: could not load OpenGL 3.3 functions through OSMesaGetProcAddress";
    destroy();
    return false;
  }
  width_ = width;
  height_ = height;

  // Multisampled target for anti-aliased images; fall back to OSMesa's single-sampled buffer.
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  const int samples = wantedSamples > 1 && maxSamples >= wantedSamples ? wantedSamples : 0;
  if (samples > 1) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &colorRb_);
    glGenRenderbuffers(1, &depthRb_);
    attachMultisampleStorage(fbo_, colorRb_, depthRb_, samples, width, height);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
      samples_ = samples;
    } else {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(1, &colorRb_);
      glDeleteRenderbuffers(1, &depthRb_);
      fbo_ = colorRb_ = depthRb_ = 0;
    }
  }
  bindFramebuffer();
  glViewport(0, 0, width, height);
  return true;
}

void OffscreenContext::destroy() {
  if (context_ == nullptr) return;
  if (OSMesaGetCurrentContext() == osmesa(context_)) {
    if (fbo_ != 0) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(1, &colorRb_);
      glDeleteRenderbuffers(1, &depthRb_);
    }
  }
  fbo_ = colorRb_ = depthRb_ = 0;
  OSMesaDestroyContext(osmesa(context_));
  context_ = nullptr;
  osmesaBuffer_.clear();
  osmesaBuffer_.shrink_to_fit();
  width_ = height_ = 0;
  samples_ = 1;
}

void OffscreenContext::bindFramebuffer() const {
  if (context_ != nullptr) glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

std::vector<uint8_t> OffscreenContext::readRgba() const {
  if (context_ == nullptr) return {};
  glFinish();
  return readFramebufferRgba(fbo_, width_, height_);
}

}  // namespace seedwood::editor
