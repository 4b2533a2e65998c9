#pragma once
/// The runtime forest: skeletons generated from a ForestDesc (cached per tree, regenerated when the
/// desc changes, or every frame as the paper does), animated every frame by the hybrid model
/// (docs/animation.md; paper §4-6), with grabbing, per-branch display modes, per-tree frustum culling,
/// geometric LOD (paper §3) and meshing, spread over a JobSystem. Same inputs → same poses and mesh
/// bytes, bit for bit, whatever the job system and its thread count (docs/performance.md).
/// Threading: a Forest is not thread-safe; call it from one thread at a time (docs/runtime.md). Its
/// const accessors may be called from several threads at once while no non-const call runs.
#include <cstddef>
#include <cstdint>
#include <compare>
#include <memory>
#include <optional>
#include <span>
#include <variant>

#include <seedwood/animation/animation_params.h>
#include <seedwood/forest/forest_desc.h>
#include <seedwood/lod/lod_budget.h>
#include <seedwood/lod/lod_view.h>
#include <seedwood/lod/select_lod.h>
#include <seedwood/lod/tree_bounds.h>
#include <seedwood/mesh/mesh.h>
#include <seedwood/mesh/mesh_detail.h>
#include <seedwood/skeleton/forward_kinematics.h>
#include <seedwood/skeleton/pose.h>
#include <seedwood/skeleton/skeleton.h>

