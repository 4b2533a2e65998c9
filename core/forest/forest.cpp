// The runtime forest: per-tree skeleton cache (the paper regenerates from seeds every frame, an option
// here; by default we regenerate only when the desc changes), the hybrid animation of MODEL.md §4-6 per
// tree, grabbing (§6.5), per-tree frustum culling and geometric LOD (§2.6-2.7) and meshing.
// Parallel by tree: each tree writes its own pose, frames, records, LOD and mesh by index; shared
// results (the record store, the concatenated mesh, the counters) are gathered afterwards in tree
// order, and each tree writes its own range of the one output mesh, so the output bits do not depend on
// the thread count.
#include "forest/forest.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "lod/lod_triangle_count.h"
#include "parallel/thread_pool.h"
#include "skeleton/centerline.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::core {

Forest::Forest(const ForestDesc& desc, const ForestSettings& settings) : settings_(settings) { setDesc(desc); }

void Forest::setDesc(const ForestDesc& desc) {
  const size_t old = trees_.size();
  desc_ = desc;
  trees_.resize(desc_.trees.size());
  for (size_t i = 0; i < trees_.size(); ++i) {
    const TreeInstance& inst = desc_.trees[i];
    const SpeciesParams species = inst.species < desc_.species.size() ? desc_.species[inst.species].params
                                                                      : SpeciesParams{};
    TreeRuntime& tree = trees_[i];
    if (i < old && tree.instance == inst && tree.species == species) continue;
    tree.instance = inst;
    tree.species = species;
    rebuildTree(i);
  }
  for (size_t i = trees_.size(); i < old; ++i) store_.eraseTree(static_cast<uint32_t>(i));
  if (grabbed_ && grabbed_->value >= trees_.size()) grabbed_.reset();
  reserveScratches();
}

void Forest::reserveScratches() {
  // Which thread animates which tree changes from frame to frame: size every thread's scratch for the
  // largest tree, so that no frame allocates because a thread met a larger tree than before.
  size_t branches = 0;
  for (const TreeRuntime& t : trees_) branches = std::max(branches, t.skeleton.branches.size());
  for (AnimationScratch& s : scratch_) reserveScratch(s, branches, desc_.winds.size());
}

void Forest::rebuildTree(size_t i) {
  TreeRuntime& tree = trees_[i];
  if (tree.instance.species < desc_.species.size()) {
    generateSkeleton(tree.species, tree.instance.seed, tree.skeleton);
  } else {
    tree.skeleton.clear();  // an invalid species index gives an empty tree
  }
  tree.root = instanceFrame(tree.instance.transform);
  tree.scale = tree.instance.transform.scale;
  buildCaches(tree);
  restMassCoeff_ = settings_.params.massCoeff;
  restLeafDrag_ = settings_.params.leafDrag;
  restPose(tree.skeleton, tree.pose);
  updateFrames(tree);
  tree.framesAtRest = true;
  tree.updated = true;
  tree.animation = TreeAnimation{};
  tree.store.clear();
  store_.eraseTree(static_cast<uint32_t>(i));
  if (grabbed_ && grabbed_->value == i) grabbed_.reset();
}

void Forest::buildCaches(TreeRuntime& tree) {
  buildProceduralRest(tree.skeleton, tree.root, tree.scale, settings_.params, tree.rest);
  cacheInsertions(tree.skeleton, tree.insertions);
  tree.leafReach = maxLeafReach(tree.skeleton);
  // Regenerating every frame, caching would pay for every leaf each frame, where the mesher computes only
  // the leaves LOD keeps: leave the cache empty then (writeMesh ignores it).
  if (settings_.regenerateEveryFrame) {
    tree.leaves.leaves.clear();
  } else {
    cacheLeaves(tree.skeleton, tree.leaves);
  }
}

void Forest::setThreadPool(ThreadPool* pool) {
  pool_ = pool;
  scratch_.resize(pool_ != nullptr ? pool_->threadCount() : 1);
  reserveScratches();
}

template <class Job>
void Forest::forEachTree(Job&& job) {
  if (pool_ == nullptr) {
    for (size_t i = 0; i < trees_.size(); ++i) job(i, 0u);
    return;
  }
  pool_->parallelFor(trees_.size(), job);
}

void Forest::updateFrames(TreeRuntime& tree) {
  forwardKinematics(tree.skeleton, tree.pose, tree.root, tree.scale, tree.insertions, tree.frames);
  tree.bounds = treeBounds(tree.skeleton, tree.frames, tree.scale, tree.leafReach);
}

