#pragma once
/// The inside of a Forest (forest/forest.h): per-tree runtime records in a hot/cold layout and the
/// parallel loops over them. Internal: not installed, may change with any release.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "animation/animate_tree.h"
#include "animation/physical_store.h"
#include "forest/forest.h"
#include "forest/forest_state.h"
#include "mesh/build_mesh.h"

namespace seedwood::core {

struct ForestImpl {
  struct TreeRuntime {
    TreeInstance instance;
    SpeciesParams species;
    Skeleton skeleton;
    ProceduralRest rest;
    BranchFrame root;
    float scale = 1;
    Pose pose;
    std::vector<BranchFrame> frames;
    InsertionCache insertions;              // where each branch sits on its mother (pose-independent)
    LeafCache leaves;                       // each leaf's place and directions on its branch (pose-independent)
    std::vector<float> reach;               // branchReach of the skeleton (the bounds' balls, leaves included)
    TreeAnimation animation;
    PhysicalStore store;                    // this tree's records: trees animate in parallel
    TreeAnimationResult result;             // of the last update
    std::vector<BranchLod> lod;             // of the last LOD meshing
    std::vector<BranchIndex> drawn;         // the branches of `lod` that draw something (selectLod)
    std::vector<uint8_t> mustKeep;          // physical or blending branches (docs/model.md §2.6)
    MeshCounts meshSize;                    // what this tree appends to the mesh this frame
    MeshCounts meshAt;                      // where in the mesh it writes
    uint32_t lastUsed = 0;                  // update (ForestImpl::frame) that last animated it or kept it near the view
    uint32_t keptFor = 0;                   // update (frame) not to reduce it however idle (Forest::makeResident)
    uint32_t leavesUsed = 0;                // meshing (ForestImpl::frame) that last wanted its leaf cache
    uint32_t branchCount = 0;               // of its skeleton when built (kept while reduced: scratch sizes)
    uint32_t leavesDrawn = 0;               // leaves the last LOD meshing draws (leaf-cache priority)
    bool framesAtRest = false;
    bool resident = true;                   // holds skeleton, rest, insertions, reach, frames (memory.boundByView)
    bool built = true;                      // built once: its cull record is known
    bool poseAtRest = true;                 // pose is restPose(skeleton): dropped with the tree, rewritten on rebuild
    bool leafCached = false;                // `leaves` holds cacheLeaves(skeleton), or its head (leafHeadOnly)
    bool leafHeadOnly = false;              // `leaves` holds cacheLeafHeads(skeleton)
    bool leafArrayDropped = false;          // skeleton.leaves holds its first leaf only (dropLeafArray)
    uint32_t ranksDrawn = 0;                // most leaf ranks of one branch the last meshing draws
    uint8_t cacheWanted = 0;                // boundLeafCaches: 0 no cache, 1 its head, 2 the full cache
    size_t cacheBytes = 0;                  // leafCacheBytes of the cache `leaves` holds or is being built into
    size_t builtBytes = 0;                  // derivedBytes when last built by an update (building ahead within idleBytes)
    uint32_t leafCount = 0;                 // of its Leaf array when built (kept while reduced: takeLeaves)
    std::vector<Leaf> spareLeaves;          // a pooled buffer its next build or Leaf-array regeneration writes into
    bool compactKept = false;               // reduced, keeping its branches, first leaf, rest and reach (boundCompact)
    uint32_t leafArrayUsed = 0;             // update (frame) that last built, regenerated or had its Leaf array read
    uint32_t leafArrayHeld = 0;             // update after which Forest::restoreLeafArrays last listed it
    uint8_t prepare = 0;                    // meshTrees: kPrepareCache / kPrepareArray, done in the tree's writing job
    size_t prepareCost = 0;                 // of `prepare`, in the units of the writing jobs' cost (indices)
  };
  static constexpr uint8_t kPrepareCache = 1;  // build the leaf cache boundLeafCaches chose (buildLeafCache)
  static constexpr uint8_t kPrepareArray = 2;  // regenerate the dropped Leaf array, before the cache (boundLeafArrays)
  /// One job of a bounded update (ForestImpl::updateBounded): a tree to build and/or animate.
  enum class TreeJob : uint8_t { Animate, RebuildAnimate, First, Ahead };
  struct UpdateJob {
    uint64_t cost = 0;  // heaviest first: builds before animations, larger first
    uint32_t tree = 0;
    TreeJob kind = TreeJob::Animate;
  };
  /// What culling reads of a tree, kept apart from TreeRuntime so that testing thousands of trees a frame
  /// reads a small array rather than one cold TreeRuntime each.
  struct TreeCull {
    BoundingSphere bounds;    // treeBounds of the current frames (leaves and wobble included)
    glm::vec3 trunkMiddle{0.0f};  // branchMiddle of the trunk in the current frames
    float scale = 1;
    Branch trunk;             // a copy of the skeleton's branch 0 (trunkDropped)
    bool hasTrunk = false;
    uint8_t physical = 0;     // grabbed or holding physical records: animated even out of view
    uint8_t updated = 1;      // animated by the last update (0: culled, state untouched)
    uint8_t meshed = 0;       // meshed by the last appendMesh
    uint32_t animateCost = 0; // joints evaluated by its last update: the next one's cost, roughly
    uint8_t built = 1;        // TreeRuntime::built and ::resident, mirrored here: the forest-wide loops of the
    uint8_t resident = 1;     // memory bound read this array, not one cold TreeRuntime per tree
  };