namespace seedwood::core {

/// Typed index of a tree of a Forest (its index in ForestDesc::trees).
struct TreeId {
  uint32_t value = 0;
  auto operator<=>(const TreeId&) const = default;
};

class JobSystem;
struct LeafCache;   // mesh/build_mesh.h (internal)
struct LeafSource;  // mesh/build_mesh.h (internal)
class PhysicalStore;
struct TreeAnimation;
struct ForestState;  // forest/forest_state.h (editor and tests; not part of the installed API)
struct ForestImpl;
enum class BranchMode : uint8_t;  // animation/animate_tree.h

/// How much of the derived data of its trees a Forest keeps (docs/performance.md, "Memory"). Off by default:
/// every tree then keeps its skeleton, caches and pose from the desc change on, built up front.
struct ForestMemorySettings {
  /// On: memory bounded by what is seen. A tree is built (skeleton, rest constants, insertions, frames) by the
  /// first update whose view may see it (a sphere its species bounds: skeleton/reach_bound.h), all such trees
  /// in parallel on the job system; the others are not built at all. A tree the last update did not
  /// animate (culled or too small) keeps its derived data only while those of all such trees fit in
  /// `idleBytes`, least recently animated out first, and is then reduced to its compact state (animation
  /// state, cull record, its pose unless at rest; while it lies in the view's frustum, its branches, rest constants
  /// and reach too, those of all such trees within 16 KB per tree of the forest, least recently used out first: far
  /// trees that a rise of the LOD factor brings back at once are then rebuilt without generating them again, their
  /// Leaf arrays regenerated only when a consumer needs them). A grabbed tree or one holding physical records is
  /// animated every frame and never reduced, nor is an idle tree made resident (makeResident) since the last
  /// update. A reduced tree is rebuilt bit-identical when it is needed again, so the
  /// output is the same as without the bound. Leaf caches (mesh/build_mesh.h) are kept for the meshed trees
  /// within `leafCacheBytes`: first the head of every meshed tree's cache (what a far tree draws), then full
  /// caches for the trees drawing the most leaves, least recently used out first (the mesher computes the
  /// other trees' kept leaves, bit for bit the same). A tree is built without its Leaf array (its build reads only
  /// the leaves' areas and reach, each leaf's length drawn alone): skeleton(t).leaves holds its first leaf only
  /// (skeletonLeafCount gives the count), and the array is made, bit-identical, only when a consumer needs it:
  /// appendMesh at a uniform MeshDetail, for a tree its cache does not cover, or restoreLeafArrays (a consumer
  /// meshing it elsewhere). appendMesh with LOD never makes one: the ranks a tree's cache lacks, and its caches, are
  /// generated leaf by leaf. A resident tree keeps the array while it is so used. appendMesh drops the arrays of
  /// the trees it found no use for and no caller listed this frame; an update drops those unused by it and the
  /// frame before (kept one frame after their last use, whichever consumer reads them). The
  /// accessors of a reduced tree (skeleton, frames, leafCache, and pose at rest) return empty values: see
  /// treeResident(). The first appendMesh with a budget solves G on that frame's counts before meshing, so the
  /// first frame holds the budget too.
  bool boundByView = false;
  size_t idleBytes = size_t{4} << 20;        ///< derived data of trees not animated by the last update
  size_t leafCacheBytes = size_t{8} << 20;   ///< leaf caches of meshed trees
  /// Building ahead, to spread a walk's builds over frames (0: off): besides the trees an update needs, it builds (or
  /// rebuilds, if reduced) up to `buildsAhead` trees, nearest first, whose sphere lies within this many metres of
  /// the view (and, after a LOD meshing, whose trunk would not drop at three times its G); a tree so built is kept
  /// (not animated) while it stays there, within `idleBytes`. The output is the same as without it: only when
  /// trees are built changes.
  float aheadMargin = 0;
  uint32_t buildsAhead = 2;
  /// Building ahead is capped by work too: the trees built ahead in one update hold at most this many branches
  /// in all (a tree never built is estimated at the most branches of a tree of its species built so far), one tree
  /// at least. The builds run in the update's one parallel loop with the animations, heaviest first, so that a
  /// frame holding a build is spread over the threads rather than waiting for it.
  uint32_t aheadBranches = 6000;
  bool operator==(const ForestMemorySettings&) const = default;
};

/// Bytes a Forest holds (the capacities of its buffers), by kind. Forest::memoryUse().
struct ForestMemory {
  size_t trees = 0;           ///< trees in the forest
  size_t residentTrees = 0;   ///< trees holding their skeleton and caches
  size_t builtTrees = 0;      ///< trees built at least once (the others have never been in view)
  size_t leafCachedTrees = 0; ///< trees holding a leaf cache
  size_t skeletons = 0;       ///< skeletons and their pose-independent caches (rest constants, insertions, reach)
  size_t leafCaches = 0;      ///< leaf caches
  size_t animation = 0;       ///< per-tree state: poses, frames, animation and cull records, physical records
  size_t meshBuffers = 0;     ///< per-tree LOD selections and drawn lists (the output Mesh is the caller's)
  size_t other = 0;           ///< the desc, per-thread scratch, forest-wide lists and records
  [[nodiscard]] size_t total() const { return skeletons + leafCaches + animation + meshBuffers + other; }
  bool operator==(const ForestMemory&) const = default;
};

/// What the last update and the appendMesh after it built (ForestSettings::memory.boundByView): the work behind
/// a frame that stalls. Forest::buildStats(), for benchmarks.
struct ForestBuildStats {
  size_t firstBuilds = 0;   ///< trees built for the first time (their view may see them)
  size_t rebuilds = 0;      ///< reduced trees made resident again
  size_t leafArrays = 0;    ///< Leaf arrays regenerated
  size_t leafCaches = 0;    ///< leaf caches (heads or full) built
  size_t ahead = 0;         ///< of the builds and rebuilds, those made ahead of need (ForestMemorySettings::aheadMargin)
  bool operator==(const ForestBuildStats&) const = default;
};

/// Runtime settings of a Forest (not saved in the desc).
struct ForestSettings {
  /// Model constants and the integrator. Each tree animates with its species' physical response applied
  /// (speciesAnimationParams: c_k, c_m scaled; dampingTime, grabForceLimit, settleTime, blendTime its own).
  AnimationParams params;
  int physicalDepth = 0;       ///< n_phys of every tree without a grab: 0 = physics only for grabbed trees
  bool snapLodOnStart = true;  ///< the first update starts each tree at its LOD without a ramp
  bool animationLod = true;    ///< false: every tree animated at full depth, wind or not (E2 comparison)
  /// The paper's way (§2.6): every updated tree regenerates its skeleton from its seed each frame instead
  /// of keeping it from the last desc change. Same output bits, more work (docs/performance.md).
  bool regenerateEveryFrame = false;
  LodSettings lod;             ///< thresholds of the geometric LOD of appendMesh with a factor or a budget
  ForestMemorySettings memory; ///< what the forest keeps of trees it does not draw (set before the first update)
  bool operator==(const ForestSettings&) const = default;
};

/// How appendMesh details the trees: every tree at one uniform detail; per-branch geometric LOD at the
/// global factor G (a float > 0); or the triangle budget's feedback loop, which picks G and advances the
/// budget (not owned; must stay valid during the call).
using MeshPolicy = std::variant<MeshDetail, float, LodBudget*>;

/// A contiguous range of one of the merged mesh buffers (MeshPart::vertices or MeshPart::indices).
struct MeshRange {
  size_t first = 0;  ///< first element
  size_t count = 0;  ///< elements
  bool operator==(const MeshRange&) const = default;
};

/// One tree drawn by the last appendMesh: where its geometry lies in the merged buffers, for engines that
/// draw (or cull, sort, instance) per tree. Its indices are absolute: they address the merged vertex buffer.
struct TreeDraw {
  TreeId tree;
  MeshRange barkVertices, barkIndices;  ///< within Mesh::bark
  MeshRange leafVertices, leafIndices;  ///< within Mesh::leaves
  float lodFactor = 0;                  ///< G the tree was meshed at (0: a uniform MeshDetail)
  bool operator==(const TreeDraw&) const = default;
};

/// Time spent in the two halves of a LOD appendMesh (selection and writing), for benchmarks. Optional.
struct MeshTimings {
  double selectMs = 0;  ///< culling, per-branch LOD selection and counting (the budget's passes included)
  double writeMs = 0;   ///< laying out the buffers and writing the vertices and indices
};

/// The animated forest. Owns skeletons, poses and frames per tree; update() writes them all.
/// Movable, not copyable.
class Forest {
 public:
  Forest();
  /// Builds every tree of `desc`.
  explicit Forest(const ForestDesc& desc, const ForestSettings& settings = {});
  ~Forest();
  Forest(Forest&&) noexcept;
  Forest& operator=(Forest&&) noexcept;
  Forest(const Forest&) = delete;
  Forest& operator=(const Forest&) = delete;

