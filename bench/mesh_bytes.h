#pragma once
/// Bytes of a mesh, as the benchmarks count them.
#include <cstddef>
#include <cstdint>

#include <seedwood/mesh/mesh.h>

namespace seedwood::bench {

/// What the mesher wrote (vertices and indices): what a renderer uploads of a CPU-meshed frame.
[[nodiscard]] inline size_t meshBytes(const core::Mesh& m) {
  return m.vertexCount() * sizeof(core::MeshVertex) + (m.bark.indices.size() + m.leaves.indices.size()) * sizeof(uint32_t);
}

/// What the mesh holds (its buffers' capacities).
[[nodiscard]] inline size_t meshCapacityBytes(const core::Mesh& m) {
  return (m.bark.vertices.capacity() + m.leaves.vertices.capacity()) * sizeof(core::MeshVertex) +
         (m.bark.indices.capacity() + m.leaves.indices.capacity()) * sizeof(uint32_t);
}

}  // namespace seedwood::bench
