#pragma once
/// Whole-file text I/O for core/io: bounded reads (the size is checked before anything is
/// allocated) and atomic saves (a crash leaves either the old file or the new one, never half).
#include <cstdint>
#include <string>
#include <string_view>

#include "io/load_result.h"

namespace seedwood::core {

/// Reads the regular file `path` whole, refusing it (without reading) when it is larger than
/// `maxBytes`. Errors name `path` with an empty pointer. Never throws.
[[nodiscard]] Expected<std::string> readTextFile(const std::string& path, std::uintmax_t maxBytes);

/// Writes `text` to `path` atomically: a temporary file in the same directory, fsync, rename over
/// `path`, fsync of the directory. Returns false and sets *error (if not null) on failure, leaving
/// any previous `path` untouched. Never throws.
[[nodiscard]] bool saveTextFileAtomic(const std::string& path, std::string_view text, std::string* error);

}  // namespace seedwood::core