  void setDesc(const ForestDesc& desc);
  void syncTrees();
  void rebuildTree(size_t i, bool regenerate);
  void renumberTree(size_t i);
  void reserveScratches();
  void buildCaches(TreeRuntime& tree);
  /// The tree's rest constants (tree.rest); returns its leaves' largest reach (maxLeafReach).
  float buildRest(TreeRuntime& tree);
  bool bounded() const { return settings.memory.boundByView; }
  /// Whether Leaf arrays are made only when a consumer needs them and dropped after (regenerating every frame,
  /// each update makes them anyway).
  bool leafArraysBounded() const { return bounded() && !settings.regenerateEveryFrame; }
  void makeResident(size_t i);
  void reduce(size_t i, bool pool = false, bool keepCompact = false);
  void releaseCompact(TreeRuntime& tree);
  [[nodiscard]] size_t compactBytes(const TreeRuntime& tree) const;
  void boundCompact(const LodView& view);
  void updateBounded(const LodView& view, double time, float dt, const WindField& field);
  [[nodiscard]] bool nearView(size_t i, const LodView& view) const;
  [[nodiscard]] size_t buildEstimate(size_t i) const;
  void boundIdle();
  void boundLeafCaches();
  void releaseLeafCaches();  // the caches over memory.leafCacheBytes not wanted this frame, least recent first
  [[nodiscard]] bool leavesCovered(const TreeRuntime& tree) const;
  /// Where the meshers read tree's leaves: its cache, its Leaf array, else the generator (Forest::leafSource).
  [[nodiscard]] static LeafSource leafSourceOf(const TreeRuntime& tree) {
    return LeafSource{&tree.leaves, &tree.species, tree.instance.seed};
  }
  /// Marks tree.leaves as its cache, full or head only, with its bytes (cacheBytes).
  static void markCached(TreeRuntime& tree, bool head);
  void dropLeafArray(TreeRuntime& tree);
  void restoreLeafArray(TreeRuntime& tree);
  void boundLeafArrays();
  void dropUnusedLeafArrays();
  void readLeaves(std::span<const uint32_t> trees, std::span<const uint32_t> ranks);  // Forest::prepareLeaves
  void prepareLeaves(TreeRuntime& tree);
  /// Builds tree.leaves, the head or the full cache as markCached set it (tree.leafHeadOnly), from the Leaf array if
  /// the tree holds it, else from its leaves generated alone.
  void buildLeafCache(TreeRuntime& tree);
  void poolLeaves(std::vector<Leaf>&& leaves);
  void lendLeaves(TreeRuntime& tree, size_t count);
  [[nodiscard]] size_t leafPoolBytes() const;
  [[nodiscard]] size_t derivedBytes(const TreeRuntime& tree) const;
  [[nodiscard]] ForestMemory memoryUse() const;
  void updateFrames(size_t i);
  void setPhysical(size_t i);
  void listUpdated();
  bool trunkTooSmall(size_t i, const LodView& view, float factor) const;
  void update(double time, double dt, const LodView& view);
  void animateOne(size_t i, unsigned thread, double time, float dt, glm::vec3 eye, const WindField& field);
  void gatherStore();
  bool selectTree(size_t i, const LodView& view, float factor);
  void selectTrees(const LodView& view, float factor);
  void selectWithBudget(const LodView& view, LodBudget& budget);
  void clearMeshed();
  template <class Meshed>
  void listMeshed(const LodView& view, Meshed meshed);
  void meshTrees(const LodView& view, const MeshDetail* detail, Mesh& out);
  template <class Job>
  void forEach(std::span<const uint32_t> trees, Job&& job);
  template <class Cost>
  std::span<const uint32_t> heaviestFirst(std::span<const uint32_t> trees, Cost cost);
  [[nodiscard]] BranchMode branchMode(TreeId t, BranchIndex b) const;
  [[nodiscard]] float branchBlend(TreeId t, BranchIndex b) const;
  bool grab(TreeId t, BranchIndex b, glm::vec3 target);
  bool pull(TreeId t, BranchIndex b, glm::vec3 force);
  void moveGrab(glm::vec3 target);
  void release();
  [[nodiscard]] ForestState saveState() const;
  void restoreState(const ForestState& state);

