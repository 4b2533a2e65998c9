// The GPU path of a Forest (docs/gpu-path.md): rest meshes with a hysteresis on their LOD, palettes per frame.
#include "forest/gpu_forest.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <glm/geometric.hpp>

#include "animation/animate_tree.h"
#include "lod/leaf_thinning.h"
#include "lod/select_lod.h"
#include "mesh/build_mesh.h"
#include "parallel/job_system.h"

namespace seedwood::core {
namespace {

constexpr uint8_t kBuild = 0, kKeep = 1, kDefer = 2;  // what the build does with a stale tree of the drawn pass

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
  for (const uint32_t i : held_) bytes += trees_[i].rest.capacityBytes() + trees_[i].packed.capacityBytes();
  return bytes + staging_.capacityBytes();
}

size_t GpuForest::scratchBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  size_t n = bytes(trees_) + bytes(scratch_) + bytes(drawn_) + bytes(rebuiltList_) + bytes(deferredList_) +
             bytes(toBuild_) + bytes(ranks_) + bytes(counted_) + bytes(moved_) + bytes(order_) + bytes(palette_) + bytes(builds_) +
             bytes(ranges_) + bytes(rangeJobs_) + bytes(held_) + bytes(idle_);
  for (const auto& r : ranges_) n += bytes(r);
  for (const Pass* p : {&pass_, &best_}) {
    n += bytes(p->drawn) + bytes(p->stale) + bytes(p->selections) + bytes(p->action) + bytes(p->vertices);
    for (const Selection& sel : p->selections) n += bytes(sel.lod) + bytes(sel.drawn);
  }
  for (const Scratch& sc : scratch_) n += bytes(sc.mustKeep);
  return n;
}

void GpuForest::listDrawn(const Forest& forest, const LodView& view, float factor, std::vector<uint32_t>& out) const {
  // Over the trees the last update animated (a list in tree order), not every tree of the forest.
  out.clear();
  for (const uint32_t i : forest.animatedTreeList()) {
    const TreeId t{i};
    if (forest.skeleton(t).branches.empty()) continue;
    const BoundingSphere b = forest.bounds(t);
    if (!sphereVisible(view, b.center, b.radius)) continue;
    // A tree whose trunk LOD drops is not drawn (exactly what selectLod gives), unless it has pinned depths.
    if (pinnedDepths(forest.animation(t)) == 0 &&
        trunkDropped(forest.skeleton(t), forest.frames(t), forest.scale(t), view, factor, forest.settings().lod)) {
      continue;
    }
    out.push_back(i);
  }
}

void GpuForest::select(const Forest& forest, size_t i, const LodView& view, float factor, Scratch& scratch,
                       Selection& out) const {
  const TreeId t{static_cast<uint32_t>(i)};
  const Skeleton& s = forest.skeleton(t);
  const uint32_t pins = pinnedDepths(forest.animation(t));
  scratch.mustKeep.resize(pins != 0 ? s.branches.size() : 0);
  for (size_t b = 0; b < scratch.mustKeep.size(); ++b) scratch.mustKeep[b] = (pins >> s.branches[b].depth) & 1u;
  selectLod(s, forest.frames(t), forest.scale(t), view, factor, forest.settings().lod, scratch.mustKeep, out.lod,
            out.drawn);
}

bool GpuForest::fresh(const Forest& forest, uint32_t i, const LodView& view, float factor) const {
  // Whether tree i's rest mesh is kept at G = factor: built for this skeleton with bones and pins enough and
  // its projected scale within the hysteresis of the one it was built at.
  const TreeId t{i};
  const Tree& tree = trees_[i];
  if (tree.builtKey <= 0.0f) return false;
  const Skeleton& s = forest.skeleton(t);
  const float h = std::max(settings_.hysteresis, 1.0f);
  const float key = projectedScale(forest, t, view, factor);
  if (!(key <= tree.builtKey * h && key * h >= tree.builtKey)) return false;
  const uint32_t bones = boneCountFor(s, forest.animation(t).restFrom);
  return tree.rest.restFrames.size() == s.branches.size() && tree.rest.boneOf.size() == s.branches.size() &&
         bones <= tree.rest.boneCount && pinnedDepths(forest.animation(t)) == tree.builtPins &&
         tree.rest.scale == forest.scale(t);
}

