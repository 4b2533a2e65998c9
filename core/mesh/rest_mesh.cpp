// The rest mesh of the GPU path (docs/gpu-path.md): the CPU mesher run once on the tree's rest frames at a
// frozen LOD, plus per vertex its branch and per leaf quad the inputs of writeLeaf in tree-local space.
#include "mesh/rest_mesh.h"

#include <algorithm>
#include <cmath>

#include "lod/leaf_thinning.h"
#include "skeleton/pose.h"

namespace seedwood::core {

size_t RestMesh::capacityBytes() const {
  return mesh.bark.vertices.capacity() * sizeof(MeshVertex) + mesh.bark.indices.capacity() * sizeof(uint32_t) +
         mesh.leaves.vertices.capacity() * sizeof(MeshVertex) + mesh.leaves.indices.capacity() * sizeof(uint32_t) +
         barkBranch.capacity() * sizeof(BranchIndex) + leaves.capacity() * sizeof(RestLeaf) +
         boneOf.capacity() * sizeof(uint32_t) + restFrames.capacity() * sizeof(BranchFrame) +
         restShift.capacity() * sizeof(glm::vec3) + lod.capacity() * sizeof(BranchLod);
}

uint32_t boneCountFor(const Skeleton& s, uint32_t restFrom) {
  const auto n = static_cast<uint32_t>(s.branches.size());
  return n == 0 ? 0 : std::clamp(restFrom, 1u, std::min(n, kMaxBones));
}

void rebaseLod(const Skeleton& s, std::span<const BranchFrame> frames, std::span<const BranchLod> lod,
               std::vector<BranchLod>& out) {
  out.assign(lod.begin(), lod.end());
  for (size_t i = 0; i < out.size(); ++i) {
    const BranchIndex p = s.branches[i].parent;
    if (p == kNoBranch) {
      out[i].base = frames[i].origin;
      continue;
    }
    // selectLod's expression, operation for operation (a mother at full size in place gives frames[i].origin).
    const BranchLod& m = out[p];
    const glm::vec3 offset = frames[i].origin - frames[p].origin;
    out[i].base = frames[i].origin + (m.base - frames[p].origin) + (m.scale - 1.0f) * offset;
  }
}

void buildRestMesh(const Skeleton& s, float scale, std::span<const BranchLod> lod, std::span<const BranchIndex> drawn,
                   const LeafCache& leaves, uint32_t boneCount, RestMesh& out) {
  const size_t n = s.branches.size();
  boneCount = std::min<uint32_t>(boneCount, static_cast<uint32_t>(n));
  if (out.restFrames.size() != n || out.scale != scale) {  // pose-independent: once per skeleton and scale
    Pose pose;
    restPose(s, pose);
    forwardKinematics(s, pose, BranchFrame{}, scale, out.restFrames);
  }
  out.scale = scale;
  out.boneCount = boneCount;
  rebaseLod(s, out.restFrames, lod, out.lod);

  out.boneOf.resize(n);
  for (size_t i = 0; i < n; ++i) {
    out.boneOf[i] = i < boneCount || s.branches[i].parent == kNoBranch ? static_cast<uint32_t>(i)
                                                                       : out.boneOf[s.branches[i].parent];
  }
  out.restShift.resize(boneCount);
  for (uint32_t b = 0; b < boneCount; ++b) out.restShift[b] = out.lod[b].base - out.restFrames[b].origin;

  out.mesh.clear();
  const MeshCounts counts = meshCounts(s, out.lod, drawn);
  out.mesh.bark.resizeForWrite(counts.barkVertices, counts.barkIndices);
  out.mesh.leaves.resizeForWrite(counts.leafVertices, counts.leafIndices);
  writeMesh(s, out.restFrames, scale, out.lod, drawn, leaves, MeshCounts{}, out.mesh);

  // Per bark vertex its branch, per leaf quad writeLeaf's inputs: the mesher's order (drawn branches, bark
  // then leaves by thinning rank) and its expressions for the quad's growth.
  out.barkBranch.resize(counts.barkVertices);
  out.leaves.resize(counts.leafVertices / 4);
  const float droopSin = std::sin(s.leafDroop);
  const float crownFade = out.lod.empty() ? 0.0f : out.lod[0].scale;
  size_t vertex = 0, quad = 0;
  // The kept ranks of one branch, from the cache where it holds them (head or full); per thread, capacity kept.
  thread_local std::vector<LeafLocal> local;
  for (const BranchIndex i : drawn) {
    const std::span<const BranchIndex> one(&i, 1);
    const MeshCounts c = meshCounts(s, out.lod, one);
    std::fill_n(out.barkBranch.begin() + static_cast<std::ptrdiff_t>(vertex), c.barkVertices, i);
    vertex += c.barkVertices;
    const uint32_t kept = lodLeavesDrawn(s, out.lod, i);
    if (kept == 0) continue;
    const Branch& b = s.branches[i];
    const BranchFrame& f = out.restFrames[i];
    const float offset = LeafOrder::offsetOf(b.leafCount, i);
    const float t = leafThreshold(out.lod[i].leafDensity);
    const float grow = crownFade * leafGrow(out.lod[i].leafDensity);
    local.resize(kept);
    branchLeafLocals(s, i, leaves, local);
    for (uint32_t m = 0; m < kept; ++m) {
      const float w = std::max(leafWeight(t, LeafOrder::keyOf(offset, b.leafCount, m)), 0.0f);
      const float g = grow * w;
      const LeafLocal& l = local[m];
      out.leaves[quad++] = RestLeaf{f.origin + scale * (f.rotation * l.point),
                                    droopSin,
                                    f.rotation * l.tangent,
                                    scale * l.length * g,
                                    f.rotation * l.lean,
                                    scale * l.halfWidth * g,
                                    f.rotation * l.across,
                                    i};
    }
  }
}

}  // namespace seedwood::core
