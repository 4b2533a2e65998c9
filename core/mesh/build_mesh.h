#pragma once
/// Skeleton + world frames → renderable mesh: branches as generalized cylinders swept along their
/// centrelines, leaves as alpha-tested quads. Runs every frame for every visible tree (the paper
/// rebuilds geometry at each redraw), so it only appends into caller-owned, reused buffers.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "lod/branch_lod.h"
#include "mesh/mesh.h"
#include "mesh/mesh_detail.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/skeleton.h"
#include "species/species_params.h"

namespace seedwood::core {

/// Sizes of the four buffers of a Mesh: what a mesher appends, or where it starts writing.
struct MeshCounts {
  size_t barkVertices = 0, barkIndices = 0, leafVertices = 0, leafIndices = 0;
  bool operator==(const MeshCounts&) const = default;
};

/// The pose-independent part of one leaf quad, in its branch's frame. The centreline (its noise wobble
/// and arc) and the leaf's azimuth, pitch and the tree's droop are fixed per skeleton, so caching them
/// leaves a few rotations per leaf and frame instead of the noise and five sines and cosines. It also
/// holds the rest of what the quad needs, so a leaf reads one cache line: with LOD the kept leaves
/// are scattered through memory and a second read per leaf (the Leaf itself) was a second miss.
struct alignas(64) LeafLocal {
  glm::vec3 point;    ///< centreline point at the leaf's arc length
  glm::vec3 tangent;  ///< centreline tangent there
  glm::vec3 lean;     ///< the leaf's direction before the world-space droop term, scaled by cos(droop)
  glm::vec3 across;   ///< first axis of the centreline frame: the leaf's side when it points along the tangent
  float length;       ///< Leaf::size, m
  float halfWidth;    ///< half Leaf::width, m
  uint32_t color;     ///< Leaf::color
  float detailKey;    ///< leafKey of the leaf's index: MeshDetail::leafDensity keeps it iff below
};
static_assert(sizeof(LeafLocal) == 64);

/// LeafLocal of every leaf of a skeleton, each branch's in its thinning order (LeafOrder,
/// lod/leaf_thinning.h): the leaves a LOD keeps are a branch's first ranks. The first kHeadRanks ranks of
/// every branch come first, branch after branch (the head), then the other ranks, branch after branch
/// (the tail): a far tree keeps a leaf or two per twig, and those are then read from one compact block
/// instead of one line on a different page per twig.
struct LeafCache {
  static constexpr uint32_t kHeadRanks = 4;
  std::vector<LeafLocal> leaves;
  std::vector<uint32_t> head;  ///< per branch: where its rank 0 is; ranks m < kHeadRanks at head + m
  std::vector<uint32_t> tail;  ///< per branch: where its rank kHeadRanks is; rank m ≥ kHeadRanks at tail + m − kHeadRanks
  /// Where in `leaves` the leaf of rank m of branch b is.
  [[nodiscard]] size_t slot(size_t b, uint32_t m) const {
    return m < kHeadRanks ? head[b] + m : tail[b] + (m - kHeadRanks);
  }
  /// The leaf of rank m of branch b.
  [[nodiscard]] const LeafLocal& at(size_t b, uint32_t m) const { return leaves[slot(b, m)]; }
  /// A head-only cache (cacheLeafHeads): `tail` is empty and ranks from kHeadRanks on are not held.
  [[nodiscard]] bool headOnly() const { return tail.empty() && !head.empty(); }
};

/// Where a mesher finds a tree's leaves: the ranks its leaf cache holds (`cache`, if it is this skeleton's), then
/// Skeleton::leaves; a skeleton whose Leaf array was dropped, with the generator that made it named (`species`
/// and `seed`), gets the other ranks generated leaf by leaf (BranchLeafGenerator: the array's leaves, bit for
/// bit), only those drawn. Without a generator such a rank is an empty leaf.
struct LeafSource {
  const LeafCache* cache = nullptr;
  const SpeciesParams* species = nullptr;
  uint32_t seed = 0;
};

/// Fills `out` (resized, capacity reused) for skeleton `s`. Pure apart from writing `out`.
void cacheLeaves(const Skeleton& s, LeafCache& out);
/// Fills `out` with the head only (the first kHeadRanks ranks of every branch: what a far tree draws), `tail`
/// left empty; the meshers compute the other ranks, bit for bit what the full cache holds. Pure apart from `out`.
void cacheLeafHeads(const Skeleton& s, LeafCache& out);
/// The same head for a skeleton whose Leaf array was dropped (Skeleton::leaves keeps its first leaf only): each
/// head leaf is regenerated alone from the species and seed that generated `s` (BranchLeafGenerator), bit for
/// bit the leaves of the array, instead of the whole array.
void cacheLeafHeads(const Skeleton& s, const SpeciesParams& species, uint32_t seed, LeafCache& out);
/// The full cache for a skeleton whose Leaf array was dropped: each leaf regenerated alone from the species and
/// seed that generated `s` (BranchLeafGenerator), the same bytes as cacheLeaves on the whole array.
void cacheLeaves(const Skeleton& s, const SpeciesParams& species, uint32_t seed, LeafCache& out);
/// Bytes a cache of skeleton `s` holds: full, or head only (from the branches' leaf counts).
[[nodiscard]] size_t leafCacheBytes(const Skeleton& s, bool headOnly);
/// The leaves the branches of `s` carry (the sum of Branch::leafCount: Skeleton::leaves.size() unless the
/// Leaf array was dropped).
[[nodiscard]] size_t skeletonLeafCount(const Skeleton& s);
/// The LeafLocal of the first out.size() thinning ranks of branch `branch`, what the meshers write for them:
/// the ranks source.cache holds (if it is this skeleton's) read from it, the others computed from
/// Skeleton::leaves, or generated (LeafSource).
void branchLeafLocals(const Skeleton& s, size_t branch, const LeafSource& source, std::span<LeafLocal> out);

/// Appends the tree's geometry to `out` (does not clear it: a forest appends many trees).
/// `frames` come from forwardKinematics with the same `scale`. Pure apart from writing `out`.
void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               Mesh& out);

