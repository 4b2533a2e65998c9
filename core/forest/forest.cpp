// The runtime forest: per-tree skeleton cache (the paper regenerates from seeds every frame, an option
// here; by default we regenerate only when the desc changes), the hybrid animation of docs/animation.md
// (paper §4-6) per tree, grabbing, per-tree frustum culling and geometric LOD (paper §3) and meshing.
// Parallel by tree: each tree writes its own pose, frames, records, LOD and mesh by index; shared
// results (the record store, the concatenated mesh, the counters) are gathered afterwards in tree
// order, and each tree writes its own range of the one output mesh, so the output bits do not depend on
// the job system or its thread count.
#include "forest/forest.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <type_traits>
#include <utility>

#include <glm/geometric.hpp>

#include "forest/forest_impl.h"
#include "animation/species_response.h"
#include "forest/forest_state.h"
#include "lod/leaf_thinning.h"
#include "parallel/job_system.h"
#include "skeleton/centerline.h"
#include "skeleton/generate_leaves.h"
#include "skeleton/generate_skeleton.h"
#include "skeleton/reach_bound.h"

namespace seedwood::core {

// Compact state kept for reduced trees (ForestImpl::boundCompact), per tree of the forest on average.
constexpr size_t kCompactBytesPerTree = 16384;

// --- The forest's trees: built, matched to a new desc, kept in step with their instance. ---

void ForestImpl::setDesc(const ForestDesc& d) {
  desc = d;
  syncTrees();
}

void ForestImpl::syncTrees() {
  // Match the runtime trees to desc.trees by content around the edit: the common prefix and suffix keep
  // their trees (a suffix tree moves to its new index with everything it has), the middle is matched by
  // position and rebuilt where its instance or species changed. One added, removed or edited tree thus
  // rebuilds that tree only, and nothing when nothing changed.
  const size_t oldCount = trees.size(), newCount = desc.trees.size();
  auto speciesOf = [&](const TreeInstance& inst) {
    return inst.species < desc.species.size() ? desc.species[inst.species].params : SpeciesParams{};
  };
  auto same = [&](size_t o, size_t n) {
    return trees[o].instance == desc.trees[n] && trees[o].species == speciesOf(desc.trees[n]);
  };
  const size_t shorter = std::min(oldCount, newCount);
  size_t prefix = 0;
  while (prefix < shorter && same(prefix, prefix)) ++prefix;
  size_t suffix = 0;
  while (prefix + suffix < shorter && same(oldCount - 1 - suffix, newCount - 1 - suffix)) ++suffix;
  std::vector<TreeRuntime> oldTrees = std::move(trees);
  std::vector<TreeCull> oldCull = std::move(cull);
  trees.clear();
  cull.clear();
  trees.resize(newCount);
  cull.resize(newCount);
  auto keep = [&](size_t from, size_t to) {
    trees[to] = std::move(oldTrees[from]);
    cull[to] = oldCull[from];
  };
  for (size_t i = 0; i < prefix; ++i) keep(i, i);
  for (size_t k = 0; k < suffix; ++k) keep(oldCount - 1 - k, newCount - 1 - k);
  const size_t oldMiddle = oldCount - suffix;
  std::optional<TreeId> held;
  if (grabbed) {
    const size_t g = grabbed->value;
    if (g < prefix) held = grabbed;
    if (g >= oldMiddle) held = TreeId{static_cast<uint32_t>(g - oldMiddle + (newCount - suffix))};
  }
  for (size_t j = prefix; j < newCount - suffix; ++j) {
    const size_t o = j;  // the middle is matched by position
    const bool reuse = o < oldMiddle;
    const TreeInstance& inst = desc.trees[j];
    const SpeciesParams species = speciesOf(inst);
    if (reuse) {
      keep(o, j);
      const bool unchanged = trees[j].instance == inst && trees[j].species == species;
      if (unchanged) {
        if (grabbed && grabbed->value == o) held = TreeId{static_cast<uint32_t>(j)};
        continue;
      }
    }
    TreeRuntime& tree = trees[j];
    const bool sameShape = reuse && tree.instance.species == inst.species && tree.instance.seed == inst.seed &&
                           tree.species == species && !settings.regenerateEveryFrame;
    tree.instance = inst;
    tree.species = species;
    rebuildTree(j, !sameShape);
  }
  grabbed = held;
  for (size_t i = 0; i < trees.size(); ++i) renumberTree(i);
  gatherStore();
  // New trees count as animated (their frames are fresh); nothing is meshed for the new list yet.
  listUpdated();
  meshed.clear();
  draws.clear();
  for (TreeCull& c : cull) c.meshed = 0;
  all.resize(trees.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint32_t>(i);
  reserveScratches();
}

void ForestImpl::renumberTree(size_t i) {
  // A tree's physical records are keyed by its index: a tree that moved to a new index takes them along.
  TreeRuntime& tree = trees[i];
  const auto& entries = tree.store.entries();
  if (entries.empty() || entries.front().key.tree == i) return;
  std::vector<PhysicalEntry> moved = entries;
  for (PhysicalEntry& e : moved) e.key.tree = static_cast<uint32_t>(i);
  tree.store.restore(moved);
}

void ForestImpl::reserveScratches() {
  // Which thread animates which tree changes from frame to frame: size every thread's scratch for the
  // largest tree, so that no frame allocates because a thread met a larger tree than before.
  size_t branches = 0;
  for (const TreeRuntime& t : trees) branches = std::max(branches, std::max<size_t>(t.skeleton.branches.size(), t.branchCount));
  for (AnimationScratch& s : scratch) reserveScratch(s, branches, desc.winds.size());
  reservedBranches = branches;
}

void ForestImpl::rebuildTree(size_t i, bool regenerate) {
  TreeRuntime& tree = trees[i];
  tree.root = instanceFrame(tree.instance.transform);
  tree.scale = tree.instance.transform.scale;
  tree.animation = TreeAnimation{};
  tree.store.clear();
  TreeCull& c = cull[i];
  c.scale = tree.scale;
  c.meshed = 0;
  c.animateCost = 0;
  if (bounded() && (regenerate || !tree.resident)) {
    // Bounded by the view: built by the first update that needs it (updateBounded), in parallel with the others.
    tree.resident = true;  // so that reduce frees what it holds
    reduce(i);
    c.built = 0;
    tree.pose = Pose{};
    tree.poseAtRest = true;
    tree.built = false;
    c.updated = 0;
    // Until it is built, a sphere about its root holding every pose of every tree of its species (reach_bound.h):
    // a tree whose sphere is out of view cannot be seen, and stays unbuilt.
    const bool valid = tree.instance.species < desc.species.size();
    c.bounds = BoundingSphere{tree.root.origin, valid ? treeBoundsRadiusBound(tree.species, tree.scale) : 0.0f};
    c.hasTrunk = false;
    setPhysical(i);
    return;
  }
  if (tree.instance.species >= desc.species.size()) {
    tree.skeleton.clear();  // an invalid species index gives an empty tree
  } else if (regenerate) {
    generateSkeleton(tree.species, tree.instance.seed, tree.skeleton);
  }
  buildCaches(tree);
  restMassCoeff = settings.params.massCoeff;
  restLeafDrag = settings.params.leafDrag;
  restPose(tree.skeleton, tree.pose);
  tree.poseAtRest = true;
  tree.resident = tree.built = true;
  c.resident = c.built = 1;
  tree.branchCount = static_cast<uint32_t>(tree.skeleton.branches.size());
  updateFrames(i);
  tree.framesAtRest = true;
  c.hasTrunk = !tree.skeleton.branches.empty();
  c.trunk = c.hasTrunk ? tree.skeleton.branches[0] : Branch{};
  c.updated = 1;
  setPhysical(i);
}

// --- Memory bounded by what is seen (ForestMemorySettings): trees built when needed, idle ones reduced. ---

void ForestImpl::makeResident(size_t i) {
  // Everything derived is a pure function of the seed, the species and the kept pose: the rebuilt tree's
  // skeleton, caches, frames and bounds are bit-identical to those it had when it was reduced.
  TreeRuntime& tree = trees[i];
  if (tree.resident) return;
  if (tree.compactKept) {
    // Reduced keeping its branches, first leaf, rest constants and reach (boundCompact): only the insertions and the
    // frames are computed again; the Leaf array stays dropped until a consumer needs it (restoreLeafArray).
    tree.compactKept = false;
    tree.leafArrayDropped = true;
    cacheInsertions(tree.skeleton, tree.insertions);
  } else if (tree.instance.species < desc.species.size()) {
    // The generator grows its arrays as it goes: up to twice the bytes held, and fresh pages at every growth. A
    // tree built before is generated into arrays of its known sizes. A resident tree keeps at most a quarter of
    // slack, else the exact size.
    Skeleton& s = tree.skeleton;
    s.branches.reserve(tree.branchCount);
    if (leafArraysBounded()) {
      // Without its Leaf array, most of a build's work and bytes: the build reads only the leaves' areas and
      // reach (buildRest), and most trees built never need the whole array (a far tree's cache head and the GPU
      // path's rebuilds generate the ranks they draw). A consumer that needs it regenerates it (restoreLeafArray).
      generateWithoutLeafArray(tree.species, tree.instance.seed, s);
      tree.leafArrayDropped = true;
    } else {
      // The Leaf array into the pooled buffer the update lent it, if any (lendLeaves: memory already paged in,
      // where a fresh buffer costs a page fault every 4 KB).
      s.leaves = std::move(tree.spareLeaves);
      s.leaves.reserve(tree.leafCount);
      generateSkeleton(tree.species, tree.instance.seed, s);
      tree.leafArrayDropped = false;
      tree.leafArrayUsed = frame;  // just built: kept for this frame's consumers and the next (dropUnusedLeafArrays)
    }
    if (s.branches.capacity() > s.branches.size()) s.branches.shrink_to_fit();
    if (s.leaves.capacity() > s.leaves.size() + s.leaves.size() / 4) s.leaves.shrink_to_fit();
    tree.leafCount = static_cast<uint32_t>(skeletonLeafCount(s));
    buildCaches(tree);
  } else {
    tree.skeleton.clear();
    tree.leafArrayDropped = false;
    buildCaches(tree);
  }
  if (tree.poseAtRest) restPose(tree.skeleton, tree.pose);
  updateFrames(i);
  tree.resident = true;
  cull[i].resident = 1;
  cull[i].built = 1;
  if (!tree.built) {
    TreeCull& c = cull[i];
    c.hasTrunk = !tree.skeleton.branches.empty();
    c.trunk = c.hasTrunk ? tree.skeleton.branches[0] : Branch{};
    tree.framesAtRest = true;
    tree.built = true;
  }
}

void ForestImpl::reduce(size_t i, bool pool, bool keepCompact) {
  // Back to the compact state: the animation state, the cull record and (unless it is the rest pose) the pose.
  // Assigning fresh values releases the buffers (clear() would keep their capacity); the Leaf array goes to the
  // pool when called outside a parallel loop (`pool`: the pool's order, hence the bytes held, stays deterministic).
  // With `keepCompact` (boundIdle) it keeps its branches, first leaf, rest constants and reach too, within
  // boundCompact's bound: what its rebuild would cost most to compute again.
  TreeRuntime& tree = trees[i];
  if (!tree.resident) return;
  keepCompact = keepCompact && !settings.regenerateEveryFrame && !tree.skeleton.leaves.empty();
  if (keepCompact) {
    std::vector<Leaf> first(tree.skeleton.leaves.begin(), tree.skeleton.leaves.begin() + 1);
    if (pool) poolLeaves(std::move(tree.skeleton.leaves));
    tree.skeleton.leaves = std::move(first);
  } else {
    if (pool) poolLeaves(std::move(tree.skeleton.leaves));
    tree.skeleton = Skeleton{};
    tree.rest = ProceduralRest{};
    tree.reach = std::vector<float>();
  }
  tree.compactKept = keepCompact;
  tree.spareLeaves = std::vector<Leaf>();
  tree.insertions = InsertionCache{};
  tree.leaves = LeafCache{};
  tree.leafCached = tree.leafHeadOnly = tree.leafArrayDropped = false;
  tree.frames = std::vector<BranchFrame>();
  tree.lod = std::vector<BranchLod>();
  tree.drawn = std::vector<BranchIndex>();
  tree.mustKeep = std::vector<uint8_t>();
  if (tree.poseAtRest) tree.pose = Pose{};
  tree.resident = false;
  cull[i].resident = 0;
}

size_t ForestImpl::derivedBytes(const TreeRuntime& t) const {
  // What reduce() releases (the leaf cache is bounded on its own).
  const size_t pose = t.poseAtRest ? (t.pose.theta.capacity() + t.pose.phi.capacity()) * sizeof(float) : 0;
  return t.skeleton.branches.capacity() * sizeof(Branch) + t.skeleton.leaves.capacity() * sizeof(Leaf) +
         (t.rest.gainFirst.capacity() + t.rest.gainSecond.capacity()) * sizeof(glm::vec3) +
         t.rest.ground.capacity() * sizeof(glm::vec2) + t.rest.area.capacity() * sizeof(float) +
         t.insertions.point.capacity() * sizeof(glm::vec3) + t.insertions.rotation.capacity() * sizeof(glm::mat3) +
         t.insertions.restAngles.capacity() * sizeof(glm::vec2) + t.insertions.restLocal.capacity() * sizeof(glm::mat3) +
         t.reach.capacity() * sizeof(float) + t.frames.capacity() * sizeof(BranchFrame) +
         t.lod.capacity() * sizeof(BranchLod) + t.drawn.capacity() * sizeof(BranchIndex) + t.mustKeep.capacity() + pose;
}

bool ForestImpl::nearView(size_t i, const LodView& view) const {
  // Within memory.aheadMargin of the view and, after a LOD meshing, not so small that its trunk would drop at
  // three times the last G: a tree the walk is about to need.
  const float margin = settings.memory.aheadMargin;
  if (margin <= 0.0f) return false;
  const TreeCull& c = cull[i];
  if (!sphereVisible(view, c.bounds.center, c.bounds.radius + margin)) return false;
  return !(lodFactor > 0.0f && trunkTooSmall(i, view, 3.0f * lodFactor));
}

void ForestImpl::poolLeaves(std::vector<Leaf>&& leaves) {
  // A few of the largest Leaf arrays released are kept for the next builds; the smallest goes first. Outside the
  // parallel loops only, so which buffer goes where does not depend on the threads.
  constexpr size_t kSmallest = 1024;
  if (leaves.capacity() < kSmallest) return;
  leafPool.push_back(std::move(leaves));
  auto smallest = [&] {
    return std::min_element(leafPool.begin(), leafPool.end(), [](const auto& a, const auto& b) { return a.capacity() < b.capacity(); });
  };
  while (leafPoolBytes() > settings.memory.idleBytes / 4) leafPool.erase(smallest());
}

size_t ForestImpl::leafPoolBytes() const {
  size_t n = 0;
  for (const std::vector<Leaf>& v : leafPool) n += v.capacity() * sizeof(Leaf);
  return n;
}

void ForestImpl::lendLeaves(TreeRuntime& t, size_t count) {
  // The pooled buffer that fits `count` leaves best, within a quarter of slack (its capacity is what the tree then
  // holds): the tree's next build or regeneration writes into it (makeResident, restoreLeafArray).
  if (count == 0 || t.spareLeaves.capacity() >= count) return;
  auto best = leafPool.end();
  for (auto it = leafPool.begin(); it != leafPool.end(); ++it) {
    if (it->capacity() < count || it->capacity() > count + count / 4) continue;
    if (best == leafPool.end() || it->capacity() < best->capacity()) best = it;
  }
  if (best == leafPool.end()) return;
  t.spareLeaves = std::move(*best);
  leafPool.erase(best);
}

size_t ForestImpl::buildEstimate(size_t i) const {
  // The work of building tree i, in branches: its own count once built, else the most of its species so far
  // (0: none of its species built yet).
  const TreeRuntime& t = trees[i];
  if (t.built) return t.branchCount;
  return t.instance.species < speciesBranches.size() ? speciesBranches[t.instance.species] : 0;
}

void ForestImpl::updateBounded(const LodView& view, double time, float dt, const WindField& field) {
  // One parallel loop does the whole update of a bounded forest, heaviest job first: the trees to build (never
  // built ones whose species' sphere this view sees, reduced ones seen again, and a few near the view built ahead
  // of need), then the animations. A build thus overlaps the animation of other trees on the other threads
  // instead of the frame waiting for it (longest processing time first). Each job writes its own tree only.
  // A tree never built is animated by its build's job if its real bounds are seen; otherwise it is kept, if
  // near the view, or reduced at once, so the forest never holds all the trees some sphere reached.
  jobsList.clear();
  ahead.clear();
  const float margin = settings.memory.aheadMargin;
  for (size_t i = 0; i < trees.size(); ++i) {
    TreeCull& c = cull[i];
    const uint32_t t = static_cast<uint32_t>(i);
    if (c.built == 0) {
      c.updated = 0;
      if (!view.cull || sphereVisible(view, c.bounds.center, c.bounds.radius)) {
        jobsList.push_back(UpdateJob{(uint64_t{1} << 40) + buildEstimate(i), t, TreeJob::First});
      } else if (margin > 0.0f && sphereVisible(view, c.bounds.center, c.bounds.radius + margin)) {
        ahead.emplace_back(glm::length(c.bounds.center - view.eye), t);
      }
      continue;
    }
    // Which trees to animate, from the compact cull records: as update() says.
    bool on = !view.cull || c.physical != 0 || sphereVisible(view, c.bounds.center, c.bounds.radius);
    if (on && view.cull && c.physical == 0 && lodFactor > 0.0f) on = !trunkTooSmall(i, view, 2.0f * lodFactor);
    c.updated = on ? 1 : 0;
    if (on) {
      trees[i].lastUsed = frame;
      if (c.resident != 0) {
        jobsList.push_back(UpdateJob{c.animateCost, t, TreeJob::Animate});
      } else {
        jobsList.push_back(UpdateJob{(uint64_t{1} << 40) + trees[i].branchCount, t, TreeJob::RebuildAnimate});
      }
    } else if (margin > 0.0f && nearView(i, view)) {
      // Near the view: kept (its clock is this update's, so the idle bound releases the trees behind first), or
      // rebuilt ahead while the idle trees' data has room for it.
      if (c.resident != 0) {
        trees[i].lastUsed = frame;
      } else {
        ahead.emplace_back(glm::length(c.bounds.center - view.eye), t);
      }
    }
  }
  // Building ahead, nearest first, up to buildsAhead trees and aheadBranches branches (one tree at least), while
  // the idle trees' data has room for what it builds (the bytes it held when last built, or for one never built
  // the most of its species), so that the idle bound does not reduce at once what was built ahead.
  std::sort(ahead.begin(), ahead.end());
  size_t idle = idleAfterBound, work = 0, aheadCount = 0;
  for (const auto& [distance, i] : ahead) {
    if (aheadCount >= settings.memory.buildsAhead) break;
    size_t estimate = buildEstimate(i);
    if (estimate == 0) estimate = settings.memory.aheadBranches;  // none of its species built yet: a whole allowance
    if (aheadCount > 0 && work + estimate > settings.memory.aheadBranches) break;
    const uint32_t sp = trees[i].instance.species;
    const size_t bytes = trees[i].built ? trees[i].builtBytes : sp < speciesBytes.size() ? speciesBytes[sp] : 0;
    if (idle + bytes > settings.memory.idleBytes) continue;
    idle += bytes;
    if (trees[i].built) {
      ++stats.rebuilds;
    } else {
      ++stats.firstBuilds;
    }
    work += estimate;
    ++aheadCount;
    jobsList.push_back(UpdateJob{(uint64_t{1} << 40) + estimate, i, TreeJob::Ahead});
  }
  stats.ahead += aheadCount;
  for (const UpdateJob& j : jobsList) {
    stats.firstBuilds += j.kind == TreeJob::First ? 1 : 0;
    stats.rebuilds += j.kind == TreeJob::RebuildAnimate ? 1 : 0;
  }
  std::sort(jobsList.begin(), jobsList.end(), [](const UpdateJob& a, const UpdateJob& b) {
    return a.cost != b.cost ? a.cost > b.cost : a.tree < b.tree;
  });
  for (const UpdateJob& j : jobsList) {
    if (j.kind != TreeJob::Animate && trees[j.tree].built && !leafArraysBounded()) {
      lendLeaves(trees[j.tree], trees[j.tree].leafCount);
    }
  }
  restMassCoeff = settings.params.massCoeff;
  restLeafDrag = settings.params.leafDrag;
  const glm::vec3 eye = view.eye;
  parallelFor(jobs, jobsList.size(), [&](size_t k, unsigned thread) {
    const UpdateJob& j = jobsList[k];
    const uint32_t i = j.tree;
    TreeRuntime& tree = trees[i];
    if (j.kind != TreeJob::Animate) {
      makeResident(i);
      tree.branchCount = static_cast<uint32_t>(tree.skeleton.branches.size());
      tree.builtBytes = derivedBytes(tree);
    }
    if (j.kind == TreeJob::Ahead) {
      tree.lastUsed = frame;
      return;
    }
    if (j.kind == TreeJob::First) {
      TreeCull& c = cull[i];
      const bool need = !view.cull || c.physical != 0 ||
                        (sphereVisible(view, c.bounds.center, c.bounds.radius) &&
                         !(lodFactor > 0.0f && trunkTooSmall(i, view, 2.0f * lodFactor)));
      if (!need) {
        if (nearView(i, view)) {
          tree.lastUsed = frame;  // near the view: kept for when it is needed
        } else {
          reduce(i);  // here, in parallel: the first frame of a large forest reduces thousands
        }
        return;
      }
      c.updated = 1;
      tree.lastUsed = frame;
    }
    // The thread's scratch may meet a tree larger than any before (a first build): room made here, for this
    // thread only; reserveScratches below sizes every thread's for the next frames.
    if (tree.skeleton.branches.size() > reservedBranches) {
      reserveScratch(scratch[thread], tree.skeleton.branches.size(), desc.winds.size());
    }
    animateOne(i, thread, time, dt, eye, field);
  });
  active.clear();
  size_t branches = 0;
  for (const UpdateJob& j : jobsList) {
    if (j.kind != TreeJob::Animate) {
      const TreeRuntime& tree = trees[j.tree];
      branches = std::max<size_t>(branches, tree.branchCount);
      const uint32_t s = tree.instance.species;
      if (s < desc.species.size()) {
        if (speciesBranches.size() < desc.species.size()) speciesBranches.resize(desc.species.size(), 0);
        if (speciesBytes.size() < desc.species.size()) speciesBytes.resize(desc.species.size(), 0);
        speciesBranches[s] = std::max(speciesBranches[s], tree.branchCount);
        speciesBytes[s] = std::max(speciesBytes[s], tree.builtBytes);
      }
    }
    if (cull[j.tree].updated != 0) active.push_back(j.tree);
  }
  std::sort(active.begin(), active.end());  // tree order, as the unbounded update lists them
  if (branches > reservedBranches) reserveScratches();
}

void ForestImpl::boundIdle() {
  // The trees this update did not animate keep their derived data while it fits in the bound, the least
  // recently used reduced first. A physical tree is always animated, so never reduced; nor is one a caller made
  // resident since the last update.
  lru.clear();
  size_t bytes = 0;
  for (size_t i = 0; i < trees.size(); ++i) {
    const TreeRuntime& t = trees[i];
    if (cull[i].resident == 0 || cull[i].updated != 0 || cull[i].physical != 0) continue;
    if (t.keptFor == frame) continue;  // a caller reads it between updates (Forest::makeResident)
    lru.push_back(static_cast<uint32_t>(i));
    bytes += derivedBytes(t);
  }
  idleAfterBound = bytes;
  if (bytes <= settings.memory.idleBytes) return;
  std::sort(lru.begin(), lru.end(), [&](uint32_t a, uint32_t b) {
    return trees[a].lastUsed != trees[b].lastUsed ? trees[a].lastUsed < trees[b].lastUsed : a < b;
  });
  for (const uint32_t i : lru) {
    if (bytes <= settings.memory.idleBytes) break;
    bytes -= derivedBytes(trees[i]);
    reduce(i, true, true);  // its Leaf array may go to the pool (poolLeaves); its compact state is kept
  }
  idleAfterBound = bytes;
}

size_t ForestImpl::compactBytes(const TreeRuntime& t) const {
  return t.skeleton.branches.capacity() * sizeof(Branch) + t.skeleton.leaves.capacity() * sizeof(Leaf) +
         (t.rest.gainFirst.capacity() + t.rest.gainSecond.capacity()) * sizeof(glm::vec3) +
         t.rest.ground.capacity() * sizeof(glm::vec2) + t.rest.area.capacity() * sizeof(float) +
         t.reach.capacity() * sizeof(float);
}

void ForestImpl::releaseCompact(TreeRuntime& t) {
  if (!t.compactKept) return;
  t.skeleton = Skeleton{};
  t.rest = ProceduralRest{};
  t.reach = std::vector<float>();
  t.compactKept = false;
}

void ForestImpl::boundCompact(const LodView& view) {
  // A reduced tree keeps what its rebuild would cost most to compute again (its branches, rest constants and reach:
  // the generator's passes and the leaf passes; its Leaf array is regenerated only when a consumer needs it) while
  // those of all reduced trees fit in kCompactBytesPerTree per tree of the forest, and only while the tree lies in
  // the view's frustum (reduced because too small to be animated: far trees that a rise of the LOD factor brings back
  // at once, then rebuilt cheaply), the least recently used released first.
  const size_t budget = kCompactBytesPerTree * trees.size();
  lru.clear();
  size_t bytes = 0;
  for (size_t i = 0; i < trees.size(); ++i) {
    TreeRuntime& t = trees[i];
    if (!t.compactKept) continue;
    if (view.cull && !sphereVisible(view, cull[i].bounds.center, cull[i].bounds.radius)) {
      releaseCompact(t);
      continue;
    }
    lru.push_back(static_cast<uint32_t>(i));
    bytes += compactBytes(t);
  }
  if (bytes <= budget) return;
  std::sort(lru.begin(), lru.end(), [&](uint32_t a, uint32_t b) {
    return trees[a].lastUsed != trees[b].lastUsed ? trees[a].lastUsed < trees[b].lastUsed : a < b;
  });
  for (const uint32_t i : lru) {
    if (bytes <= budget) break;
    bytes -= compactBytes(trees[i]);
    releaseCompact(trees[i]);
  }
}

void ForestImpl::boundLeafCaches() {
  // Leaf caches for the meshed trees, within the bound, in two passes over the trees drawing the most leaves
  // first: each gets the head of its cache (the first ranks of every branch, what a far tree draws: with it the
  // tree needs no Leaf array, boundLeafArrays, so a head saves more than it costs); then, with what is left, a
  // tree drawing an eighth of its leaves or more (or holding a full cache already: no rebuild back and forth)
  // gets the full cache. The least recently wanted caches go first. The mesher writes the same bytes with or
  // without a cache, so this changes the cost and the bytes held only.
  const size_t budget = settings.memory.leafCacheBytes;
  lru.clear();
  for (const uint32_t i : meshed) {
    TreeRuntime& t = trees[i];
    t.leavesDrawn = static_cast<uint32_t>(t.meshSize.leafVertices / 4);
    if (t.leavesDrawn > 0) lru.push_back(i);
  }
  std::sort(lru.begin(), lru.end(), [&](uint32_t a, uint32_t b) {
    return trees[a].leavesDrawn != trees[b].leavesDrawn ? trees[a].leavesDrawn > trees[b].leavesDrawn : a < b;
  });
  size_t wanted = 0;
  for (const uint32_t i : lru) {
    TreeRuntime& t = trees[i];
    t.cacheWanted = 0;
    const size_t bytes = leafCacheBytes(t.skeleton, true);
    if (wanted + bytes > budget) continue;
    wanted += bytes;
    t.cacheWanted = 1;
  }
  for (const uint32_t i : lru) {
    TreeRuntime& t = trees[i];
    if (t.cacheWanted == 0) continue;
    const bool keepFull = t.leafCached && !t.leafHeadOnly;
    if (!keepFull && size_t{t.leavesDrawn} * 8 < skeletonLeafCount(t.skeleton)) continue;
    const size_t more = leafCacheBytes(t.skeleton, false) - leafCacheBytes(t.skeleton, true);
    if (wanted + more > budget) continue;
    wanted += more;
    t.cacheWanted = 2;
  }
  // The caches are built by the trees' own writing jobs (meshTrees: kPrepareCache), from the Leaf array if the
  // tree holds it, else from its leaves generated alone (buildLeafCache).
  for (const uint32_t i : lru) {
    TreeRuntime& t = trees[i];
    if (t.cacheWanted == 0) continue;
    const bool head = t.cacheWanted == 1;
    t.leavesUsed = frame;
    if (!t.leafCached || t.leafHeadOnly != head) {
      markCached(t, head);
      t.prepare |= kPrepareCache;
      t.prepareCost = 6 * skeletonLeafCount(t.skeleton);  // about a write per leaf
      ++stats.leafCaches;
    }
  }
  releaseLeafCaches();
}

void ForestImpl::releaseLeafCaches() {
  // Over the bound: release the caches not wanted now, least recently wanted first.
  const size_t budget = settings.memory.leafCacheBytes;
  lru.clear();
  size_t held = 0;
  for (size_t i = 0; i < trees.size(); ++i) {
    if (cull[i].resident == 0) continue;  // a reduced tree holds no cache
    const TreeRuntime& t = trees[i];
    if (!t.leafCached) continue;
    held += t.cacheBytes;
    if (t.leavesUsed != frame) lru.push_back(static_cast<uint32_t>(i));
  }
  if (held <= budget) return;
  std::sort(lru.begin(), lru.end(), [&](uint32_t a, uint32_t b) {
    return trees[a].leavesUsed != trees[b].leavesUsed ? trees[a].leavesUsed < trees[b].leavesUsed : a < b;
  });
  for (const uint32_t i : lru) {
    if (held <= budget) break;
    held -= trees[i].cacheBytes;
    trees[i].leaves = LeafCache{};
    trees[i].leafCached = false;
  }
}

void ForestImpl::markCached(TreeRuntime& t, bool head) {
  t.leafCached = true;
  t.leafHeadOnly = head;
  t.cacheBytes = leafCacheBytes(t.skeleton, head);
}

bool ForestImpl::leavesCovered(const TreeRuntime& t) const {
  return t.leafCached && (!t.leafHeadOnly || t.ranksDrawn <= LeafCache::kHeadRanks);
}

void ForestImpl::dropLeafArray(TreeRuntime& t) {
  // The first leaf stays: selectLod reads the tree's leaf size from it.
  if (t.leafArrayDropped || t.skeleton.leaves.size() <= 1) return;
  std::vector<Leaf> first(t.skeleton.leaves.begin(), t.skeleton.leaves.begin() + 1);
  poolLeaves(std::move(t.skeleton.leaves));
  t.skeleton.leaves = std::move(first);
  t.leafArrayDropped = true;
}

void ForestImpl::restoreLeafArray(TreeRuntime& t) {
  // A pure function of species, seed and the branches: the regenerated leaves are those dropped, bit for bit
  // (generateLeaves: the generator's leaf pass alone, without generating the branches again).
  if (!t.leafArrayDropped) return;
  std::vector<Leaf> leaves = std::move(t.spareLeaves);  // a pooled buffer, if lendLeaves gave one
  generateLeaves(t.species, t.instance.seed, t.skeleton, leaves);
  t.skeleton.leaves = std::move(leaves);
  t.leafArrayDropped = false;
  t.leafArrayUsed = frame;
}

void ForestImpl::boundLeafArrays() {
  // Uniform-detail meshing (MeshDetail) tests every leaf of a tree against one density, reading the ranks its
  // cache lacks from the Leaf array: a meshed tree without a full cache gets its array, made by its writing job
  // (meshTrees: kPrepareArray) before its cache. The LOD form never needs one: its mesher generates the ranks the
  // cache lacks, leaf by leaf (LeafSource), where making the array would write every leaf into fresh memory.
  for (const uint32_t i : meshed) {
    TreeRuntime& t = trees[i];
    if (leavesCovered(t)) continue;
    t.leafArrayUsed = frame;
    if (!t.leafArrayDropped) continue;
    const size_t leaves = skeletonLeafCount(t.skeleton);
    t.prepareCost = ((t.prepare & kPrepareCache) != 0 ? t.prepareCost : 0) + 2 * leaves;
    t.prepare |= kPrepareArray;
    lendLeaves(t, leaves);
    ++stats.leafArrays;
  }
}

void ForestImpl::dropUnusedLeafArrays() {
  // The bound is the forest's, whichever consumer reads the leaves: CPU meshing (boundLeafArrays, and the drop at
  // the end of meshTrees) or a caller listing the trees it reads in Forest::restoreLeafArrays (GpuForest, which never
  // meshes here). A resident tree whose Leaf array was neither built, regenerated nor read by the last update or
  // the frame after it drops it now: kept one frame after its last use, so that a tree read every frame is never
  // dropped and regenerated each frame. Tree order, one thread: the pool's order is fixed.
  if (settings.regenerateEveryFrame) return;
  for (size_t i = 0; i < trees.size(); ++i) {
    if (cull[i].resident == 0) continue;
    TreeRuntime& t = trees[i];
    if (t.leafArrayDropped || t.leafArrayUsed + 1 >= frame) continue;
    dropLeafArray(t);
  }
}

void ForestImpl::prepareLeaves(TreeRuntime& t) {
  // What boundLeafCaches and boundLeafArrays asked of this tree, in its own writing job, so that building a cache
  // overlaps the writing of other trees (meshTrees): the Leaf array first, then the cache (from it, if made).
  if ((t.prepare & kPrepareArray) != 0) restoreLeafArray(t);
  if ((t.prepare & kPrepareCache) != 0) {
    t.leaves = LeafCache{};  // a head replacing a full cache gives its bytes back
    buildLeafCache(t);
  }
  t.prepare = 0;
}

void ForestImpl::buildLeafCache(TreeRuntime& t) {
  // The head or the full cache (t.leafHeadOnly): from the Leaf array if the tree holds it, else each leaf
  // regenerated alone (the same bytes).
  const bool generate = t.leafArrayDropped;
  if (t.leafHeadOnly) {
    generate ? cacheLeafHeads(t.skeleton, t.species, t.instance.seed, t.leaves) : cacheLeafHeads(t.skeleton, t.leaves);
  } else {
    generate ? cacheLeaves(t.skeleton, t.species, t.instance.seed, t.leaves) : cacheLeaves(t.skeleton, t.leaves);
  }
}

void ForestImpl::listUpdated() {
  active.clear();
  for (size_t i = 0; i < cull.size(); ++i) {
    if (cull[i].updated != 0) active.push_back(static_cast<uint32_t>(i));
  }
}

void ForestImpl::setPhysical(size_t i) {
  const TreeRuntime& tree = trees[i];
  cull[i].physical = tree.animation.grab != GrabPhase::None || tree.store.size() > 0 ? 1 : 0;
}

float ForestImpl::buildRest(TreeRuntime& tree) {
  // From the Leaf array, or without it each leaf's length drawn alone (leafAreas): the same bits either way.
  const AnimationParams params = speciesAnimationParams(settings.params, tree.species.physics);
  if (!tree.leafArrayDropped) {
    buildProceduralRest(tree.skeleton, tree.root, tree.scale, params, tree.rest);
    return maxLeafReach(tree.skeleton);
  }
  thread_local std::vector<float> area;  // a build runs in a job of a parallel loop
  const float reach = leafAreas(tree.species, tree.instance.seed, tree.skeleton, area);
  buildProceduralRest(tree.skeleton, tree.root, tree.scale, params, area, tree.rest);
  return reach;
}

void ForestImpl::buildCaches(TreeRuntime& tree) {
  const float leafReach = buildRest(tree);
  cacheInsertions(tree.skeleton, tree.insertions);
  branchReach(tree.skeleton, tree.scale, leafReach, tree.reach);
  // Regenerating every frame, caching would pay for every leaf each frame, where the mesher computes only
  // the leaves LOD keeps: leave the cache empty then (writeMesh ignores it). Bounded by the view, the caches
  // are made at meshing for the trees that draw many leaves (boundLeafCaches).
  if (settings.regenerateEveryFrame || bounded()) {
    if (tree.leafCached || !tree.leaves.leaves.empty()) tree.leaves = LeafCache{};
    tree.leafCached = tree.leafHeadOnly = false;
  } else {
    cacheLeaves(tree.skeleton, tree.leaves);
    markCached(tree, false);
  }
}

template <class Job>
void ForestImpl::forEach(std::span<const uint32_t> list, Job&& job) {
  // Over a list of trees, not every tree: a culled tree costs nothing, not even a turn of the job counter.
  parallelFor(jobs, list.size(), [&](size_t k, unsigned thread) { job(list[k], thread); });
}

template <class Cost>
std::span<const uint32_t> ForestImpl::heaviestFirst(std::span<const uint32_t> list, Cost cost) {
  // Jobs are handed out in list order: starting with the heaviest (longest processing time first) keeps
  // one near tree at full detail from being the last job while the other threads wait. Each tree writes
  // its own outputs, so the order changes no result.
  order.assign(list.begin(), list.end());
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const auto ca = cost(a), cb = cost(b);
    return ca != cb ? ca > cb : a < b;
  });
  return order;
}