  /// Applies a new desc. Trees are matched to the old ones by content around the edit (a common prefix
  /// and suffix of ForestDesc::trees), so adding, removing or changing one tree rebuilds that tree only;
  /// a changed tree drops its animation state and physical records, the others keep theirs.
  void setDesc(const ForestDesc& desc);
  [[nodiscard]] const ForestDesc& desc() const;
  /// Settings may be changed between updates (e.g. the integrator).
  [[nodiscard]] ForestSettings& settings();
  [[nodiscard]] const ForestSettings& settings() const;
  /// The animation model (from the desc): paper-faithful or Seedwood's default.
  [[nodiscard]] AnimationMode animationMode() const;
  void setAnimationMode(AnimationMode mode);
  /// The physics integrator (a runtime setting).
  void setIntegrator(Integrator integrator);

  /// Adds a tree at the end; builds it alone. Returns its id.
  TreeId addTree(const TreeInstance& tree);
  /// Removes tree `t`; the trees after it shift down by one id, keeping their skeletons, poses and state.
  void removeTree(TreeId t);
  /// Moves tree `t`: its skeleton is kept (same species and seed), its frames and caches follow the
  /// new transform, its animation state is reset. No other tree is touched.
  void moveTree(TreeId t, const Transform& transform);

  /// Animates the frame at absolute time `time` (s), `dt` (s) after the previous one. With `view.cull`,
  /// a tree whose last bounds lie outside the view's frustum, or (after a LOD appendMesh) whose trunk
  /// would be dropped by LOD even at twice that call's factor, keeps its skeleton, pose and state untouched
  /// and costs nothing, unless it is grabbed or has physical records (physics never pauses). Without it
  /// (unculledView), every tree is animated. The view's eye drives animation LOD.
  void update(double time, double dt, const LodView& view);

  /// Appends the trees the last update animated (all of them without `view.cull`), culled by `view`'s
  /// frustum, in tree order, at `policy`'s detail (MeshPolicy). Physical and blending branches
  /// (branchMode) and their ancestors are never pruned by LOD (§2.6). Parallel on the job system; no
  /// allocation once `out` and the per-tree buffers are warm. Returns the triangles appended; drawnTrees()
  /// lists where each tree went. `timings` (optional) receives the time of its two halves.
  size_t appendMesh(const LodView& view, const MeshPolicy& policy, Mesh& out, MeshTimings* timings = nullptr);

  /// Runs update and meshing on `jobs` (not owned; null = the calling thread only). The output does not
  /// depend on the job system or its thread count. It must outlive its use by this forest.
  void setJobSystem(JobSystem* jobs);

  [[nodiscard]] size_t treeCount() const;
  [[nodiscard]] const Skeleton& skeleton(TreeId t) const;
  [[nodiscard]] const Pose& pose(TreeId t) const;
  /// The posed skeleton: each branch's world frame (forwardKinematics with scale(t)), parents first.
  [[nodiscard]] std::span<const BranchFrame> frames(TreeId t) const;
  [[nodiscard]] float scale(TreeId t) const;
  /// cacheLeaves of tree t's skeleton (empty when the forest regenerates every frame); mesh/build_mesh.h.
  [[nodiscard]] const LeafCache& leafCache(TreeId t) const;
  /// Tree t's leaf cache and the generator of its skeleton (its species and seed): a mesher reading ranks
  /// neither the cache nor the Leaf array holds (dropped by memory.boundByView) generates them leaf by leaf, the
  /// same bytes (mesh/build_mesh.h). Valid until the forest's next update.
  [[nodiscard]] LeafSource leafSource(TreeId t) const;
  /// Where tree t stands (its ForestDesc instance's transform).
  [[nodiscard]] const Transform& transform(TreeId t) const;
  /// A sphere holding every branch and leaf of tree t in its current pose (treeBounds: culling, picking).
  [[nodiscard]] BoundingSphere bounds(TreeId t) const;
  [[nodiscard]] const TreeAnimation& animation(TreeId t) const;
  /// How a branch is animated now (fixed / procedural / physical / blending).
  [[nodiscard]] BranchMode branchMode(TreeId t, BranchIndex b) const;
  /// Display blend of a branch: smoothstep(u) of the physical→procedural blend when it has a record,
  /// else the fixed↔mobile α.
  [[nodiscard]] float branchBlend(TreeId t, BranchIndex b) const;

