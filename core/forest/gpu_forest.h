#pragma once
/// The GPU path of a Forest (docs/gpu-path.md): per visible tree a rest mesh (mesh/rest_mesh.h), rebuilt only
/// when its level of detail has moved by more than a hysteresis step, and per frame a branch palette
/// (mesh/branch_palette.h) for a vertex shader to bend it. Replaces Forest's per-frame meshing: the CPU
/// writes a few entries per animated branch instead of every vertex. Same output for any thread count.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "forest/forest.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "mesh/branch_palette.h"
#include "mesh/packed_rest_mesh.h"
#include "mesh/rest_mesh.h"

namespace seedwood::core {

class JobSystem;

/// Settings of the GPU path.
struct GpuForestSettings {
  /// A tree's LOD is selected again when its projected scale (G κ scale / distance) has changed by more than
  /// this ratio since its rest mesh was built, either way (> 1) ...
  float hysteresis = 1.3f;
  /// ... and its rest mesh is rebuilt only if that selection differs: other segment counts or leaves drawn, or a
  /// branch scale (σ) moved by more than this. Otherwise the rest mesh is kept (a near tree at full detail
  /// stays as it is while the camera walks up to it).
  float scaleTolerance = 0.05f;
  /// At most this many triangles of optional rest-mesh rebuilds per frame (0: no limit), to spread the cost of a
  /// walk over frames. Optional: a rest mesh valid for the tree (skeleton, bones, pinned depths) whose projected
  /// scale has moved past the hysteresis but within its square; it keeps drawing its current LOD (counted as it is
  /// by the budget) for another frame, the most moved rebuilt first and at least one a frame. Rest meshes never
  /// built, of another skeleton or pins, short of bones or moved past hysteresis² are always built.
  size_t rebuildTriangles = 0;
  /// At most this many bytes of CPU-side rest meshes (RestMesh::capacityBytes) of trees not drawn this frame:
  /// past it the least recently drawn are dropped (a tree drawn again is rebuilt from its selection, the same
  /// bytes). The drawn trees' rest meshes are not bounded by it. SIZE_MAX: keep every rest mesh ever built.
  size_t idleRestBytes = size_t{8} << 20;
  /// Whether a rest mesh keeps its float vertices (RestMesh::mesh with its leaf quads, barkBranch, leaves: the
  /// CPU mesher's format, for tests, exporters and poseRestMesh) next to its packed form (packedRestMesh: what a
  /// renderer uploads). Off: a drawn tree holds 20 bytes per bark vertex, 2 per index and 28 per leaf quad on
  /// the CPU instead of 40, 4 and 252 more, and its rebuilds write no float leaf quads (RestMeshBuffers).
  bool keepFloatVertices = false;
  bool operator==(const GpuForestSettings&) const = default;
};

/// Rest meshes and palettes of a forest's visible trees. Not copyable (large); one per Forest.
class GpuForest {
 public:
  GpuForest() = default;
  GpuForest(const GpuForest&) = delete;
  GpuForest& operator=(const GpuForest&) = delete;

  [[nodiscard]] GpuForestSettings& settings() { return settings_; }
  /// Forgets tree t's rest mesh (its skeleton changed): the next prepare rebuilds it and bumps its version.
  void invalidate(TreeId t) { if (t.value < trees_.size()) trees_[t.value].builtKey = 0; }
  /// Runs the per-tree work on `jobs` (not owned; null = the calling thread). Output independent of it.
  void setJobSystem(JobSystem* jobs) { jobs_ = jobs; }

