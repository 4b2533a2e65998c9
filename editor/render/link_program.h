#pragma once
#include <span>
#include <string>

#include "render/gl.h"

namespace seedwood::editor {

/// Compiles a vertex and a fragment shader, each the concatenation of its source chunks, and links them.
/// Needs a current context with glad loaded. Returns the program, or 0 with `*error` naming `label` and the
/// compiler/linker log.
[[nodiscard]] GLuint linkProgram(const char* label, std::span<const char* const> vertexChunks,
                                 std::span<const char* const> fragmentChunks, std::string* error);

}  // namespace seedwood::editor
