// CPU reference of the GPU path's vertex shader (editor/render/shaders.cpp, kRestMeshVertexShader): the same
// expressions in the same order, so a test can hold the shader's output against the CPU mesher's.
#include "mesh/pose_rest_mesh.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace seedwood::core {

void poseRestLeaf(const RestLeaf& leaf, const PaletteEntry& e, glm::vec2 uv, glm::vec3& position, glm::vec3& normal) {
  const glm::vec3 p = rotateByQuaternion(e.rotation, leaf.point) + glm::vec3(e.translation);
  const glm::vec3 t = rotateByQuaternion(e.rotation, leaf.tangent);
  glm::vec3 u = rotateByQuaternion(e.rotation, leaf.lean);
  u.z -= leaf.droopSin;
  const glm::vec3 c = glm::cross(u, t);
  const float uu = glm::dot(u, u), cc = glm::dot(c, c);
  const glm::vec3 dir = u * (1.0f / std::sqrt(uu));
  const glm::vec3 side = cc > 1e-8f * uu ? c * (1.0f / std::sqrt(cc)) : rotateByQuaternion(e.rotation, leaf.across);
  normal = glm::cross(side, dir);
  if (normal.z < 0.0f) normal = -normal;
  position = p + (uv.y * leaf.length) * dir + ((2.0f * uv.x - 1.0f) * leaf.halfWidth) * side;
}

void poseRestMesh(const RestMesh& rest, std::span<const PaletteEntry> palette, Mesh& out) {
  auto appendIndices = [](const MeshPart& from, MeshPart& to, size_t first) {
    const size_t at = to.indices.size();
    to.indices.resize(at + from.indices.size());
    for (size_t k = 0; k < from.indices.size(); ++k) to.indices[at + k] = from.indices[k] + static_cast<uint32_t>(first);
  };
  const MeshPart& bark = rest.mesh.bark;
  const size_t barkAt = out.bark.vertices.size();
  out.bark.vertices.resize(barkAt + bark.vertices.size());
  for (size_t v = 0; v < bark.vertices.size(); ++v) {
    const MeshVertex& r = bark.vertices[v];
    const PaletteEntry& e = palette[rest.boneOf[rest.barkBranch[v]]];
    out.bark.vertices[barkAt + v] =
        MeshVertex{rotateByQuaternion(e.rotation, r.position) + glm::vec3(e.translation) + glm::vec3(e.barkShift),
                   rotateByQuaternion(e.rotation, r.normal), r.uv, r.color};
  }
  appendIndices(bark, out.bark, barkAt);

  const MeshPart& leaves = rest.mesh.leaves;
  const size_t leafAt = out.leaves.vertices.size();
  out.leaves.vertices.resize(leafAt + leaves.vertices.size());
  for (size_t v = 0; v < leaves.vertices.size(); ++v) {
    const MeshVertex& r = leaves.vertices[v];
    const RestLeaf& leaf = rest.leaves[v / 4];
    MeshVertex& o = out.leaves.vertices[leafAt + v];
    poseRestLeaf(leaf, palette[rest.boneOf[leaf.branch]], r.uv, o.position, o.normal);
    o.uv = r.uv;
    o.color = r.color;
  }
  appendIndices(leaves, out.leaves, leafAt);
}

void poseRestLeaf(const PackedRestMesh& rest, const PackedLeaf& leaf, const PaletteEntry& e, glm::vec2 uv,
                  glm::vec3& position, glm::vec3& normal) {
  const RestLeaf decoded{rest.position(leaf.point),        rest.droopSin,
                         decodeOctahedral(leaf.tangent),   decodeHalf(leaf.length),
                         decodeOctahedral(leaf.lean) * rest.droopCos, decodeHalf(leaf.halfWidth),
                         decodeOctahedral(leaf.across),    0};
  poseRestLeaf(decoded, e, uv, position, normal);
}

void poseRestMesh(const PackedRestMesh& rest, std::span<const PaletteEntry> palette, Mesh& out) {
  const size_t barkAt = out.bark.vertices.size();
  out.bark.vertices.resize(barkAt + rest.bark.size());
  for (size_t v = 0; v < rest.bark.size(); ++v) {
    const PackedBarkVertex& r = rest.bark[v];
    const PaletteEntry& e = palette[r.bone];
    out.bark.vertices[barkAt + v] =
        MeshVertex{rotateByQuaternion(e.rotation, rest.position(r.position)) + glm::vec3(e.translation) +
                       glm::vec3(e.barkShift),
                   rotateByQuaternion(e.rotation, decodeOctahedral(r.normal)),
                   glm::vec2(decodeHalf(r.uv[0]), decodeHalf(r.uv[1])), r.color};
  }
  const size_t indexAt = out.bark.indices.size();
  out.bark.indices.resize(indexAt + rest.indexCount());
  for (size_t k = 0; k < rest.indices16.size(); ++k) out.bark.indices[indexAt + k] = rest.indices16[k] + static_cast<uint32_t>(barkAt);
  for (size_t k = 0; k < rest.indices32.size(); ++k) out.bark.indices[indexAt + k] = rest.indices32[k] + static_cast<uint32_t>(barkAt);

  // Each quad as the CPU mesher writes it: corners (0,0) (1,0) (1,1) (0,1), triangles 0 1 2 and 0 2 3.
  constexpr glm::vec2 kCorners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const PackedLeaf& leaf : rest.leaves) {
    const auto base = static_cast<uint32_t>(out.leaves.vertices.size());
    for (const glm::vec2 uv : kCorners) {
      MeshVertex o;
      poseRestLeaf(rest, leaf, palette[leaf.bone], uv, o.position, o.normal);
      o.uv = uv;
      o.color = leaf.color;
      out.leaves.vertices.push_back(o);
    }
    for (const uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) out.leaves.indices.push_back(base + k);
  }
}

}  // namespace seedwood::core