void ForestImpl::updateFrames(size_t i) {
  TreeRuntime& tree = trees[i];
  forwardKinematics(tree.skeleton, tree.pose, tree.root, tree.scale, tree.insertions, tree.frames);
  TreeCull& c = cull[i];
  c.bounds = treeBounds(tree.frames, tree.reach);
  if (!tree.frames.empty()) c.trunkMiddle = branchMiddle(tree.skeleton.branches[0], tree.frames[0], tree.scale);
}

bool ForestImpl::trunkTooSmall(size_t i, const LodView& view, float factor) const {
  const TreeCull& c = cull[i];
  return !c.hasTrunk || trunkDropped(c.trunk, c.trunkMiddle, c.scale, view, factor, settings.lod);
}

// --- The frame: animation, then LOD selection and meshing. ---

void ForestImpl::update(double time, double dt, const LodView& view) {
  if (settings.params.massCoeff != restMassCoeff || settings.params.leafDrag != restLeafDrag) {
    // The procedural gains depend on m and the frontal area: rebuild them for the new constants.
    for (TreeRuntime& tree : trees) {
      releaseCompact(tree);  // a reduced tree's kept rest constants are of the old ones
      if (!tree.resident) continue;
      (void)buildRest(tree);
    }
    restMassCoeff = settings.params.massCoeff;
    restLeafDrag = settings.params.leafDrag;
  }
  ++frame;
  stats = ForestBuildStats{};
  const WindField field{desc.winds, &desc.globalWind, desc.animationMode};
  centers.resize(desc.winds.size());
  windCenters(field, time, centers);
  if (bounded()) {
    updateBounded(view, time, static_cast<float>(dt), field);
  } else {
    // Which trees to animate, from the compact cull records: those in view (and, after a LOD meshing, not
    // so small that LOD would drop them even at twice its last factor), and every physical tree (physics
    // never pauses, even out of view). An unculled view animates them all.
    active.clear();
    for (size_t i = 0; i < cull.size(); ++i) {
      TreeCull& c = cull[i];
      bool on = !view.cull || c.physical != 0 || sphereVisible(view, c.bounds.center, c.bounds.radius);
      if (on && view.cull && c.physical == 0 && lodFactor > 0.0f) on = !trunkTooSmall(i, view, 2.0f * lodFactor);
      c.updated = on ? 1 : 0;
      if (on) active.push_back(static_cast<uint32_t>(i));
    }
    const glm::vec3 eye = view.eye;
    forEach(heaviestFirst(active, [&](uint32_t i) { return cull[i].animateCost; }),
            [&](size_t i, unsigned thread) { animateOne(i, thread, time, static_cast<float>(dt), eye, field); });
  }
  evaluatedJoints = 0;
  physicsSteps = 0;
  animatedTrees = active.size();
  for (const uint32_t i : active) {
    evaluatedJoints += trees[i].result.evaluatedJoints;
    physicsSteps += trees[i].result.physicsSteps;
  }
  gatherStore();
  if (grabbed && trees[grabbed->value].animation.grab != GrabPhase::Held) grabbed.reset();
  lastTime = time;
  if (bounded()) {
    dropUnusedLeafArrays();
    boundIdle();
    boundCompact(view);
  }
}

