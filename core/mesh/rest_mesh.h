#pragma once
/// The GPU path's per-tree geometry (docs/gpu-path.md): a tree's mesh in its rest pose, in tree-local space,
/// built once at a level of detail and then bent every frame by a branch palette (branch_palette.h) in a
/// vertex shader, instead of re-meshing the posed tree on the CPU. Each vertex carries its branch; a leaf
/// quad also carries what the shader needs to rebuild it exactly as the CPU mesher does (its droop acts in
/// world space, so a leaf is not a rigid copy of its rest quad).
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "lod/branch_lod.h"
#include "mesh/build_mesh.h"
#include "mesh/mesh.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/skeleton.h"

namespace seedwood::core {

/// One leaf quad of a rest mesh, in tree-local rest space: writeLeaf's inputs with the branch's rest frame
/// and the quad's size already applied. 64 bytes. Its four vertices are RestMesh::mesh.leaves' 4q .. 4q+3.
struct RestLeaf {
  glm::vec3 point;    ///< m, where the leaf is attached (its base centre)
  float droopSin;     ///< sin of the tree's leaf droop: the leaf direction is pulled by this towards world −z
  glm::vec3 tangent;  ///< unit, the branch centreline's tangent at the leaf
  float length;       ///< m, the quad's length (LOD growth included)
  glm::vec3 lean;     ///< the leaf direction before the droop (not unit: scaled by cos of the droop)
  float halfWidth;    ///< m, half the quad's width (LOD growth included)
  glm::vec3 across;   ///< unit: the side used when the leaf points along the branch
  uint32_t branch;    ///< the leaf's branch
};
static_assert(sizeof(RestLeaf) == 64);

/// A tree's rest mesh at one level of detail, and what its palette needs.
struct RestMesh {
  /// The CPU mesher's output for the rest pose (instance at the origin, no yaw, the tree's scale) at the
  /// frozen LOD: positions and normals in tree-local space; uv and colour as in MeshVertex.
  /// mesh.leaves holds the leaf quads only with `leafQuads` (RestMeshBuffers): a rest mesh that is only packed
  /// (packRestMesh) needs its RestLeafs and colours, not the quads' 184 bytes each.
  Mesh mesh;
  bool leafQuads = true;
  std::vector<BranchIndex> barkBranch;  ///< per bark vertex: its branch
  std::vector<RestLeaf> leaves;         ///< per leaf quad (vertices 4q .. 4q+3 of mesh.leaves, with leafQuads)
  std::vector<uint32_t> leafColor;      ///< per leaf quad: its colour (MeshVertex::color of its vertices)
  /// Palette entries: branches [0, boneCount) (a prefix: branches are stored by depth, and the animated
  /// depths are the first ones). A branch at or past boneCount moves with its nearest ancestor below it.
  uint32_t boneCount = 0;
  std::vector<uint32_t> boneOf;         ///< per branch: the palette entry it moves with
  std::vector<BranchFrame> restFrames;  ///< per branch: rest frame in tree-local space
  std::vector<glm::vec3> restShift;     ///< per bone: its LOD base minus its origin in the rest pose
  std::vector<BranchLod> lod;           ///< the frozen LOD, its bases those of the rest pose
  float scale = 1;                      ///< the tree's scale, baked into positions
  /// The sizes of the mesh built: mesh.bark's vertices and indices, mesh.leaves' (4 and 6 per quad). They stay
  /// after releaseRestVertices, as do the counts below.
  MeshCounts counts;
  [[nodiscard]] size_t triangleCount() const { return (counts.barkIndices + counts.leafIndices) / 3; }
  [[nodiscard]] size_t vertexCount() const { return counts.barkVertices + counts.leafVertices; }
  /// Bytes held by the buffers (their capacities).
  [[nodiscard]] size_t capacityBytes() const;
};

/// Palette entries per tree at most: the packed vertices carry a 16-bit bone (packed_rest_mesh.h).
inline constexpr uint32_t kMaxBones = 65536;

/// The number of palette entries a tree needs: the first `restFrom` branches move (TreeAnimation::restFrom:
/// every joint from there on is at its rest angles), the trunk always has one (the tree's placement); at most
/// kMaxBones (a tree animating more branches, files allow 100,000, moves those past it rigidly with their
/// nearest ancestor below).
[[nodiscard]] uint32_t boneCountFor(const Skeleton& s, uint32_t restFrom);

/// Builds the rest mesh of `s` at scale `scale` into `out`: beginRestMesh, then writeRestMesh over all of
/// `drawn`. `lod` is a selection for this skeleton (selectLod, any pose: only its scales, segment counts and
/// densities are used, the bases are recomputed in the rest pose); `drawn` its list of branches that draw
/// something. `leaves` is the tree's leaf cache (full, head only or empty: the ranks it lacks are computed,
/// the same bits). Bones are the first `boneCount` branches (boneCountFor). Pure apart from writing `out`.
void buildRestMesh(const Skeleton& s, float scale, std::span<const BranchLod> lod, std::span<const BranchIndex> drawn,
                   const LeafCache& leaves, uint32_t boneCount, RestMesh& out);

/// A piece of a rest mesh's vertices: the drawn branches [first, first + count) of its `drawn` list, written
/// from `at` on (the counts of the branches before them).
struct RestMeshRange {
  uint32_t first = 0, count = 0;
  MeshCounts at;
};

/// How beginRestMesh sizes a rest mesh's buffers.
struct RestMeshBuffers {
  bool leafQuads = true;      ///< write the leaf quads into mesh.leaves (RestMesh::leafQuads)
  bool keepCapacity = false;  ///< a buffer reused for one tree after another: never released, grown to 1.5 times a build
};

/// buildRestMesh's first step: the rest frames (kept while skeleton and scale are the same), the LOD, bones,
/// and every buffer sized for this selection, exactly (a buffer holding more than 1.5 times what this build
/// needs is released, unless buffers.keepCapacity: a tree rebuilt far smaller gives its memory back). Returns
/// the mesh's counts (the leaf quads' included when they are not written).
MeshCounts beginRestMesh(const Skeleton& s, float scale, std::span<const BranchLod> lod,
                         std::span<const BranchIndex> drawn, uint32_t boneCount, RestMesh& out,
                         RestMeshBuffers buffers = {});
/// Cuts `drawn` into consecutive ranges of about `vertices` vertices (bark and leaf; at least one branch
/// each), with where each starts: prefix sums of the branches' counts at `rest`'s LOD (after beginRestMesh).
/// `out` is overwritten. Independent of threads: the same ranges, hence the same bytes, for any job system.
void splitRestMesh(const Skeleton& s, const RestMesh& rest, std::span<const BranchIndex> drawn, size_t vertices,
                   std::vector<RestMeshRange>& out);
/// buildRestMesh's second step for one range of `drawn` (after beginRestMesh with that `drawn`): its bark and
/// leaf vertices, their branches and RestLeafs. Ranges write disjoint elements, so they may run on any threads
/// at once. Each leaf's LeafLocal is computed (or read from `leaves`) once, for its quad and its RestLeaf.
void writeRestMesh(const Skeleton& s, std::span<const BranchIndex> drawn, const RestMeshRange& range,
                   const LeafSource& leaves, RestMesh& out);
/// Frees a rest mesh's vertices (mesh, barkBranch, leaves) and keeps what its palette needs (bones, rest
/// frames and shifts, LOD): once a renderer has uploaded the vertices, the CPU copy is not needed to draw.
void releaseRestVertices(RestMesh& rest);
/// Exchanges the vertex buffers of two rest meshes (mesh, barkBranch, leaves, leafColor), the rest untouched: a
/// rebuild written into buffers kept for it.
void swapRestVertices(RestMesh& a, RestMesh& b);

/// The LOD of `rest` with its bases moved to `frames` (the pass of selectLod that places each branch base
/// on its mother's shrunken centreline, the scales unchanged): what the CPU mesher draws for those frames
/// at the rest mesh's LOD. `out` is resized. Pure.
void rebaseLod(const Skeleton& s, std::span<const BranchFrame> frames, std::span<const BranchLod> lod,
               std::vector<BranchLod>& out);

}  // namespace seedwood::core
