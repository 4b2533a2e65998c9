#pragma once
#include <cstdint>
#include <vector>

#include "render/gl.h"

namespace seedwood::editor {

/// Reads the colour of `framebuffer` (0 = the default one: its back buffer if double-buffered) as RGBA8, rows
/// top-down, width x height from the lower-left corner. Multisampled sources are resolved through a temporary
/// single-sample framebuffer. Needs a current context; restores the framebuffer bindings. Empty on GL failure.
[[nodiscard]] std::vector<uint8_t> readFramebufferRgba(GLuint framebuffer, int width, int height);

}  // namespace seedwood::editor
