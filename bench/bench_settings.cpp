#include "bench/bench_settings.h"

namespace seedwood::bench {

Json reportHeader(const BenchSettings& s) {
  const core::ForestMemorySettings& m = s.walk.memory;
  Json j;
  j["forest"] = s.forestName;
  j["frames"] = s.frames;
  j["threads"] = s.threads;
  j["budget"] = s.walk.budget;
  j["memorySettings"] = {{"boundByView", m.boundByView}, {"idleBytes", m.idleBytes}, {"leafCacheBytes", m.leafCacheBytes},
                         {"aheadMargin", m.aheadMargin}, {"buildsAhead", m.buildsAhead},
                         {"aheadBranches", m.aheadBranches}};
  return j;
}

}  // namespace seedwood::bench
