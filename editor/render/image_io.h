#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace seedwood::editor {

/// Writes a w x h RGBA8 image (rows top-down) as PNG. Atomic: writes `path`.tmp then renames it over `path`,
/// so readers never see a half-written file. Returns false with `*error` set on failure.
[[nodiscard]] bool writePng(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba,
                            std::string* error);

}  // namespace seedwood::editor