void Forest::update(double time, double dt, const Camera& camera) {
  updateTrees(time, dt, cameraEye(camera), nullptr);
}

void Forest::update(double time, double dt, const LodView& view) { updateTrees(time, dt, view.eye, &view); }

void Forest::updateTrees(double time, double dt, glm::vec3 eye, const LodView* view) {
  if (settings_.params.massCoeff != restMassCoeff_ || settings_.params.leafDrag != restLeafDrag_) {
    // The procedural gains depend on m and the frontal area: rebuild them for the new constants.
    for (TreeRuntime& tree : trees_) {
      buildProceduralRest(tree.skeleton, tree.root, tree.scale, settings_.params, tree.rest);
    }
    restMassCoeff_ = settings_.params.massCoeff;
    restLeafDrag_ = settings_.params.leafDrag;
  }
  const WindField field{desc_.winds, &desc_.globalWind, desc_.animationMode};
  centers_.resize(desc_.winds.size());
  windCenters(field, time, centers_);
  forEachTree([&](size_t i, unsigned thread) { animateOne(i, thread, time, static_cast<float>(dt), eye, view, field); });
  evaluatedJoints_ = 0;
  physicsSteps_ = 0;
  animatedTrees_ = 0;
  for (const TreeRuntime& tree : trees_) {
    evaluatedJoints_ += tree.result.evaluatedJoints;
    physicsSteps_ += tree.result.physicsSteps;
    animatedTrees_ += tree.updated ? 1 : 0;
  }
  gatherStore();
  if (grabbed_ && trees_[grabbed_->value].animation.grab != GrabPhase::Held) grabbed_.reset();
  lastTime_ = time;
}

void Forest::animateOne(size_t i, unsigned thread, double time, float dt, glm::vec3 eye, const LodView* view,
                        const WindField& field) {
  TreeRuntime& tree = trees_[i];
  tree.result = TreeAnimationResult{};
  // Physics never pauses: a grabbed tree, or one with records, animates even out of view.
  const bool physical = tree.animation.grab != GrabPhase::None || tree.store.size() > 0;
  tree.updated = view == nullptr || physical || sphereVisible(*view, tree.bounds.center, tree.bounds.radius);
  // A tree too small to be drawn even at twice the last LOD factor is not visible either.
  if (tree.updated && view != nullptr && !physical && lodFactor_ > 0.0f) {
    tree.updated = !trunkDropped(tree.skeleton, tree.frames, tree.scale, *view, 2.0f * lodFactor_, settings_.lod);
  }
  if (!tree.updated) return;
  const bool regenerate = settings_.regenerateEveryFrame && tree.instance.species < desc_.species.size();
  if (regenerate) {
    generateSkeleton(tree.species, tree.instance.seed, tree.skeleton);
    buildCaches(tree);
  }
  TreeAnimationInput in;
  in.skeleton = &tree.skeleton;
  in.rest = &tree.rest;
  in.insertions = &tree.insertions;
  in.root = tree.root;
  in.scale = tree.scale;
  in.treeIndex = static_cast<uint32_t>(i);
  in.params = &settings_.params;
  in.field = &field;
  in.centers = centers_;
  in.time = time;
  in.dt = dt;
  in.eyeDistance = glm::length(eye - tree.root.origin);
  in.basePhysicalDepth = settings_.physicalDepth;
  in.snapLodOnStart = settings_.snapLodOnStart;
  in.animationLod = settings_.animationLod;
  tree.result = animateTree(in, tree.animation, tree.store, scratch_[thread], tree.pose);
  if (tree.result.atRest && tree.framesAtRest && !regenerate) return;  // still tree: frames already at rest
  updateFrames(tree);
  tree.framesAtRest = tree.result.atRest;
}

void Forest::gatherStore() {
  // Tree-major key order: appending the trees' sorted ranges in tree order keeps store_ sorted.
  store_.clear();
  for (const TreeRuntime& tree : trees_) {
    for (const PhysicalEntry& e : tree.store.entries()) store_.set(e.key, e.record);
  }
}

BranchMode Forest::branchMode(TreeId t, BranchIndex b) const {
  const TreeRuntime& tree = trees_[t.value];
  return depthMode(tree.animation, tree.skeleton.branches[b].depth);
}

float Forest::branchBlend(TreeId t, BranchIndex b) const {
  const TreeRuntime& tree = trees_[t.value];
  return depthBlend(tree.animation, tree.skeleton.branches[b].depth);
}