  /// After forest.update(…, view): picks the visible trees, rebuilds the rest meshes whose LOD moved past the
  /// hysteresis (at the budget's G, solved every frame on this frame's predicted count before any mesh is
  /// built: kept rest meshes count as they are, stale trees as their selection at G) and writes every drawn
  /// tree's palette. Returns the triangles drawn. No allocation once warm, apart from rest meshes that grow.
  /// A forest bounded by the view (ForestSettings::memory) drops the Leaf arrays no consumer used lately, at
  /// its update: rebuilds read their leaves through Forest::leafSource (the ranks the tree's leaf cache lacks
  /// generated leaf by leaf, never a whole Leaf array), and this form gives a far tree drawing at most
  /// LeafCache::kHeadRanks ranks the head of its leaf cache first (Forest::prepareLeaves), so that its later
  /// rebuilds read them from there.
  size_t prepare(Forest& forest, const LodView& view, LodBudget& budget);
  /// The same at a fixed G.
  size_t prepare(Forest& forest, const LodView& view, float globalFactor);
  /// The forms on a const forest: the same rest meshes, the ranks no cache holds generated at every rebuild (no
  /// leaf-cache heads are built).
  size_t prepare(const Forest& forest, const LodView& view, LodBudget& budget);
  size_t prepare(const Forest& forest, const LodView& view, float globalFactor);

  /// The trees drawn this frame, in tree order.
  [[nodiscard]] std::span<const uint32_t> drawn() const { return drawn_; }
  /// Frees the CPU copy of tree t's rest-mesh vertices (packed and float), keeping what its palette and the
  /// hysteresis need: for a renderer that has uploaded them (after prepare, for the trees of rebuilt()). The
  /// tree keeps drawing; when its LOD moves it is rebuilt whole (a new restVersion).
  void releaseRestVertices(TreeId t);
  /// The rest mesh of a tree: its bones, frames, LOD and counts; its float vertices only with
  /// GpuForestSettings::keepFloatVertices (empty if never drawn, dropped while not drawn, or released).
  [[nodiscard]] const RestMesh& restMesh(TreeId t) const { return trees_[t.value].rest; }
  /// Its vertices in the compact format (packRestMesh of the float ones): what a renderer uploads.
  [[nodiscard]] const PackedRestMesh& packedRestMesh(TreeId t) const { return trees_[t.value].packed; }
  /// Incremented at every rebuild of the tree's rest mesh: a renderer re-uploads it when this changed.
  [[nodiscard]] uint32_t restVersion(TreeId t) const { return trees_[t.value].version; }
  /// Every drawn tree's palette, one after the other in drawn() order.
  [[nodiscard]] std::span<const PaletteEntry> palette() const { return palette_; }
  /// Where tree t's palette starts in palette() (valid for drawn trees).
  [[nodiscard]] uint32_t paletteOffset(TreeId t) const { return trees_[t.value].paletteAt; }

  /// The trees whose rest mesh the last prepare rebuilt (a renderer uploads these), in tree order.
  [[nodiscard]] std::span<const uint32_t> rebuilt() const { return rebuiltList_; }
  /// The trees whose rebuild the last prepare deferred (GpuForestSettings::rebuildTriangles), in tree order: drawn
  /// with their current rest mesh.
  [[nodiscard]] std::span<const uint32_t> deferred() const { return deferredList_; }
  /// Of the last prepare: rest meshes rebuilt, their vertices and indices.
  [[nodiscard]] size_t rebuiltTrees() const { return rebuiltList_.size(); }
  [[nodiscard]] size_t rebuiltVertices() const { return rebuiltVertices_; }
  [[nodiscard]] size_t rebuiltIndices() const { return rebuiltIndices_; }
  /// Bytes held by every rest mesh, float and packed (capacities): the drawn trees' and at most idleRestBytes of
  /// the others.
  [[nodiscard]] size_t restMeshBytes() const;
  /// Bytes of the per-frame lists and the stale trees' selections kept from the budget solve (capacities).
  [[nodiscard]] size_t scratchBytes() const;

