// The GPU path of a Forest (docs/gpu-path.md): rest meshes with a hysteresis on their LOD, palettes per frame.
#include "forest/gpu_forest.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "animation/animate_tree.h"
#include "lod/leaf_thinning.h"
#include "lod/select_lod.h"
#include "parallel/job_system.h"

namespace seedwood::core {
namespace {

/// Depths that are physical or blending (docs/model.md §2.6: never pruned), one bit per depth.
uint32_t pinnedDepths(const TreeAnimation& a) {
  uint32_t pins = 0;
  for (int d = 0; d < kDepthCount; ++d) {
    const BranchMode m = depthMode(a, d);
    if (m == BranchMode::Physical || m == BranchMode::Blending) pins |= 1u << d;
  }
  return pins;
}

/// The tree's projected scale: G κ scale / distance to its bounds' centre (px per metre there).
float projectedScale(const Forest& forest, TreeId t, const LodView& view, float factor) {
  const BoundingSphere b = forest.bounds(t);
  return factor * view.kappa * forest.scale(t) / std::max(glm::length(b.center - view.eye), 1e-3f);
}

/// Whether a new selection draws what the rest mesh holds, up to `tolerance` in each branch's scale.
bool sameDrawing(const Skeleton& s, const RestMesh& rest, std::span<const BranchLod> lod, float tolerance) {
  if (rest.lod.size() != lod.size()) return false;
  for (size_t i = 0; i < lod.size(); ++i) {
    const BranchLod& a = rest.lod[i];
    const BranchLod& b = lod[i];
    if ((a.scale > 0.0f) != (b.scale > 0.0f) || std::fabs(a.scale - b.scale) > tolerance) return false;
    if (b.scale > 0.0f && (a.radial != b.radial || a.rings != b.rings)) return false;
    if (lodLeavesDrawn(s, rest.lod, i) != lodLeavesDrawn(s, lod, i)) return false;
    if (std::fabs(a.leafDensity - b.leafDensity) > tolerance * std::max(a.leafDensity, b.leafDensity)) return false;
  }
  return true;
}

}  // namespace

template <class Job>
void GpuForest::forEach(std::span<const uint32_t> trees, Job&& job) {
  parallelFor(jobs_, trees.size(), [&](size_t k, unsigned thread) { job(trees[k], thread); });
}

size_t GpuForest::restMeshBytes() const {
  size_t bytes = 0;
  for (const Tree& t : trees_) bytes += t.rest.capacityBytes();
  return bytes;
}

void GpuForest::listDrawn(const Forest& forest, const LodView& view, float factor) {
  drawn_.clear();
  for (uint32_t i = 0; i < forest.treeCount(); ++i) {
    const TreeId t{i};
    if (!forest.treeAnimated(t) || forest.skeleton(t).branches.empty()) continue;
    const BoundingSphere b = forest.bounds(t);
    if (!sphereVisible(view, b.center, b.radius)) continue;
    // A tree whose trunk LOD drops is not drawn (exactly what selectLod gives), unless it has pinned depths.
    if (pinnedDepths(forest.animation(t)) == 0 &&
        trunkDropped(forest.skeleton(t), forest.frames(t), forest.scale(t), view, factor, forest.settings().lod)) {
      continue;
    }
    drawn_.push_back(i);
  }
}

void GpuForest::select(const Forest& forest, size_t i, const LodView& view, float factor, Scratch& scratch) const {
  const TreeId t{static_cast<uint32_t>(i)};
  const Skeleton& s = forest.skeleton(t);
  const uint32_t pins = pinnedDepths(forest.animation(t));
  scratch.mustKeep.resize(pins != 0 ? s.branches.size() : 0);
  for (size_t b = 0; b < scratch.mustKeep.size(); ++b) scratch.mustKeep[b] = (pins >> s.branches[b].depth) & 1u;
  selectLod(s, forest.frames(t), forest.scale(t), view, factor, forest.settings().lod, scratch.mustKeep, scratch.lod,
            scratch.drawn);
}

size_t GpuForest::countAt(const Forest& forest, const LodView& view, float factor) {
  listDrawn(forest, view, factor);
  counted_.assign(forest.treeCount(), 0);
  forEach(drawn_, [&](size_t i, unsigned thread) {
    Scratch& scratch = scratch_[thread];
    select(forest, i, view, factor, scratch);
    const MeshCounts c = meshCounts(forest.skeleton(TreeId{static_cast<uint32_t>(i)}), scratch.lod, scratch.drawn);
    counted_[i] = (c.barkIndices + c.leafIndices) / 3;
  });
  size_t total = 0;
  for (const uint32_t i : drawn_) total += counted_[i];
  return total;
}

size_t GpuForest::run(const Forest& forest, const LodView& view, float factor, LodBudget* budget) {
  const size_t n = forest.treeCount();
  if (trees_.size() != n) {
    trees_.clear();  // a new forest: nothing of the old one is kept
    trees_.resize(n);
  }
  scratch_.resize(jobs_ != nullptr ? jobs_->threadCount() : 1);
  if (budget != nullptr) {
    if (!budgetStarted_) {
      // The first frame holds the budget: G is solved on this frame's exact counts before any rest mesh is
      // built (secant steps in log G and log C, as LodBudget's adaptive γ), up to eight counts.
      double g = budget->factor, lastG = 0, lastC = 0;
      for (int pass = 0; pass < 8; ++pass) {
        const size_t count = countAt(forest, view, static_cast<float>(g));
        const double c = static_cast<double>(std::max<size_t>(count, 1));
        const double ratio = static_cast<double>(budget->targetTriangles) / c;
        budget->factor = static_cast<float>(g);
        budget->lastFactor = budget->factor;
        budget->lastTriangles = count;
        if (std::fabs(1.0 / ratio - 1.0) <= 0.03) break;
        double slope = 1.0;
        if (lastG > 0.0 && std::fabs(std::log(g / lastG)) > 1e-3) {
          slope = std::clamp(std::log(c / lastC) / std::log(g / lastG), 0.25, 2.5);
          budget->slope = static_cast<float>(slope);
        }
        lastG = g, lastC = c;
        g = std::clamp(g * std::pow(ratio, 1.0 / slope), static_cast<double>(budget->minFactor),
                       static_cast<double>(budget->maxFactor));
        if (g == lastG) break;
      }
      budgetStarted_ = true;
    } else {
      budget->update(lastTriangles_);
    }
    factor = budget->factor;
  }
  listDrawn(forest, view, factor);

  // Which rest meshes are stale: never built, a new skeleton, more bones needed than built, other pinned
  // depths, or the projected scale moved past the hysteresis.
  const float h = std::max(settings_.hysteresis, 1.0f);
  stale_.clear();
  for (const uint32_t i : drawn_) {
    const TreeId t{i};
    Tree& tree = trees_[i];
    const Skeleton& s = forest.skeleton(t);
    const float key = projectedScale(forest, t, view, factor);
    const uint32_t bones = boneCountFor(s, forest.animation(t).restFrom);
    const bool fresh = tree.builtKey > 0.0f && tree.rest.restFrames.size() == s.branches.size() &&
                       tree.rest.boneOf.size() == s.branches.size() && bones <= tree.rest.boneCount &&
                       pinnedDepths(forest.animation(t)) == tree.builtPins && key <= tree.builtKey * h &&
                       key * h >= tree.builtKey && tree.rest.scale == forest.scale(t);
    if (!fresh) stale_.push_back(i);
  }
  forEach(stale_, [&](size_t i, unsigned thread) {
    const TreeId t{static_cast<uint32_t>(i)};
    Tree& tree = trees_[i];
    Scratch& scratch = scratch_[thread];
    select(forest, i, view, factor, scratch);
    const Skeleton& s = forest.skeleton(t);
    const uint32_t bones = boneCountFor(s, forest.animation(t).restFrom);
    const uint32_t pins = pinnedDepths(forest.animation(t));
    tree.stale = 1;
    if (tree.builtKey > 0.0f && tree.rest.restFrames.size() == s.branches.size() && bones <= tree.rest.boneCount &&
        pins == tree.builtPins && tree.rest.scale == forest.scale(t) &&
        sameDrawing(s, tree.rest, scratch.lod, settings_.scaleTolerance)) {
      tree.builtKey = projectedScale(forest, t, view, factor);  // the same drawing: keep the rest mesh
      tree.stale = 0;
      return;
    }
    buildRestMesh(s, forest.scale(t), scratch.lod, scratch.drawn, forest.leafCache(t),
                  boneCountFor(s, forest.animation(t).restFrom), tree.rest);
    tree.builtKey = projectedScale(forest, t, view, factor);
    tree.builtPins = pinnedDepths(forest.animation(t));
    ++tree.version;
  });
  rebuiltList_.clear();
  for (const uint32_t i : stale_) {
    if (trees_[i].stale != 0) rebuiltList_.push_back(i);
  }
  rebuiltVertices_ = rebuiltIndices_ = 0;
  for (const uint32_t i : rebuiltList_) {
    rebuiltVertices_ += trees_[i].rest.mesh.vertexCount();
    rebuiltIndices_ += trees_[i].rest.mesh.bark.indices.size() + trees_[i].rest.mesh.leaves.indices.size();
  }

  // Palettes, one after the other in tree order.
  size_t entries = 0, triangles = 0;
  for (const uint32_t i : drawn_) {
    trees_[i].paletteAt = static_cast<uint32_t>(entries);
    entries += trees_[i].rest.boneCount;
    triangles += trees_[i].rest.triangleCount();
  }
  if (entries > palette_.capacity()) palette_.reserve(entries + entries / 4);
  palette_.resize(entries);
  forEach(drawn_, [&](size_t i, unsigned) {
    const TreeId t{static_cast<uint32_t>(i)};
    const Tree& tree = trees_[i];
    writeBranchPalette(forest.skeleton(t), tree.rest, forest.frames(t),
                       std::span<PaletteEntry>(palette_).subspan(tree.paletteAt, tree.rest.boneCount));
  });
  lastTriangles_ = triangles;
  return triangles;
}

size_t GpuForest::prepare(const Forest& forest, const LodView& view, LodBudget& budget) {
  return run(forest, view, budget.factor, &budget);
}

size_t GpuForest::prepare(const Forest& forest, const LodView& view, float globalFactor) {
  return run(forest, view, globalFactor, nullptr);
}

}  // namespace seedwood::core