/// LOD form (docs/model.md §2.7): branch i is emitted with lod[i]'s segments, scaled by lod[i].scale about
/// lod[i].base, and skipped when that scale is 0; its leaves are thinned to lod[i].leafDensity and grow
/// to keep their area, fading in and out continuously as the density changes. `lod` comes from
/// selectLod for the same skeleton, frames and scale. Appends to `out`; pure apart from writing `out`.
void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               Mesh& out);

/// Exactly what the corresponding buildMesh appends, without building it. Pure, no allocation.
[[nodiscard]] MeshCounts meshCounts(const Skeleton& s, std::span<const BranchLod> lod);
[[nodiscard]] MeshCounts meshCounts(const Skeleton& s, const MeshDetail& detail);

/// buildMesh into buffers already sized: writes the tree's meshCounts elements starting at `at` (the
/// first vertex written is numbered at.barkVertices / at.leafVertices), so trees can be written in
/// parallel into one mesh. Same bytes as buildMesh appending to a mesh of size `at`.
void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               const MeshCounts& at, Mesh& out);
void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               const MeshCounts& at, Mesh& out);

/// The forms above with the leaves taken from `leaves` (made by cacheLeaves for `s`): the same
/// operations on the same values, so the mesh is bit-identical to the uncached forms, only cheaper.
/// A cache without one entry per leaf of `s` (e.g. empty) is ignored: the leaves are computed as above.
void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               const LeafCache& leaves, Mesh& out);
void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               const LeafCache& leaves, Mesh& out);
void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               const LeafCache& leaves, const MeshCounts& at, Mesh& out);
void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               const LeafCache& leaves, const MeshCounts& at, Mesh& out);

/// The LOD forms visiting only the branches in `drawn` (selectLod's list for the same lod: every branch
/// that draws something, in index order). The others emit nothing, so the counts and bytes are those of
/// the forms above; a far tree costs its drawn branches, not all of them.
[[nodiscard]] MeshCounts meshCounts(const Skeleton& s, std::span<const BranchLod> lod,
                                    std::span<const BranchIndex> drawn);
void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               std::span<const BranchIndex> drawn, const LeafCache& leaves, const MeshCounts& at, Mesh& out);
/// The same reading the leaves through `leaves` (its cache, then Skeleton::leaves, then the generator if the Leaf
/// array was dropped): a skeleton without its array meshes the ranks it draws without making the array.
void writeMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               std::span<const BranchIndex> drawn, const LeafSource& leaves, const MeshCounts& at, Mesh& out);

/// The bark of the LOD form above only (no leaf is written; `at`'s leaf counts are unused): the same bytes as
/// that form's bark. With writeLeafQuad, what the GPU path's rest mesh builds (mesh/rest_mesh.h), which
/// computes each leaf's LeafLocal once for the quad and for its RestLeaf.
void writeBark(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               std::span<const BranchIndex> drawn, const MeshCounts& at, Mesh& out);
/// One leaf quad as the meshers write it: 4 vertices at `v`, 6 indices at `idx`, first vertex numbered `base`;
/// `f` the branch's frame, `droopSin` sin of the tree's leaf droop, `grow` the LOD's growth of the quad.
void writeLeafQuad(const LeafLocal& local, const BranchFrame& f, float scale, float droopSin, float grow,
                   uint32_t base, MeshVertex* v, uint32_t* idx);

}  // namespace seedwood::core
