#include "render/image_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

// libstb (Debian libstb-dev) already compiles stb_image_write's implementation: declarations only here.
#include <stb_image_write.h>

namespace seedwood::editor {

bool writePng(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba, std::string* error) {
  if (w <= 0 || h <= 0 || rgba.size() != static_cast<size_t>(w) * static_cast<size_t>(h) * 4) {
    if (error) {
      *error = "writePng " + path + ": " + std::to_string(rgba.size()) + " bytes is not a " + std::to_string(w) +
               "x" + std::to_string(h) + " RGBA image";
    }
    return false;
  }
  const std::string temporary = path + ".tmp";
  if (stbi_write_png(temporary.c_str(), w, h, 4, rgba.data(), w * 4) == 0) {
    if (error) *error = "writePng: cannot write " + temporary;
    std::remove(temporary.c_str());
    return false;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    if (error) *error = "writePng: cannot rename " + temporary + " to " + path + ": " + std::strerror(errno);
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

}  // namespace seedwood::editor