size_t GpuForest::predictAt(const Forest& forest, const LodView& view, float factor) {
  // The triangles this frame draws at G = factor: a kept rest mesh its own, a stale tree what a selection at G
  // gives (its rest mesh is rebuilt at G from that same selection, kept if it draws the same, or deferred within
  // the rebuild allowance: then its own). The pass keeps its lists and selections: the pass drawn needs no
  // second selection.
  Pass& p = pass_;
  p.factor = factor;
  listDrawn(forest, view, factor, p.drawn);
  p.stale.clear();
  size_t total = 0;
  for (const uint32_t i : p.drawn) {
    if (fresh(forest, i, view, factor)) {
      total += trees_[i].rest.triangleCount();
    } else {
      p.stale.push_back(i);
    }
  }
  const size_t n = p.stale.size();
  if (p.selections.size() < n) p.selections.resize(n);
  p.action.resize(n);
  p.vertices.resize(n);
  counted_.resize(n);
  moved_.resize(n);
  const float h = std::max(settings_.hysteresis, 1.0f);
  const float mustMove = 2.0f * std::log(h);
  parallelFor(jobs_, n, [&](size_t k, unsigned thread) {
    const uint32_t i = p.stale[k];
    const TreeId t{i};
    Selection& sel = p.selections[k];
    select(forest, i, view, factor, scratch_[thread], sel);
    const Skeleton& s = forest.skeleton(t);
    const MeshCounts c = meshCounts(s, sel.lod, sel.drawn);
    counted_[k] = (c.barkIndices + c.leafIndices) / 3;
    p.vertices[k] = c.barkVertices + c.leafVertices;
    const Tree& tree = trees_[i];
    const bool valid = tree.builtKey > 0.0f && tree.rest.restFrames.size() == s.branches.size() &&
                       tree.rest.boneOf.size() == s.branches.size() &&
                       boneCountFor(s, forest.animation(t).restFrom) <= tree.rest.boneCount &&
                       pinnedDepths(forest.animation(t)) == tree.builtPins && tree.rest.scale == forest.scale(t);
    p.action[k] = valid && sameDrawing(s, tree.rest, sel.lod, settings_.scaleTolerance) ? kKeep : kBuild;
    const float moved = valid ? std::fabs(std::log(projectedScale(forest, t, view, factor) / tree.builtKey)) : -1.0f;
    moved_[k] = moved >= mustMove ? -1.0f : moved;
  });
  if (settings_.rebuildTriangles > 0) {
    // The allowance: builds that must happen first, then the optional ones, most moved first (at least one).
    size_t spent = 0;
    order_.clear();
    for (size_t k = 0; k < n; ++k) {
      if (p.action[k] != kBuild) continue;
      if (moved_[k] < 0.0f) {
        spent += counted_[k];
      } else {
        order_.push_back(static_cast<uint32_t>(k));
      }
    }
    std::sort(order_.begin(), order_.end(), [&](uint32_t a, uint32_t b) {
      return moved_[a] != moved_[b] ? moved_[a] > moved_[b] : a < b;
    });
    for (size_t r = 0; r < order_.size(); ++r) {
      const uint32_t k = order_[r];
      if (r == 0 || spent + counted_[k] <= settings_.rebuildTriangles) {
        spent += counted_[k];
      } else {
        p.action[k] = kDefer;
        counted_[k] = trees_[p.stale[k]].rest.triangleCount();
      }
    }
  }
  for (const size_t c : counted_) total += c;
  return total;
}

