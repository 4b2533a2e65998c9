#include "bench/forest_physics_cost.h"

#include <chrono>
#include <vector>

#include <seedwood/forest/forest.h>
#include <seedwood/lod/lod_view.h>

// Internal: the depth count (every depth physical) and the physical records (one per physical branch).
#include "animation/animation_lod.h"
#include "animation/physical_store.h"

#include "bench/median.h"

namespace seedwood::bench {

ForestPhysicsCost forestPhysicsCost(const core::ForestDesc& desc) {
  using Clock = std::chrono::steady_clock;
  ForestPhysicsCost out;
  core::ForestDesc sub = desc;
  sub.trees.clear();
  {
    core::Forest probe(desc);
    for (uint32_t t = 0; t < probe.treeCount() && out.branches < 10000; ++t) {
      out.branches += probe.skeleton(core::TreeId{t}).branches.size();
      sub.trees.push_back(desc.trees[t]);
    }
  }
  core::ForestSettings settings;
  settings.physicalDepth = core::kDepthCount;
  core::Forest forest(sub, settings);
  const double h = forest.settings().params.physicsStep;
  const core::LodView view = core::unculledView(desc.camera);
  std::vector<double> ns;
  for (int k = 0; k < 60; ++k) {
    const auto t0 = Clock::now();
    forest.update((k + 1) * h, h, view);
    const double elapsedNs = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    if (k > 0 && forest.physicsSteps() > 0) {
      ns.push_back(elapsedNs / (static_cast<double>(forest.physicalStore().size()) *
                                static_cast<double>(forest.physicsSteps()) / static_cast<double>(forest.treeCount())));
    }
  }
  out.forestNsPerBranch = median(ns);
  return out;
}

}  // namespace seedwood::bench
