#pragma once
/// Renderable geometry of trees: the one vertex format shared by the core mesher, the
/// renderer and any game runtime. Layout is documented in docs/architecture.md.
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <seedwood/math/color.h>

namespace seedwood::core {

/// One vertex, 36 bytes, tightly packed. World coordinates (z up), metres.
/// - bark: uv.x goes once around the branch, uv.y = arc length / (pi * mean diameter) so bark is not stretched;
///   color = bark RGBA8 (A = 255).
/// - leaves: uv is the leaf quad's (0,0) base-left .. (1,1) tip-right; color RGB = leaf tint,
///   A = leaf shape * 255 (0 needle, 128 elliptic, 255 round), which the renderer turns into an alpha mask.
struct MeshVertex {
  glm::vec3 position;
  glm::vec3 normal;    ///< unit length
  glm::vec2 uv;
  uint32_t color;      ///< RGBA8, R in the low byte
};
static_assert(sizeof(MeshVertex) == 36);

/// std::allocator, except that value-initialising an element (what vector::resize(n) does) leaves it
/// uninitialised. The mesher sizes its buffers and then writes every element; zero-filling them first
/// wrote every mesh byte twice, the first time serially in the forest. Every other construction
/// (push_back, resize(n, value), copies) is std::allocator's.
template <class T>
struct NoZeroFillAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = NoZeroFillAllocator<U>;
  };
  NoZeroFillAllocator() = default;
  template <class U>
  NoZeroFillAllocator(const NoZeroFillAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A mesh buffer: a std::vector whose resize(n) does not zero the new elements (they are written next).
template <class T>
using MeshBuffer = std::vector<T, NoZeroFillAllocator<T>>;

/// Indexed triangle list (counter-clockwise front faces).
struct MeshPart {
  MeshBuffer<MeshVertex> vertices;  ///< resize(n) leaves new vertices uninitialised: write them all
  MeshBuffer<uint32_t> indices;     ///< likewise
  void clear() { vertices.clear(); indices.clear(); }  ///< keeps capacity: no reallocation next frame
  /// Sizes both buffers for a mesher to write, keeping a quarter of headroom when they must grow: a frame
  /// slightly larger than the last then does not reallocate (and fault in) the whole mesh again.
  void resizeForWrite(size_t vertexCount, size_t indexCount) {
    auto grow = [](auto& buffer, size_t n) {
      if (n > buffer.capacity()) buffer.reserve(n + n / 4);
      buffer.resize(n);
    };
    grow(vertices, vertexCount);
    grow(indices, indexCount);
  }
};

/// A tree's (or a whole forest's) geometry: opaque bark and alpha-tested leaves, drawn separately.
struct Mesh {
  MeshPart bark;
  MeshPart leaves;
  void clear() { bark.clear(); leaves.clear(); }
  [[nodiscard]] size_t triangleCount() const { return (bark.indices.size() + leaves.indices.size()) / 3; }
  [[nodiscard]] size_t vertexCount() const { return bark.vertices.size() + leaves.vertices.size(); }
};

}  // namespace seedwood::core