void ForestImpl::animateOne(size_t i, unsigned thread, double time, float dt, glm::vec3 eye, const WindField& field) {
  TreeRuntime& tree = trees[i];
  tree.result = TreeAnimationResult{};
  const bool regenerate = settings.regenerateEveryFrame && tree.instance.species < desc.species.size();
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
  const AnimationParams params = speciesAnimationParams(settings.params, tree.species.physics);  // the species' response
  in.params = &params;
  in.field = &field;
  in.centers = centers;
  in.time = time;
  in.dt = dt;
  in.eyeDistance = glm::length(eye - tree.root.origin);
  in.basePhysicalDepth = settings.physicalDepth;
  in.snapLodOnStart = settings.snapLodOnStart;
  in.animationLod = settings.animationLod;
  tree.result = animateTree(in, tree.animation, tree.store, scratch[thread], tree.pose);
  setPhysical(i);
  cull[i].animateCost = tree.result.evaluatedJoints + static_cast<uint32_t>(tree.skeleton.branches.size());
  tree.poseAtRest = tree.result.atRest;
  if (tree.result.atRest && tree.framesAtRest && !regenerate) return;  // still tree: frames already at rest
  updateFrames(i);
  tree.framesAtRest = tree.result.atRest;
}

void ForestImpl::gatherStore() {
  // Tree-major key order: appending the trees' sorted ranges in tree order keeps store sorted. Only a
  // physical tree holds records.
  store.clear();
  for (size_t i = 0; i < trees.size(); ++i) {
    if (cull[i].physical == 0) continue;
    for (const PhysicalEntry& e : trees[i].store.entries()) store.set(e.key, e.record);
  }
}

