#pragma once
#include <cstdint>

#include <glm/vec3.hpp>

namespace seedwood::editor {

/// One end of a debug line segment (wind disks, selection): world position (m, z up) and RGBA8 colour
/// (linear RGB, R in the low byte, as core::packColor). Consecutive pairs form GL_LINES segments.
struct LineVertex {
  glm::vec3 position{0.0f};
  uint32_t color = 0xffffffffu;
};
static_assert(sizeof(LineVertex) == 16);

}  // namespace seedwood::editor