 private:
  struct Tree {
    RestMesh rest;
    PackedRestMesh packed;
    float builtKey = 0;       // projected scale the rest mesh was built at (0: never built)
    uint32_t builtPins = 0;   // depths pinned (physical or blending) when it was built
    uint32_t version = 0;
    uint32_t paletteAt = 0;
    uint32_t lastDrawn = 0;   // the frame (prepare) it was last drawn in
    size_t bytes = 0;         // rest and packed capacities since its last build or release
    uint8_t held = 0;         // in held_
  };
  struct Scratch {
    std::vector<uint8_t> mustKeep;
  };
  /// A stale tree's selection at a pass's G (kept for the build when that pass is the one drawn).
  struct Selection {
    std::vector<BranchLod> lod;
    std::vector<BranchIndex> drawn;
  };
  /// What one pass at one G found: the trees drawn, the stale ones, and each stale tree's selection.
  struct Pass {
    float factor = 0;
    std::vector<uint32_t> drawn;
    std::vector<uint32_t> stale;
    std::vector<Selection> selections;  // one per stale tree, in stale order (capacities reused)
    std::vector<uint8_t> action;        // per stale tree: kBuild, kKeep (draws the same) or kDefer
    std::vector<size_t> vertices;       // per stale tree: its selection's vertices
    void swap(Pass& o) noexcept {
      std::swap(factor, o.factor);
      drawn.swap(o.drawn), stale.swap(o.stale), selections.swap(o.selections), action.swap(o.action);
      vertices.swap(o.vertices);
    }
  };
  size_t run(const Forest& forest, Forest* leaves, const LodView& view, float factor, LodBudget* budget);
  void listDrawn(const Forest& forest, const LodView& view, float factor, std::vector<uint32_t>& out) const;
  [[nodiscard]] bool fresh(const Forest& forest, uint32_t i, const LodView& view, float factor) const;
  size_t predictAt(const Forest& forest, const LodView& view, float factor);
  void solveBudget(const Forest& forest, const LodView& view, LodBudget& budget);
  void select(const Forest& forest, size_t i, const LodView& view, float factor, Scratch& scratch,
              Selection& out) const;
  void dropIdle();
  template <class Job>
  void forEach(std::span<const uint32_t> trees, Job&& job);

  GpuForestSettings settings_;
  JobSystem* jobs_ = nullptr;
  std::vector<Tree> trees_;
  std::vector<Scratch> scratch_;
  std::vector<uint32_t> drawn_;
  Pass pass_;   // the last pass counted (predictAt)
  Pass best_;   // the budget solve's best pass so far
  std::vector<uint32_t> rebuiltList_;
  std::vector<uint32_t> deferredList_;
  std::vector<uint32_t> toBuild_;  // stale trees of the drawn pass whose rest mesh is built (their leaves restored)
  std::vector<uint32_t> ranks_;    // per tree of toBuild_: the most leaf ranks a branch of it draws
  std::vector<size_t> counted_;  // per stale tree of pass_: its triangles at the pass's G
  std::vector<float> moved_;     // per stale tree of pass_: |log(scale / built scale)|, < 0 when it must be built
  std::vector<uint32_t> order_;  // optional rebuilds of pass_, most moved first
  std::vector<PaletteEntry> palette_;
  /// About this many vertices per job of a rest-mesh build (a near tree at full detail has 100,000 and more).
  static constexpr size_t kRangeVertices = 8192;
  std::vector<uint32_t> builds_;                 // stale trees of pass_ built this frame (indices into stale)
  std::vector<std::vector<RestMeshRange>> ranges_;  // per build: its ranges (capacities reused)
  std::vector<std::pair<uint32_t, uint32_t>> rangeJobs_;  // (build, range)
  /// The float-vertex buffers of a frame's first build of at least kStageVertices, kept between frames
  /// (keepFloatVertices off), released after kStagingFrames prepares without such a build.
  static constexpr size_t kStageVertices = 16384, kNotStaged = SIZE_MAX;
  static constexpr uint32_t kStagingFrames = 60;
  RestMesh staging_;
  size_t staged_ = kNotStaged;  // the build (index into builds_) written into staging_ this frame
  uint32_t stagingIdle_ = 0;    // prepares since a build was staged
  std::vector<uint32_t> held_;  // trees holding a rest mesh (any order)
  std::vector<uint32_t> idle_;  // dropIdle's scratch
  uint32_t frame_ = 0;
  size_t rebuiltVertices_ = 0, rebuiltIndices_ = 0;
  bool budgetStarted_ = false;
};

}  // namespace seedwood::core