BranchMode ForestImpl::branchMode(TreeId t, BranchIndex b) const {
  const TreeRuntime& tree = trees[t.value];
  if (!tree.resident || b >= tree.skeleton.branches.size()) return BranchMode::Fixed;  // a reduced tree (memory.boundByView)
  return depthMode(tree.animation, tree.skeleton.branches[b].depth);
}

float ForestImpl::branchBlend(TreeId t, BranchIndex b) const {
  const TreeRuntime& tree = trees[t.value];
  if (!tree.resident || b >= tree.skeleton.branches.size()) return 0.0f;
  return depthBlend(tree.animation, tree.skeleton.branches[b].depth);
}

bool ForestImpl::grab(TreeId t, BranchIndex b, glm::vec3 target) {
  if (t.value >= trees.size() || !trees[t.value].resident || b >= trees[t.value].skeleton.branches.size()) return false;
  if (grabbed && *grabbed != t) release();
  TreeRuntime& tree = trees[t.value];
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
  grabbed = t;
  setPhysical(t.value);
  return true;
}

bool ForestImpl::pull(TreeId t, BranchIndex b, glm::vec3 force) {
  if (t.value >= trees.size() || !trees[t.value].resident || b >= trees[t.value].skeleton.branches.size()) return false;
  if (grabbed && *grabbed != t) release();
  TreeRuntime& tree = trees[t.value];
  Pull pull;
  pull.branch = b;
  pull.along = tree.skeleton.branches[b].length;
  pull.constantForce = true;
  pull.force = force;
  tree.animation.pull = pull;
  tree.animation.grab = GrabPhase::Held;
  grabbed = t;
  setPhysical(t.value);
  return true;
}

