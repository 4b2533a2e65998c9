#pragma once
/// Seedwood's version. Semantic versioning (docs/runtime.md): before 1.0 a minor release may change the
/// API, a patch release does not; the CMake package accepts the same major.minor only.
#define SEEDWOOD_VERSION_MAJOR 0
#define SEEDWOOD_VERSION_MINOR 1
#define SEEDWOOD_VERSION_PATCH 0
#define SEEDWOOD_VERSION_STRING "0.1.0"

namespace seedwood {

/// A release number.
struct Version {
  int major = 0, minor = 0, patch = 0;
  bool operator==(const Version&) const = default;
};

/// The version of the library linked in (the macros above give the headers' one). Pure.
[[nodiscard]] Version version();

}  // namespace seedwood
