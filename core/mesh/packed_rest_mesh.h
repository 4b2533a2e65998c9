#pragma once
/// The GPU path's compact vertex format (docs/gpu-path.md, "Quantized vertices"): a RestMesh packed into
/// 20-byte bark vertices and 28-byte leaf instances with meshoptimizer's quantizers, what a renderer uploads
/// when a tree's rest mesh is rebuilt (the editor's renderer does; docs/runtime.md documents the layout).
/// - positions: unsigned 16-bit normalised in the tree's rest box (`boxMin` + q / 65535 · `boxExtent`): the
///   error is at most half a step, 7.6e-6 of the box per axis, wherever the vertex is (half floats would be
///   15.6 mm apart from 16 m up, more than a twig's radius);
/// - unit vectors (normals, leaf tangent, lean and side): octahedral, two signed 16-bit normalised values
///   (meshopt_encodeFilterOct), within 1e-4 rad;
/// - bark uv and leaf sizes: half floats (meshopt_quantizeHalf), relative error at most 2^-11 (uv.y is an arc
///   length in circumferences, unbounded, so not unorm);
/// - colour RGBA8 as in MeshVertex; the palette entry as a 16-bit bone.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "mesh/rest_mesh.h"

namespace seedwood::core {

/// One bark vertex of a packed rest mesh, 20 bytes. Vertex v of RestMesh::mesh.bark.
struct PackedBarkVertex {
  uint16_t position[3];  ///< unorm16 in the box: PackedRestMesh::position()
  uint16_t bone;         ///< the palette entry (RestMesh::boneOf of its branch)
  int16_t normal[2];     ///< octahedral snorm16: decodeOctahedral()
  uint16_t uv[2];        ///< half floats: around, along (MeshVertex::uv)
  uint32_t color;        ///< RGBA8, R in the low byte (MeshVertex::color)
};
static_assert(sizeof(PackedBarkVertex) == 20);

/// One leaf quad of a packed rest mesh, 28 bytes: RestLeaf without its droop (PackedRestMesh's, per tree)
/// and with the quad's colour. Drawn as a 4-vertex strip, the corners from the vertex id.
struct PackedLeaf {
  uint16_t point[3];     ///< unorm16 in the box: the attachment point
  uint16_t bone;         ///< the palette entry
  int16_t tangent[2];    ///< octahedral snorm16: the branch tangent
  int16_t lean[2];       ///< octahedral snorm16: the leaf direction before the droop, unit (× droopCos)
  int16_t across[2];     ///< octahedral snorm16: the side used when the leaf points along the branch
  uint16_t length;       ///< half float, m
  uint16_t halfWidth;    ///< half float, m
  uint32_t color;        ///< RGBA8 of the quad's vertices
};
static_assert(sizeof(PackedLeaf) == 28);

/// A rest mesh in the compact format. Indices stay those of RestMesh::mesh.bark, 16-bit when the tree has at
/// most 65,536 bark vertices (`indices16`), else 32-bit (`indices32`); one of the two is empty.
struct PackedRestMesh {
  glm::vec3 boxMin{0.0f};     ///< m, tree-local: the rest box of bark vertices and leaf points
  glm::vec3 boxExtent{0.0f};  ///< m, its size per axis
  float droopSin = 0;         ///< the tree's leaf droop (RestLeaf::droopSin)
  float droopCos = 1;         ///< |RestLeaf::lean|: cos of the droop
  float leafReach = 0;        ///< m, the largest length + half width of a leaf: how far a quad reaches past the box
  std::vector<PackedBarkVertex> bark;
  std::vector<uint16_t> indices16;
  std::vector<uint32_t> indices32;
  std::vector<PackedLeaf> leaves;
  [[nodiscard]] size_t indexCount() const { return indices16.size() + indices32.size(); }
  /// Bytes a renderer uploads for it: vertices, indices, leaf instances.
  [[nodiscard]] size_t uploadBytes() const {
    return bark.size() * sizeof(PackedBarkVertex) + indices16.size() * sizeof(uint16_t) +
           indices32.size() * sizeof(uint32_t) + leaves.size() * sizeof(PackedLeaf);
  }
  /// Bytes its buffers hold (capacities).
  [[nodiscard]] size_t capacityBytes() const {
    return bark.capacity() * sizeof(PackedBarkVertex) + indices16.capacity() * sizeof(uint16_t) +
           indices32.capacity() * sizeof(uint32_t) + leaves.capacity() * sizeof(PackedLeaf);
  }
  /// The tree-local position of a packed point: the shader's expression.
  [[nodiscard]] glm::vec3 position(const uint16_t q[3]) const;
};

/// Packs `rest` into `out` (buffers sized exactly: a larger capacity is released). Pure apart from writing `out`:
/// beginPackRestMesh, then packRestMeshRange over the whole mesh.
void packRestMesh(const RestMesh& rest, PackedRestMesh& out);
/// packRestMesh's first step: the box, droop and leaf reach of the whole of `rest`, and `out`'s buffers sized.
void beginPackRestMesh(const RestMesh& rest, PackedRestMesh& out);
/// Its second step for the part of `rest` from `from` to `to` (bark vertices and indices, leaf quads: counts as
/// RestMeshRange::at, a prefix of the mesh each). Parts write disjoint elements, so they may be packed in any
/// order or on any threads (GpuForest packs a rebuild in its writing ranges): the same bytes as packRestMesh.
void packRestMeshRange(const RestMesh& rest, const MeshCounts& from, const MeshCounts& to, PackedRestMesh& out);

/// The unit vector of an octahedral snorm16 pair: the shader's decoding (the inverse of
/// meshopt_encodeFilterOct at 16 bits).
[[nodiscard]] glm::vec3 decodeOctahedral(const int16_t e[2]);
/// A half float's value.
[[nodiscard]] float decodeHalf(uint16_t h);

}  // namespace seedwood::core
