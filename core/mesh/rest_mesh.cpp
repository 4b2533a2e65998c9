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
         leafColor.capacity() * sizeof(uint32_t) +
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

namespace {

/// Sizes `v` to n, reallocating when it must grow or (unless `keep`) holds more than 1.5 n (plus a little): to
/// exactly n, or with `keep` (a buffer reused for one build after another) to 1.5 n, so that a near tree
/// rebuilt a little larger as the camera walks up to it does not reallocate, and fault in, every page again.
template <class V>
void fit(V& v, size_t n, bool keep) {
  if (n > v.capacity() || (!keep && v.capacity() > n + n / 2 + 16)) {
    V fresh;
    fresh.reserve(keep ? n + n / 2 : n);
    v.swap(fresh);
  }
  v.resize(n);
}

}  // namespace

MeshCounts beginRestMesh(const Skeleton& s, float scale, std::span<const BranchLod> lod,
                         std::span<const BranchIndex> drawn, uint32_t boneCount, RestMesh& out,
                         RestMeshBuffers buffers) {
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

  const MeshCounts counts = meshCounts(s, out.lod, drawn);
  const bool keep = buffers.keepCapacity;
  out.leafQuads = buffers.leafQuads;
  fit(out.mesh.bark.vertices, counts.barkVertices, keep);
  fit(out.mesh.bark.indices, counts.barkIndices, keep);
  fit(out.mesh.leaves.vertices, out.leafQuads ? counts.leafVertices : 0, keep);
  fit(out.mesh.leaves.indices, out.leafQuads ? counts.leafIndices : 0, keep);
  fit(out.barkBranch, counts.barkVertices, keep);
  fit(out.leaves, counts.leafVertices / 4, keep);
  fit(out.leafColor, counts.leafVertices / 4, keep);
  out.counts = counts;
  return counts;
}

void splitRestMesh(const Skeleton& s, const RestMesh& rest, std::span<const BranchIndex> drawn, size_t vertices,
                   std::vector<RestMeshRange>& out) {
  out.clear();
  RestMeshRange range;
  MeshCounts at;
  for (size_t k = 0; k < drawn.size(); ++k) {
    const MeshCounts c = meshCounts(s, rest.lod, drawn.subspan(k, 1));
    at.barkVertices += c.barkVertices, at.barkIndices += c.barkIndices;
    at.leafVertices += c.leafVertices, at.leafIndices += c.leafIndices;
    ++range.count;
    const size_t written = (at.barkVertices - range.at.barkVertices) + (at.leafVertices - range.at.leafVertices);
    if (written >= vertices || k + 1 == drawn.size()) {
      out.push_back(range);
      range = RestMeshRange{static_cast<uint32_t>(k + 1), 0, at};
    }
  }
}

void writeRestMesh(const Skeleton& s, std::span<const BranchIndex> drawn, const RestMeshRange& range,
                   const LeafSource& leaves, RestMesh& out) {
  const std::span<const BranchIndex> part = drawn.subspan(range.first, range.count);
  const float scale = out.scale;
  writeBark(s, out.restFrames, scale, out.lod, part, range.at, out.mesh);

  // Per bark vertex its branch, per leaf quad its vertices and writeLeaf's inputs: the mesher's order (drawn
  // branches, bark then leaves by thinning rank) and its expressions for the quad's growth, from one LeafLocal.
  const float droopSin = std::sin(s.leafDroop);
  const float crownFade = out.lod.empty() ? 0.0f : out.lod[0].scale;
  size_t vertex = range.at.barkVertices, quad = range.at.leafVertices / 4;
  MeshVertex* const leafVertices = out.mesh.leaves.vertices.data();
  uint32_t* const leafIndices = out.mesh.leaves.indices.data();
  // The kept ranks of one branch, from the cache where it holds them (head or full); per thread, capacity kept.
  thread_local std::vector<LeafLocal> local;
  for (const BranchIndex i : part) {
    const MeshCounts c = meshCounts(s, out.lod, std::span<const BranchIndex>(&i, 1));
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
      if (out.leafQuads) {
        writeLeafQuad(l, f, scale, droopSin, g, static_cast<uint32_t>(4 * quad), leafVertices + 4 * quad,
                      leafIndices + 6 * quad);
      }
      out.leafColor[quad] = l.color;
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

void buildRestMesh(const Skeleton& s, float scale, std::span<const BranchLod> lod, std::span<const BranchIndex> drawn,
                   const LeafCache& leaves, uint32_t boneCount, RestMesh& out) {
  beginRestMesh(s, scale, lod, drawn, boneCount, out);
  writeRestMesh(s, drawn, RestMeshRange{0, static_cast<uint32_t>(drawn.size()), MeshCounts{}}, LeafSource{&leaves}, out);
}

void releaseRestVertices(RestMesh& rest) {
  rest.mesh = Mesh{};
  std::vector<BranchIndex>().swap(rest.barkBranch);
  std::vector<RestLeaf>().swap(rest.leaves);
  std::vector<uint32_t>().swap(rest.leafColor);
}

void swapRestVertices(RestMesh& a, RestMesh& b) {
  std::swap(a.mesh, b.mesh);
  a.barkBranch.swap(b.barkBranch);
  a.leaves.swap(b.leaves);
  a.leafColor.swap(b.leafColor);
}

}  // namespace seedwood::core
