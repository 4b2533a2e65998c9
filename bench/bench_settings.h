#pragma once
/// What every `seedwood bench` suite runs with (its flags), and the header every report starts with.
#include <cstddef>
#include <functional>
#include <string>

#include "bench/walk_report.h"

namespace seedwood::bench {

/// The settings of a bench run. `walk` is the with-LOD walk every suite starts from (budget, the forest's
/// memory bound, the GPU path's settings); the suites derive their other walks from it.
struct BenchSettings {
  std::string forestName;   ///< the forest's file, as reported
  int frames = 240;         ///< frames of the walk
  unsigned threads = 1;     ///< threads of the walks on N threads (≥ 1)
  WalkOptions walk;
  size_t maxTrees = 16384;  ///< the memory suite: only the walks of at most this many trees
  size_t onlyTrees = 0;     ///< the memory suite: only the walk of this many trees (0: every count)
  /// Called before each walk (or group of walks) with what it runs, e.g. "256-tree walk with LOD"; may be empty.
  std::function<void(const std::string&)> progress;
};

/// The forest, the walk's length, threads, budget and memory settings (the keys every report starts with).
[[nodiscard]] Json reportHeader(const BenchSettings& settings);

}  // namespace seedwood::bench