  /// Grabs branch `b` of tree `t` at the point of its axis nearest `target`, pulling it towards `target`
  /// with the grab spring (docs/animation.md). Replaces (releases) any other grab. False if invalid.
  bool grab(TreeId t, BranchIndex b, glm::vec3 target);
  /// Grabs branch `b` at its tip with a constant world force instead of a cursor spring.
  bool pull(TreeId t, BranchIndex b, glm::vec3 force);
  /// Moves the cursor of the current grab (or the force of a constant pull).
  void moveGrab(glm::vec3 target);
  /// Releases the current grab: the tree settles, blends back and frees its records (§6.5).
  void release();
  /// The tree currently held, if any.
  [[nodiscard]] std::optional<TreeId> grabbedTree() const;

  /// The physical records of every tree (animation/physical_store.h).
  [[nodiscard]] const PhysicalStore& physicalStore() const;
  /// Joints where eq. (1)-(2) ran during the last update (E2: 0 for trees without wind).
  [[nodiscard]] uint64_t evaluatedJoints() const;
  /// Physics steps taken during the last update, all trees.
  [[nodiscard]] uint64_t physicsSteps() const;

  /// Copies the running state (animation per tree, physical records); forest/forest_state.h.
  [[nodiscard]] ForestState saveState() const;
  /// Restores a saved state of the same desc.
  void restoreState(const ForestState& state);

  /// Bytes held now, from the capacities of the forest's buffers (the caller's Mesh not included).
  [[nodiscard]] ForestMemory memoryUse() const;
  /// Whether tree t holds its skeleton and caches now (always, unless ForestSettings::memory.boundByView).
  [[nodiscard]] bool treeResident(TreeId t) const;
  /// Builds tree t now if it is not resident (e.g. to pick or grab a tree the forest reduced). The next update does
  /// not reduce it, however idle; a later one may, if it finds it idle beyond the memory bound. A caller reading a
  /// tree every frame (an editor's selected tree) calls this after each update.
  void makeResident(TreeId t);

  /// Makes whole again the Leaf arrays that memory.boundByView dropped (skeleton(t).leaves holding its first leaf
  /// only) of the listed resident trees, bit-identical, for a caller that builds meshes from them: GpuForest does
  /// before it rebuilds rest meshes. Call it after update, every frame the caller reads them: a listed tree keeps
  /// its Leaf array until the update after next at least (neither appendMesh nor the next update drops it), so
  /// a tree listed every frame is regenerated once. No effect on other trees or without the bound.
  void restoreLeafArrays(std::span<const uint32_t> trees);
  /// For a caller that reads at most ranks[k] leaves of each branch of trees[k] (the first ranks of the thinning
  /// order: what a rebuild at a LOD draws) through leafSource: a tree whose leaf cache holds them needs nothing;
  /// one reading at most LeafCache::kHeadRanks gets the head of its cache (from its Leaf array, or each head leaf
  /// generated alone if the array was dropped) within memory.leafCacheBytes (the caches not wanted this frame
  /// released, least recently wanted first); the others need nothing either: leafSource generates the ranks
  /// they draw, and no Leaf array comes back. The leaves read are the same bytes either way. No effect without
  /// the bound.
  void prepareLeaves(std::span<const uint32_t> trees, std::span<const uint32_t> ranks);
  /// What the last update and appendMesh built (memory.boundByView).
  [[nodiscard]] ForestBuildStats buildStats() const;
  /// Trees animated by the last update.
  [[nodiscard]] size_t animatedTrees() const;
  /// Trees meshed by the last appendMesh (culled trees cost nothing).
  [[nodiscard]] size_t meshedTrees() const;
  /// The trees of the last appendMesh, in tree order, with their ranges in its output mesh.
  [[nodiscard]] std::span<const TreeDraw> drawnTrees() const;
  /// The trees animated by the last update, in tree order (those treeAnimated gives true for).
  [[nodiscard]] std::span<const uint32_t> animatedTreeList() const;
  /// Whether tree `t` was animated by the last update (false: culled, state untouched).
  [[nodiscard]] bool treeAnimated(TreeId t) const;
  /// The LOD chosen for each branch of tree `t` by the last LOD appendMesh (empty if it was culled).
  [[nodiscard]] std::span<const BranchLod> branchLod(TreeId t) const;

 private:
  std::unique_ptr<ForestImpl> impl_;
};

}  // namespace seedwood::core