void GpuForest::solveBudget(const Forest& forest, const LodView& view, LodBudget& budget) {
  // G is solved on this frame's predicted count (predictAt: the hysteresis included) before any rest mesh is
  // built: secant steps in log G and log C, safeguarded by the bracket of counts below and above the target
  // (kept rest meshes make C(G) a staircase, whose local slope can be near 0 or steep), up to eight counts on
  // the first frame and four on the others (where the last frame's G is usually within the tolerance at once);
  // the count nearest the target is drawn. Rest meshes follow G only past the hysteresis, so a feedback on the
  // drawn count alone lagged the budget (a forest drawing 24,600 triangles at a 40,000 target).
  const int passes = budgetStarted_ ? 4 : 8;
  const double tolerance = budgetStarted_ ? 0.05 : 0.03;
  const double target = static_cast<double>(std::max<size_t>(budget.targetTriangles, 1));
  const double minG = budget.minFactor, maxG = budget.maxFactor;
  double g = std::clamp(static_cast<double>(budget.factor), minG, maxG);
  double lo = 0, cLo = 0, hi = 0, cHi = 0;  // bracket: C(lo) < target < C(hi) (0: none yet)
  double best = g, bestError = 1e300;
  size_t bestCount = 0;
  for (int pass = 0; pass < passes; ++pass) {
    const size_t count = predictAt(forest, view, static_cast<float>(g));
    const double c = static_cast<double>(std::max<size_t>(count, 1));
    const double error = std::fabs(std::log(c / target));
    if (error < bestError) {
      best = g, bestError = error, bestCount = count;
      best_.swap(pass_);  // keep this pass's lists and selections for the build
    }
    if (std::fabs(c / target - 1.0) <= tolerance) break;
    if (c < target) {
      lo = g, cLo = c;
    } else {
      hi = g, cHi = c;
    }
    double next;
    if (lo > 0.0 && hi > 0.0) {
      const double slope = std::log(cHi / cLo) / std::log(hi / lo);
      next = slope > 1e-3 ? lo * std::pow(target / cLo, 1.0 / slope) : std::sqrt(lo * hi);
      // Within the bracket, away from its ends; else its geometric middle.
      if (!(next > lo * 1.0001 && next < hi * 0.9999)) next = std::sqrt(lo * hi);
    } else {
      next = g * (target / c);  // no bracket yet: slope 1 (C ∝ G, about what a forest's count does)
    }
    next = std::clamp(next, minG, maxG);
    if (next == g) break;
    g = next;
  }
  pass_.swap(best_);  // the pass drawn
  budget.factor = budget.lastFactor = static_cast<float>(best);
  budget.lastTriangles = bestCount;
  budgetStarted_ = true;
}