void ForestImpl::moveGrab(glm::vec3 target) {
  if (!grabbed) return;
  Pull& p = trees[grabbed->value].animation.pull;
  if (p.constantForce) {
    p.force = target;
  } else {
    p.target = target;
  }
}

void ForestImpl::release() {
  if (!grabbed) return;
  TreeAnimation& a = trees[grabbed->value].animation;
  a.grab = GrabPhase::Settling;
  a.releaseTime = lastTime;
  grabbed.reset();
}

ForestState ForestImpl::saveState() const {
  ForestState s;
  s.trees.reserve(trees.size());
  s.poses.reserve(trees.size());
  for (const TreeRuntime& t : trees) {
    s.trees.push_back(t.animation);
    s.poses.push_back(t.pose);
  }
  s.records = store.entries();
  s.lastTime = lastTime;
  return s;
}

void ForestImpl::restoreState(const ForestState& state) {
  for (size_t i = 0; i < trees.size() && i < state.trees.size(); ++i) {
    makeResident(i);
    trees[i].poseAtRest = false;
    trees[i].animation = state.trees[i];
    if (i < state.poses.size() && state.poses[i].theta.size() == trees[i].skeleton.branches.size()) {
      trees[i].pose = state.poses[i];
    } else {
      trees[i].animation.poseAtRest = false;  // the next update rewrites the pose
      trees[i].animation.restFrom = TreeAnimation::kUnknownRestFrom;
    }
    updateFrames(i);
    trees[i].framesAtRest = false;
    cull[i].updated = 1;
  }
  store.restore(state.records);
  for (TreeRuntime& tree : trees) tree.store.clear();
  for (const PhysicalEntry& e : state.records) {
    if (e.key.tree < trees.size()) trees[e.key.tree].store.set(e.key, e.record);
  }
  lastTime = state.lastTime;
  grabbed.reset();
  for (size_t i = 0; i < trees.size(); ++i) {
    if (trees[i].animation.grab == GrabPhase::Held) grabbed = TreeId{static_cast<uint32_t>(i)};
    setPhysical(i);
  }
  listUpdated();
}


