#pragma once
/// The CPU reference of the GPU path's vertex shader (docs/gpu-path.md): a rest mesh bent by its branch
/// palette into world space, vertex for vertex what the shader computes. For tests and for runtimes without
/// the shader; the GPU path itself never builds this mesh.
#include <span>

#include "mesh/branch_palette.h"
#include "mesh/mesh.h"
#include "mesh/packed_rest_mesh.h"
#include "mesh/rest_mesh.h"

namespace seedwood::core {

/// Appends `rest` posed by `palette` (writeBranchPalette for the same rest mesh) to `out`: the same
/// vertices and triangles as the CPU mesher for that pose at the rest mesh's LOD, within float rounding.
void poseRestMesh(const RestMesh& rest, std::span<const PaletteEntry> palette, Mesh& out);

/// The world position of corner `uv` ((0,0) base-left .. (1,1) tip-right) and the normal of a rest leaf
/// moved by palette entry `e`: writeLeaf's construction. Pure.
void poseRestLeaf(const RestLeaf& leaf, const PaletteEntry& e, glm::vec2 uv, glm::vec3& position, glm::vec3& normal);

/// The same for the compact format (packRestMesh of that rest mesh): what the shader computes from the
/// quantized vertices, decoded as it decodes them. The output has the CPU mesher's vertices and indices
/// (four corners and six indices per leaf quad), within the quantization's error (docs/gpu-path.md).
void poseRestMesh(const PackedRestMesh& rest, std::span<const PaletteEntry> palette, Mesh& out);

/// poseRestLeaf for a packed leaf of `rest`. Pure.
void poseRestLeaf(const PackedRestMesh& rest, const PackedLeaf& leaf, const PaletteEntry& e, glm::vec2 uv,
                  glm::vec3& position, glm::vec3& normal);

}  // namespace seedwood::core