size_t GpuForest::run(const Forest& forest, Forest* leaves, const LodView& view, float factor, LodBudget* budget) {
  const size_t n = forest.treeCount();
  if (trees_.size() != n) {
    trees_.clear();  // a new forest: nothing of the old one is kept
    trees_.resize(n);
    held_.clear();
  }
  scratch_.resize(jobs_ != nullptr ? jobs_->threadCount() : 1);
  if (budget != nullptr) {
    solveBudget(forest, view, *budget);
    factor = budget->factor;
  } else {
    predictAt(forest, view, factor);
  }
  drawn_.swap(pass_.drawn);

  // The stale rest meshes (never built, a new skeleton, more bones needed than built, other pinned depths, or
  // the projected scale moved past the hysteresis) from the selections the drawn pass counted.
  const std::span<const uint32_t> stale = pass_.stale;
  if (leaves != nullptr) {
    // Per tree built, the most leaf ranks a branch draws: a far tree drawing only the first ranks is built from
    // the head of its leaf cache, not its whole Leaf array (Forest::prepareLeaves).
    toBuild_.clear();
    ranks_.clear();
    for (size_t k = 0; k < stale.size(); ++k) {
      if (pass_.action[k] == kBuild) toBuild_.push_back(stale[k]), ranks_.push_back(static_cast<uint32_t>(k));
    }
    parallelFor(jobs_, ranks_.size(), [&](size_t j, unsigned) {
      const size_t k = ranks_[j];
      const Skeleton& s = forest.skeleton(TreeId{stale[k]});
      uint32_t most = 0;
      for (const BranchIndex b : pass_.selections[k].drawn) most = std::max(most, lodLeavesDrawn(s, pass_.selections[k].lod, b));
      ranks_[j] = most;
    });
    leaves->prepareLeaves(toBuild_, ranks_);
  }
  // Keeps and deferrals; then the builds in two steps: per tree its frames, LOD, bones and buffers and its cut
  // into ranges of about kRangeVertices vertices (prefix sums of counts: the same ranges, hence the same bytes,
  // for any thread count), then every range of every tree as one job, so that a near tree at full detail is
  // written by every thread instead of one.
  builds_.clear();
  rebuiltList_.clear();
  deferredList_.clear();
  for (size_t k = 0; k < stale.size(); ++k) {
    const uint32_t i = stale[k];
    Tree& tree = trees_[i];
    if (pass_.action[k] == kDefer) {
      deferredList_.push_back(i);  // drawn as it is this frame, rebuilt on a later one
    } else if (pass_.action[k] == kKeep) {
      tree.builtKey = projectedScale(forest, TreeId{i}, view, factor);  // the same drawing: keep the rest mesh
    } else {
      builds_.push_back(static_cast<uint32_t>(k));
      rebuiltList_.push_back(i);
    }
  }
  // The float vertices of the largest build are written into buffers kept from one frame to the next (they are
  // released once packed, unless kept): a near tree's rebuild then writes into memory it has, instead of
  // megabytes of new pages (this VM's page faults are expensive: docs/gpu-path.md).
  const bool stage = !settings_.keepFloatVertices;
  staged_ = kNotStaged;
  for (size_t j = 0; stage && j < builds_.size() && staged_ == kNotStaged; ++j) {
    if (pass_.vertices[builds_[j]] >= kStageVertices) staged_ = j;
  }
  if (staged_ != kNotStaged) swapRestVertices(trees_[stale[builds_[staged_]]].rest, staging_);
  stagingIdle_ = staged_ != kNotStaged ? 0 : stagingIdle_ + 1;
  if (stagingIdle_ > kStagingFrames) core::releaseRestVertices(staging_);
  if (ranges_.size() < builds_.size()) ranges_.resize(builds_.size());
  parallelFor(jobs_, builds_.size(), [&](size_t j, unsigned) {
    const size_t k = builds_[j];
    const TreeId t{stale[k]};
    const Selection& sel = pass_.selections[k];
    const Skeleton& s = forest.skeleton(t);
    Tree& tree = trees_[t.value];
    beginRestMesh(s, forest.scale(t), sel.lod, sel.drawn, boneCountFor(s, forest.animation(t).restFrom), tree.rest,
                  RestMeshBuffers{settings_.keepFloatVertices, j == staged_});
    splitRestMesh(s, tree.rest, sel.drawn, kRangeVertices, ranges_[j]);
  });
  rangeJobs_.clear();
  for (size_t j = 0; j < builds_.size(); ++j) {
    for (size_t r = 0; r < ranges_[j].size(); ++r) rangeJobs_.emplace_back(static_cast<uint32_t>(j), static_cast<uint32_t>(r));
  }
  parallelFor(jobs_, rangeJobs_.size(), [&](size_t q, unsigned) {
    const auto [j, r] = rangeJobs_[q];
    const size_t k = builds_[j];
    const TreeId t{stale[k]};
    writeRestMesh(forest.skeleton(t), pass_.selections[k].drawn, ranges_[j][r], forest.leafSource(t),
                  trees_[t.value].rest);
  });
  // The compact form a renderer uploads (its box and buffers per tree, then the same ranges as jobs), then
  // (unless kept) the float vertices freed or given back to their buffer.
  parallelFor(jobs_, builds_.size(), [&](size_t j, unsigned) {
    Tree& tree = trees_[stale[builds_[j]]];
    beginPackRestMesh(tree.rest, tree.packed);
  });
  parallelFor(jobs_, rangeJobs_.size(), [&](size_t q, unsigned) {
    const auto [j, r] = rangeJobs_[q];
    Tree& tree = trees_[stale[builds_[j]]];
    const std::vector<RestMeshRange>& cut = ranges_[j];
    packRestMeshRange(tree.rest, cut[r].at, r + 1 < cut.size() ? cut[r + 1].at : tree.rest.counts, tree.packed);
  });
  if (stage) {
    for (size_t j = 0; j < builds_.size(); ++j) {
      RestMesh& rest = trees_[stale[builds_[j]]].rest;
      if (j == staged_) swapRestVertices(rest, staging_);
      core::releaseRestVertices(rest);
    }
  }
  for (const uint32_t k : builds_) {
    const uint32_t i = stale[k];
    const TreeId t{i};
    Tree& tree = trees_[i];
    tree.builtKey = projectedScale(forest, t, view, factor);
    tree.builtPins = pinnedDepths(forest.animation(t));
    ++tree.version;
    tree.bytes = tree.rest.capacityBytes() + tree.packed.capacityBytes();
    if (tree.held == 0) held_.push_back(i), tree.held = 1;
  }
  rebuiltVertices_ = rebuiltIndices_ = 0;
  for (const uint32_t i : rebuiltList_) {
    const MeshCounts& c = trees_[i].rest.counts;
    rebuiltVertices_ += c.barkVertices + c.leafVertices;
    rebuiltIndices_ += c.barkIndices + c.leafIndices;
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
  ++frame_;
  for (const uint32_t i : drawn_) trees_[i].lastDrawn = frame_;
  dropIdle();
  return triangles;
}

void GpuForest::dropIdle() {
  // The rest meshes of trees not drawn this frame, least recently drawn first (then by tree), dropped until
  // they hold at most idleRestBytes; a tree drawn again is rebuilt from its selection (the same bytes).
  idle_.clear();
  size_t bytes = 0;
  for (const uint32_t i : held_) {
    if (trees_[i].lastDrawn != frame_) idle_.push_back(i), bytes += trees_[i].bytes;
  }
  if (bytes <= settings_.idleRestBytes) return;
  std::sort(idle_.begin(), idle_.end(), [&](uint32_t a, uint32_t b) {
    return trees_[a].lastDrawn != trees_[b].lastDrawn ? trees_[a].lastDrawn < trees_[b].lastDrawn : a < b;
  });
  for (const uint32_t i : idle_) {
    if (bytes <= settings_.idleRestBytes) break;
    Tree& tree = trees_[i];
    bytes -= tree.bytes;
    tree.rest = RestMesh{};
    tree.packed = PackedRestMesh{};
    tree.builtKey = 0;
    tree.bytes = 0;
    tree.held = 0;
  }
  held_.erase(std::remove_if(held_.begin(), held_.end(), [&](uint32_t i) { return trees_[i].held == 0; }), held_.end());
}

void GpuForest::releaseRestVertices(TreeId t) {
  if (t.value >= trees_.size()) return;
  Tree& tree = trees_[t.value];
  core::releaseRestVertices(tree.rest);
  tree.packed = PackedRestMesh{};
  tree.bytes = tree.rest.capacityBytes();
}

size_t GpuForest::prepare(Forest& forest, const LodView& view, LodBudget& budget) {
  return run(forest, &forest, view, budget.factor, &budget);
}

size_t GpuForest::prepare(Forest& forest, const LodView& view, float globalFactor) {
  return run(forest, &forest, view, globalFactor, nullptr);
}

size_t GpuForest::prepare(const Forest& forest, const LodView& view, LodBudget& budget) {
  return run(forest, nullptr, view, budget.factor, &budget);
}

size_t GpuForest::prepare(const Forest& forest, const LodView& view, float globalFactor) {
  return run(forest, nullptr, view, globalFactor, nullptr);
}

}  // namespace seedwood::core