bool ForestImpl::selectTree(size_t i, const LodView& view, float factor) {
  TreeRuntime& tree = trees[i];
  tree.meshSize = MeshCounts{};
  if (!tree.resident) return false;  // reduced (memory.boundByView): not animated by the last update
  const TreeCull& c = cull[i];
  if (view.cull && !sphereVisible(view, c.bounds.center, c.bounds.radius)) return false;  // animated for its physics only
  // Physical and blending depths are pinned (docs/model.md §2.6); selectLod pins their ancestors too.
  std::array<uint8_t, kDepthCount> keepDepth{};
  bool any = false;
  for (int d = 0; d < kDepthCount; ++d) {
    const BranchMode m = depthMode(tree.animation, d);
    keepDepth[d] = m == BranchMode::Physical || m == BranchMode::Blending ? 1 : 0;
    any = any || keepDepth[d] != 0;
  }
  // Exactly what selectLod would give (nothing), at the cost of one branch.
  if (!any && trunkTooSmall(i, view, factor)) return false;
  const size_t n = tree.skeleton.branches.size();
  tree.mustKeep.resize(any ? n : 0);
  for (size_t b = 0; b < tree.mustKeep.size(); ++b) {
    const int d = tree.skeleton.branches[b].depth;
    tree.mustKeep[b] = d < kDepthCount ? keepDepth[d] : 0;
  }
  selectLod(tree.skeleton, tree.frames, tree.scale, view, factor, settings.lod, tree.mustKeep, tree.lod, tree.drawn);
  // What the mesher will write, counted once here: the budget's count and the mesh layout both use it.
  tree.meshSize = meshCounts(tree.skeleton, tree.lod, tree.drawn);
  tree.ranksDrawn = 0;
  for (const BranchIndex b : tree.drawn) tree.ranksDrawn = std::max(tree.ranksDrawn, lodLeavesDrawn(tree.skeleton, tree.lod, b));
  return true;
}

void ForestImpl::clearMeshed() {
  for (const uint32_t i : meshed) cull[i].meshed = 0;
  meshed.clear();
}

template <class Meshed>
void ForestImpl::listMeshed(const LodView& view, Meshed keep) {
  // `meshed` and the trees' flags: the animated trees (every tree, unculled) that keep(i) keeps, in tree order.
  for (const uint32_t i : view.cull ? std::span<const uint32_t>(active) : std::span<const uint32_t>(all)) {
    if (!trees[i].resident || !keep(i)) continue;
    cull[i].meshed = 1;
    meshed.push_back(i);
  }
}

void ForestImpl::selectTrees(const LodView& view, float factor) {
  lodFactor = factor;
  clearMeshed();
  const std::span<const uint32_t> list = view.cull ? std::span<const uint32_t>(active) : std::span<const uint32_t>(all);
  forEach(list, [&](size_t i, unsigned) { cull[i].meshed = selectTree(i, view, factor) ? 1 : 0; });
  listMeshed(view, [&](uint32_t i) { return cull[i].meshed != 0; });
}