bool Forest::grab(TreeId t, BranchIndex b, glm::vec3 target) {
  if (t.value >= trees_.size() || b >= trees_[t.value].skeleton.branches.size()) return false;
  if (grabbed_ && *grabbed_ != t) release();
  TreeRuntime& tree = trees_[t.value];
  const Branch& br = tree.skeleton.branches[b];
  const BranchFrame& f = tree.frames[b];
  // Grab point: the point of the (straightened) axis nearest the target.
  const float along = glm::dot(target - f.origin, f.rotation[2]) / std::max(tree.scale, 1e-6f);
  Pull pull;
  pull.branch = b;
  pull.along = std::clamp(along, 0.0f, br.length);
  pull.target = target;
  tree.animation.pull = pull;
  tree.animation.grab = GrabPhase::Held;
  grabbed_ = t;
  return true;
}

bool Forest::pull(TreeId t, BranchIndex b, glm::vec3 force) {
  if (t.value >= trees_.size() || b >= trees_[t.value].skeleton.branches.size()) return false;
  if (grabbed_ && *grabbed_ != t) release();
  TreeRuntime& tree = trees_[t.value];
  Pull pull;
  pull.branch = b;
  pull.along = tree.skeleton.branches[b].length;
  pull.constantForce = true;
  pull.force = force;
  tree.animation.pull = pull;
  tree.animation.grab = GrabPhase::Held;
  grabbed_ = t;
  return true;
}

void Forest::moveGrab(glm::vec3 target) {
  if (!grabbed_) return;
  Pull& p = trees_[grabbed_->value].animation.pull;
  if (p.constantForce) {
    p.force = target;
  } else {
    p.target = target;
  }
}

void Forest::release() {
  if (!grabbed_) return;
  TreeAnimation& a = trees_[grabbed_->value].animation;
  a.grab = GrabPhase::Settling;
  a.releaseTime = lastTime_;
  grabbed_.reset();
}

ForestState Forest::saveState() const {
  ForestState s;
  s.trees.reserve(trees_.size());
  s.poses.reserve(trees_.size());
  for (const TreeRuntime& t : trees_) {
    s.trees.push_back(t.animation);
    s.poses.push_back(t.pose);
  }
  s.records = store_.entries();
  s.lastTime = lastTime_;
  return s;
}

void Forest::restoreState(const ForestState& state) {
  for (size_t i = 0; i < trees_.size() && i < state.trees.size(); ++i) {
    trees_[i].animation = state.trees[i];
    if (i < state.poses.size() && state.poses[i].theta.size() == trees_[i].skeleton.branches.size()) {
      trees_[i].pose = state.poses[i];
    } else {
      trees_[i].animation.poseAtRest = false;  // the next update rewrites the pose
    }
    updateFrames(trees_[i]);
    trees_[i].framesAtRest = false;
    trees_[i].updated = true;
  }
  store_.restore(state.records);
  for (TreeRuntime& tree : trees_) tree.store.clear();
  for (const PhysicalEntry& e : state.records) {
    if (e.key.tree < trees_.size()) trees_[e.key.tree].store.set(e.key, e.record);
  }
  lastTime_ = state.lastTime;
  grabbed_.reset();
  for (size_t i = 0; i < trees_.size(); ++i) {
    if (trees_[i].animation.grab == GrabPhase::Held) grabbed_ = TreeId{static_cast<uint32_t>(i)};
  }
}

void Forest::appendMesh(const MeshDetail& detail, Mesh& out) const {
  for (const TreeRuntime& t : trees_) buildMesh(t.skeleton, t.frames, t.scale, detail, t.leaves, out);
}

bool Forest::selectTree(size_t i, const LodView& view, float factor) {
  TreeRuntime& tree = trees_[i];
  tree.predictedTriangles = 0;
  tree.meshed = tree.updated && sphereVisible(view, tree.bounds.center, tree.bounds.radius);
  if (!tree.meshed) {
    tree.lod.clear();
    return false;
  }
  // Physical and blending depths are pinned (MODEL.md §2.6); selectLod pins their ancestors too.
  std::array<uint8_t, kDepthCount> keepDepth{};
  bool any = false;
  for (int d = 0; d < kDepthCount; ++d) {
    const BranchMode m = depthMode(tree.animation, d);
    keepDepth[d] = m == BranchMode::Physical || m == BranchMode::Blending ? 1 : 0;
    any = any || keepDepth[d] != 0;
  }
  const size_t n = tree.skeleton.branches.size();
  tree.mustKeep.resize(any ? n : 0);
  for (size_t b = 0; b < tree.mustKeep.size(); ++b) {
    const int d = tree.skeleton.branches[b].depth;
    tree.mustKeep[b] = d < kDepthCount ? keepDepth[d] : 0;
  }
  if (!any && trunkDropped(tree.skeleton, tree.frames, tree.scale, view, factor, settings_.lod)) {
    tree.meshed = false;  // exactly what selectLod would give (nothing), at the cost of one branch
    tree.lod.clear();
    return false;
  }
  selectLod(tree.skeleton, tree.frames, tree.scale, view, factor, settings_.lod, tree.mustKeep, tree.lod);
  return true;
}