  ForestDesc desc;
  ForestSettings settings;
  std::vector<TreeRuntime> trees;
  std::vector<TreeCull> cull;                // one per tree
  std::vector<uint32_t> active;              // the trees the last update animated, in tree order
  std::vector<uint32_t> meshed;              // the trees the last appendMesh meshes, in tree order
  std::vector<uint32_t> order;               // a list of trees, heaviest first (heaviestFirst)
  std::vector<uint32_t> all;                 // 0, 1, …, treeCount − 1 (an unculled view's list)
  std::vector<TreeDraw> draws;               // the last appendMesh's trees and ranges
  PhysicalStore store;                       // every tree's records, gathered after each update
  std::vector<AnimationScratch> scratch{1};  // one per job-system thread
  JobSystem* jobs = nullptr;
  std::vector<glm::vec2> centers;
  float restMassCoeff = 0, restLeafDrag = 0;  // the params the ProceduralRest caches were built with
  std::optional<TreeId> grabbed;
  double lastTime = 0;
  uint64_t evaluatedJoints = 0;
  uint64_t physicsSteps = 0;
  size_t animatedTrees = 0;
  uint32_t frame = 0;              // updates run (the LRU clocks)
  size_t reservedBranches = 0;     // the branches every thread's animation scratch has room for
  std::vector<uint32_t> building;  // trees whose Leaf arrays Forest::restoreLeafArrays regenerates
  std::vector<uint32_t> heads;     // trees whose leaf-cache heads Forest::prepareLeaves builds
  std::vector<uint32_t> lru;       // scratch of the memory bound: idle trees or cached leaves, oldest first
  size_t idleAfterBound = 0;       // derived bytes of the idle trees after the last boundIdle
  std::vector<std::pair<float, uint32_t>> ahead;  // trees that may be built ahead (memory.aheadMargin): distance, index
  std::vector<UpdateJob> jobsList;  // the bounded update's jobs (updateBounded)
  std::vector<uint32_t> speciesBranches;  // per species: most branches of a tree of it built so far (buildEstimate)
  std::vector<size_t> speciesBytes;       // per species: most derivedBytes of a tree of it just built (building ahead)
  std::vector<std::vector<Leaf>> leafPool;  // Leaf arrays released (poolLeaves), for the next builds (lendLeaves)
  ForestBuildStats stats;          // of the last update and appendMesh
  float lodFactor = 0;  // G of the last LOD meshing (0: none, or the last meshing was at a fixed detail)
};

}  // namespace seedwood::core