void ForestImpl::selectWithBudget(const LodView& view, LodBudget& budget) {
  // Count-and-correct passes on this frame's view: each budget update also measures the slope of C(G) on
  // the view being drawn, so trees entering the view are corrected before they are drawn rather than a
  // frame later. A selection within kRedrawTolerance of the target is drawn as it is (G still moves for
  // the next frame): a walk then selects about once a frame, not twice.
  constexpr int kBudgetPasses = 3;
  constexpr double kRedrawTolerance = 0.05;
  auto predictedTriangles = [&] {
    size_t n = 0;
    for (const uint32_t i : meshed) n += (trees[i].meshSize.barkIndices + trees[i].meshSize.leafIndices) / 3;
    return n;
  };
  if (bounded() && budget.lastFactor == 0.0f) {
    // Bounded by the view, the first frame holds the budget too (its mesh buffers are sized for the budget, not
    // for the count at G = 1): G is solved on this frame's counts before anything is written, secant steps
    // in log G and log C (as GpuForest::prepare), up to eight selections; the last one is drawn.
    double g = budget.factor, lastG = 0, lastC = 0;
    for (int pass = 0; pass < 8; ++pass) {
      selectTrees(view, static_cast<float>(g));
      const size_t count = predictedTriangles();
      const double c = static_cast<double>(std::max<size_t>(count, 1));
      const double ratio = static_cast<double>(budget.targetTriangles) / c;
      budget.factor = budget.lastFactor = static_cast<float>(g);
      budget.lastTriangles = count;
      if (std::fabs(1.0 / ratio - 1.0) <= 0.03) return;
      double slope = 1.0;
      if (lastG > 0.0 && std::fabs(std::log(g / lastG)) > 1e-3) {
        slope = std::clamp(std::log(c / lastC) / std::log(g / lastG), 0.25, 2.5);
        budget.slope = static_cast<float>(slope);
      }
      lastG = g, lastC = c;
      g = std::clamp(g * std::pow(ratio, 1.0 / slope), static_cast<double>(budget.minFactor),
                     static_cast<double>(budget.maxFactor));
      if (g == lastG || pass == 7) return;
    }
    return;
  }
  for (int pass = 0; pass < kBudgetPasses; ++pass) {
    const float factor = budget.factor;
    selectTrees(view, factor);
    const size_t predicted = predictedTriangles();
    const double error = std::fabs(static_cast<double>(predicted) / static_cast<double>(budget.targetTriangles) - 1.0);
    if (budget.update(predicted) == factor || error <= kRedrawTolerance) break;  // draw this selection
    if (pass + 1 == kBudgetPasses) selectTrees(view, budget.factor);
  }
}

void ForestImpl::meshTrees(const LodView& view, const MeshDetail* detail, Mesh& out) {
  // With a detail: culling only, every visible tree at that detail. Without: what selectTrees chose and
  // counted. Then each tree's place in `out`, in tree order, and (in parallel) every tree writes its own
  // range, so the bytes are those of appending tree by tree.
  if (detail != nullptr) {
    lodFactor = 0.0f;
    clearMeshed();
    listMeshed(view, [&](uint32_t i) {
      return !view.cull || sphereVisible(view, cull[i].bounds.center, cull[i].bounds.radius);
    });
    forEach(meshed, [&](size_t i, unsigned) {
      trees[i].meshSize = meshCounts(trees[i].skeleton, *detail);
      trees[i].ranksDrawn = 0xFFFFFFFFu;  // every rank is tested against the detail's density
    });
  }
  MeshCounts at{out.bark.vertices.size(), out.bark.indices.size(), out.leaves.vertices.size(),
                out.leaves.indices.size()};
  draws.clear();
  for (const uint32_t i : meshed) {
    TreeRuntime& t = trees[i];
    const MeshCounts& n = t.meshSize;
    t.meshAt = at;
    draws.push_back(TreeDraw{TreeId{i}, {at.barkVertices, n.barkVertices}, {at.barkIndices, n.barkIndices},
                             {at.leafVertices, n.leafVertices}, {at.leafIndices, n.leafIndices}, lodFactor});
    at.barkVertices += n.barkVertices, at.barkIndices += n.barkIndices;
    at.leafVertices += n.leafVertices, at.leafIndices += n.leafIndices;
  }
  const bool boundLeaves = leafArraysBounded();
  if (boundLeaves) {
    boundLeafCaches();
    if (detail != nullptr) boundLeafArrays();
  }
  out.bark.resizeForWrite(at.barkVertices, at.barkIndices);
  out.leaves.resizeForWrite(at.leafVertices, at.leafIndices);
  // Heaviest first; a tree that builds its leaf cache or Leaf array first weighs that too (prepareCost).
  auto cost = [&](uint32_t i) {
    const TreeRuntime& t = trees[i];
    return t.meshSize.barkIndices + t.meshSize.leafIndices + (t.prepare != 0 ? t.prepareCost : 0);
  };
  forEach(heaviestFirst(meshed, cost), [&](size_t i, unsigned) {
    TreeRuntime& t = trees[i];
    if (t.prepare != 0) prepareLeaves(t);
    if (detail != nullptr) {
      writeMesh(t.skeleton, t.frames, t.scale, *detail, t.leaves, t.meshAt, out);
    } else {
      writeMesh(t.skeleton, t.frames, t.scale, t.lod, t.drawn, leafSourceOf(t), t.meshAt, out);
    }
  });
  if (boundLeaves) {
    for (size_t i = 0; i < trees.size(); ++i) {
      TreeRuntime& t = trees[i];
      if (cull[i].resident == 0) continue;
      if (t.leafArrayHeld == frame) continue;  // a caller reads it this frame (Forest::restoreLeafArrays)
      // The LOD form read no Leaf array; the uniform detail keeps those of the meshed trees its caches do not cover.
      const bool read = detail != nullptr && cull[i].meshed != 0 && !leavesCovered(t);
      if (t.resident && !t.leafArrayDropped && !read) dropLeafArray(t);
    }
  }
}

ForestMemory ForestImpl::memoryUse() const {
  // Capacities of every buffer the forest owns, by kind (tests/core/forest_memory_test.cpp checks them against
  // the bytes the heap handed out).
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  ForestMemory m;
  m.trees = trees.size();
  m.other = sizeof(ForestImpl) + bytes(trees) + bytes(active) + bytes(meshed) + bytes(order) + bytes(all) +
            bytes(draws) + bytes(store.entries()) + bytes(scratch) + bytes(centers) + bytes(building) + bytes(heads) + bytes(lru) +
            bytes(ahead) + bytes(jobsList) + bytes(speciesBranches) + bytes(speciesBytes);
  m.other += bytes(leafPool);
  for (const std::vector<Leaf>& v : leafPool) m.skeletons += bytes(v);
  m.animation = bytes(cull);
  for (const AnimationScratch& a : scratch) {
    m.other += bytes(a.active) + bytes(a.stepCenters) + bytes(a.motion) + bytes(a.stepMotion) + bytes(a.state) +
               bytes(a.physical) + bytes(a.childStiffness) + bytes(a.physics.frames) + bytes(a.physics.axes) + bytes(a.physics.constants) +
               bytes(a.physics.jointTorque) + bytes(a.physics.targetJointTorque) + bytes(a.physics.targetAccel) +
               bytes(a.physics.angularAccel);
  }
  m.other += bytes(desc.trees) + bytes(desc.winds) + bytes(desc.species);
  for (const WindPrimitive& w : desc.winds) m.other += bytes(w.trajectory.keys);
  for (const TreeRuntime& t : trees) {
    m.residentTrees += t.resident ? 1 : 0;
    m.builtTrees += t.built ? 1 : 0;
    m.leafCachedTrees += t.leafCached ? 1 : 0;
    m.skeletons += bytes(t.skeleton.branches) + bytes(t.skeleton.leaves) + bytes(t.spareLeaves) + bytes(t.rest.gainFirst) +
                   bytes(t.rest.gainSecond) + bytes(t.rest.ground) + bytes(t.rest.area) + bytes(t.insertions.point) +
                   bytes(t.insertions.rotation) + bytes(t.insertions.restAngles) + bytes(t.insertions.restLocal) +
                   bytes(t.reach);
    m.leafCaches += bytes(t.leaves.leaves) + bytes(t.leaves.head) + bytes(t.leaves.tail);
    m.animation += bytes(t.pose.theta) + bytes(t.pose.phi) + bytes(t.frames) + bytes(t.store.entries());
    m.meshBuffers += bytes(t.lod) + bytes(t.drawn) + bytes(t.mustKeep);
  }
  return m;
}

// --- Forest: the public face, forwarding to its ForestImpl. ---