void Forest::meshTrees(const LodView& view, const MeshDetail* detail, Mesh& out) {
  // With a detail: culling only, every visible tree at that detail. Without: the LOD already selected.
  // Pass 1 (parallel): what each tree will write. Then its place in `out`, in tree order. Pass 2
  // (parallel): every tree writes its own range, so the bytes are those of appending tree by tree.
  forEachTree([&](size_t i, unsigned) {
    TreeRuntime& t = trees_[i];
    if (detail != nullptr) {
      t.meshed = t.updated && sphereVisible(view, t.bounds.center, t.bounds.radius);
      t.lod.clear();
    }
    t.meshSize = !t.meshed              ? MeshCounts{}
                 : detail != nullptr ? meshCounts(t.skeleton, *detail)
                                     : meshCounts(t.skeleton, t.lod);
  });
  MeshCounts at{out.bark.vertices.size(), out.bark.indices.size(), out.leaves.vertices.size(),
                out.leaves.indices.size()};
  meshedTrees_ = 0;
  for (TreeRuntime& t : trees_) {
    t.meshAt = at;
    at.barkVertices += t.meshSize.barkVertices, at.barkIndices += t.meshSize.barkIndices;
    at.leafVertices += t.meshSize.leafVertices, at.leafIndices += t.meshSize.leafIndices;
    meshedTrees_ += t.meshed ? 1 : 0;
  }
  out.bark.resizeForWrite(at.barkVertices, at.barkIndices);
  out.leaves.resizeForWrite(at.leafVertices, at.leafIndices);
  forEachTree([&](size_t i, unsigned) {
    const TreeRuntime& t = trees_[i];
    if (!t.meshed) return;
    if (detail != nullptr) {
      writeMesh(t.skeleton, t.frames, t.scale, *detail, t.leaves, t.meshAt, out);
    } else {
      writeMesh(t.skeleton, t.frames, t.scale, t.lod, t.leaves, t.meshAt, out);
    }
  });
}

void Forest::appendMesh(const LodView& view, const MeshDetail& detail, Mesh& out) {
  lodFactor_ = 0.0f;
  meshTrees(view, &detail, out);
}

void Forest::appendMesh(const LodView& view, float globalFactor, Mesh& out) {
  chooseLod(view, globalFactor);
  appendChosenMesh(view, out);
}

void Forest::chooseLod(const LodView& view, float globalFactor) {
  lodFactor_ = globalFactor;
  forEachTree([&](size_t i, unsigned) { selectTree(i, view, globalFactor); });
}

void Forest::appendChosenMesh(const LodView& view, Mesh& out) { meshTrees(view, nullptr, out); }

size_t Forest::appendMesh(const LodView& view, LodBudget& budget, Mesh& out) {
  chooseLod(view, budget);
  const size_t first = out.triangleCount();
  meshTrees(view, nullptr, out);
  return out.triangleCount() - first;
}

void Forest::chooseLod(const LodView& view, LodBudget& budget) {
  // Up to kBudgetPasses count-and-correct passes on this frame's view: each budget update then also
  // measures the slope of C(G) on the view being drawn, so trees entering the view are corrected
  // before they are drawn rather than a frame later.
  constexpr int kBudgetPasses = 3;
  for (int pass = 0; pass < kBudgetPasses; ++pass) {
    const float factor = budget.factor;
    forEachTree([&](size_t i, unsigned) {
      if (selectTree(i, view, factor)) trees_[i].predictedTriangles = lodTriangleCount(trees_[i].skeleton, trees_[i].lod);
    });
    size_t predicted = 0;
    for (const TreeRuntime& t : trees_) predicted += t.predictedTriangles;
    lodFactor_ = factor;
    if (budget.update(predicted) == factor) break;  // within the dead band (or clamped): draw this selection
    if (pass + 1 == kBudgetPasses) {
      lodFactor_ = budget.factor;
      forEachTree([&](size_t i, unsigned) { selectTree(i, view, budget.factor); });
    }
  }
}

}  // namespace seedwood::core