Forest::Forest() : impl_(std::make_unique<ForestImpl>()) {}
Forest::Forest(const ForestDesc& desc, const ForestSettings& settings) : Forest() {
  impl_->settings = settings;
  impl_->setDesc(desc);
}
Forest::~Forest() = default;
Forest::Forest(Forest&&) noexcept = default;
Forest& Forest::operator=(Forest&&) noexcept = default;

void Forest::setDesc(const ForestDesc& desc) { impl_->setDesc(desc); }
const ForestDesc& Forest::desc() const { return impl_->desc; }
ForestSettings& Forest::settings() { return impl_->settings; }
const ForestSettings& Forest::settings() const { return impl_->settings; }
AnimationMode Forest::animationMode() const { return impl_->desc.animationMode; }
void Forest::setAnimationMode(AnimationMode mode) { impl_->desc.animationMode = mode; }
void Forest::setIntegrator(Integrator integrator) { impl_->settings.params.integrator = integrator; }

TreeId Forest::addTree(const TreeInstance& tree) {
  impl_->desc.trees.push_back(tree);
  impl_->syncTrees();
  return TreeId{static_cast<uint32_t>(impl_->trees.size() - 1)};
}

void Forest::removeTree(TreeId t) {
  if (t.value >= impl_->trees.size()) return;
  impl_->desc.trees.erase(impl_->desc.trees.begin() + t.value);
  impl_->syncTrees();
}

void Forest::moveTree(TreeId t, const Transform& transform) {
  if (t.value >= impl_->trees.size()) return;
  impl_->desc.trees[t.value].transform = transform;
  impl_->syncTrees();
}

void Forest::update(double time, double dt, const LodView& view) { impl_->update(time, dt, view); }

size_t Forest::appendMesh(const LodView& view, const MeshPolicy& policy, Mesh& out, MeshTimings* timings) {
  using Clock = std::chrono::steady_clock;
  const size_t first = out.triangleCount();
  const auto t0 = Clock::now();
  const MeshDetail* detail = std::get_if<MeshDetail>(&policy);
  if (const float* factor = std::get_if<float>(&policy)) impl_->selectTrees(view, *factor);
  if (LodBudget* const* budget = std::get_if<LodBudget*>(&policy)) impl_->selectWithBudget(view, **budget);
  const auto t1 = Clock::now();
  impl_->meshTrees(view, detail, out);
  if (timings != nullptr) {
    timings->selectMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    timings->writeMs = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
  }
  return out.triangleCount() - first;
}

void Forest::setJobSystem(JobSystem* jobs) {
  impl_->jobs = jobs;
  impl_->scratch.resize(jobs != nullptr ? jobs->threadCount() : 1);
  impl_->reserveScratches();
}

size_t Forest::treeCount() const { return impl_->trees.size(); }
const Skeleton& Forest::skeleton(TreeId t) const {
  // A reduced tree may keep its branches (ForestImpl::boundCompact): still none to its callers.
  static const Skeleton kNone;
  const ForestImpl::TreeRuntime& tree = impl_->trees[t.value];
  return tree.resident ? tree.skeleton : kNone;
}
const Pose& Forest::pose(TreeId t) const { return impl_->trees[t.value].pose; }
std::span<const BranchFrame> Forest::frames(TreeId t) const { return impl_->trees[t.value].frames; }
float Forest::scale(TreeId t) const { return impl_->trees[t.value].scale; }
const LeafCache& Forest::leafCache(TreeId t) const { return impl_->trees[t.value].leaves; }
LeafSource Forest::leafSource(TreeId t) const {
  const ForestImpl::TreeRuntime& tree = impl_->trees[t.value];
  return ForestImpl::leafSourceOf(tree);
}
const Transform& Forest::transform(TreeId t) const { return impl_->trees[t.value].instance.transform; }
BoundingSphere Forest::bounds(TreeId t) const { return impl_->cull[t.value].bounds; }
const TreeAnimation& Forest::animation(TreeId t) const { return impl_->trees[t.value].animation; }
BranchMode Forest::branchMode(TreeId t, BranchIndex b) const { return impl_->branchMode(t, b); }
float Forest::branchBlend(TreeId t, BranchIndex b) const { return impl_->branchBlend(t, b); }

bool Forest::grab(TreeId t, BranchIndex b, glm::vec3 target) { return impl_->grab(t, b, target); }
bool Forest::pull(TreeId t, BranchIndex b, glm::vec3 force) { return impl_->pull(t, b, force); }
void Forest::moveGrab(glm::vec3 target) { impl_->moveGrab(target); }
void Forest::release() { impl_->release(); }
std::optional<TreeId> Forest::grabbedTree() const { return impl_->grabbed; }

const PhysicalStore& Forest::physicalStore() const { return impl_->store; }
uint64_t Forest::evaluatedJoints() const { return impl_->evaluatedJoints; }
uint64_t Forest::physicsSteps() const { return impl_->physicsSteps; }
ForestState Forest::saveState() const { return impl_->saveState(); }
void Forest::restoreState(const ForestState& state) { impl_->restoreState(state); }

ForestMemory Forest::memoryUse() const { return impl_->memoryUse(); }
bool Forest::treeResident(TreeId t) const { return impl_->trees[t.value].resident; }
void Forest::makeResident(TreeId t) {
  if (t.value >= impl_->trees.size()) return;
  impl_->trees[t.value].keptFor = impl_->frame + 1;  // the next update does not reduce it (boundIdle)
  if (impl_->trees[t.value].resident) return;
  impl_->makeResident(t.value);
  impl_->reserveScratches();
}
ForestBuildStats Forest::buildStats() const { return impl_->stats; }
void ForestImpl::readLeaves(std::span<const uint32_t> list, std::span<const uint32_t> ranks) {
  // Forest::prepareLeaves and restoreLeafArrays (no ranks: every tree reads its Leaf array).
  if (!bounded()) return;  // every tree keeps its Leaf array
  building.clear();
  heads.clear();
  for (size_t k = 0; k < list.size(); ++k) {
    const uint32_t i = list[k];
    if (i >= trees.size() || !trees[i].resident) continue;
    TreeRuntime& t = trees[i];
    if (k < ranks.size()) {
      // Read through leafSource: what the cache lacks is generated, so only a head is ever built here.
      const bool head = ranks[k] <= LeafCache::kHeadRanks;
      if (t.leafCached && (!t.leafHeadOnly || head)) {  // its cache holds what the caller reads
        t.leavesUsed = frame;
        continue;
      }
      if (head && !settings.regenerateEveryFrame) {
        t.leavesUsed = frame;
        heads.push_back(i);
      }
      continue;
    }
    t.leafArrayUsed = t.leafArrayHeld = frame;  // read this frame: kept until the update after next at least
    if (t.leafArrayDropped) {
      building.push_back(i);
      lendLeaves(t, skeletonLeafCount(t.skeleton));
    }
  }
  stats.leafArrays += building.size();
  stats.leafCaches += heads.size();
  forEach(building, [&](size_t i, unsigned) { restoreLeafArray(trees[i]); });
  forEach(heads, [&](size_t i, unsigned) {
    TreeRuntime& t = trees[i];
    t.leaves = LeafCache{};
    markCached(t, true);
    buildLeafCache(t);
  });
  if (!heads.empty()) releaseLeafCaches();
}
void Forest::prepareLeaves(std::span<const uint32_t> trees, std::span<const uint32_t> ranks) {
  impl_->readLeaves(trees, ranks.first(std::min(ranks.size(), trees.size())));
}
void Forest::restoreLeafArrays(std::span<const uint32_t> trees) { impl_->readLeaves(trees, {}); }
size_t Forest::animatedTrees() const { return impl_->animatedTrees; }
size_t Forest::meshedTrees() const { return impl_->meshed.size(); }
std::span<const TreeDraw> Forest::drawnTrees() const { return impl_->draws; }
std::span<const uint32_t> Forest::animatedTreeList() const { return impl_->active; }
bool Forest::treeAnimated(TreeId t) const { return impl_->cull[t.value].updated != 0; }
std::span<const BranchLod> Forest::branchLod(TreeId t) const {
  const ForestImpl& f = *impl_;
  return f.cull[t.value].meshed != 0 ? std::span<const BranchLod>(f.trees[t.value].lod) : std::span<const BranchLod>();
}

}  // namespace seedwood::core
