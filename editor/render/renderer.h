#pragma once
#include <cstddef>
#include <span>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <utility>
#include <vector>

#include "forest/gpu_forest.h"
#include "view/camera.h"
#include "mesh/mesh.h"
#include "mesh/packed_rest_mesh.h"
#include "render/gl.h"
#include "render/line_vertex.h"
#include "render/render_settings.h"

namespace seedwood::editor {

/// What the last draw() did, for overlays and tests.
struct RenderStats {
  size_t triangles = 0;          ///< bark + leaf triangles drawn
  size_t vertices = 0;           ///< bark + leaf vertices uploaded
  size_t uploadedBytes = 0;      ///< every byte sent this frame (meshes, palette)
  size_t meshBytes = 0;          ///< of which vertex + index bytes (CPU path: the whole mesh; GPU path: rebuilt rest meshes)
  size_t paletteBytes = 0;       ///< of which branch palette bytes (GPU path)
  bool shadowReused = false;     ///< GPU path: nothing that casts moved, the last shadow map was kept
  bool shadowStale = false;      ///< the casters moved but last frame's shadow map was kept (shadowReuseFrames)
  float shadowRadius = 0.0f;     ///< m, radius the shadow map covered (0 when shadows were off)
};

/// Draws tree meshes with sky, ground, sun shadows and debug lines into the currently bound framebuffer.
/// Owns its GL objects; needs one context, current for every call. Not copyable.
class Renderer {
 public:
  Renderer() = default;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();  ///< calls shutdown(); the context must still be current if init() succeeded

  /// Compiles the shaders and creates buffers. Precondition: a GL 3.3 core context is current and glad is
  /// loaded. Returns false with `*error` set (shader log) on failure; then nothing is left allocated.
  [[nodiscard]] bool init(std::string* error);
  /// Uploads `mesh` (rebuilt every frame by design: buffers are orphaned by an invalidating map and only ever
  /// grow) and draws the frame into the bound draw framebuffer, viewport width x height pixels. `lines` are
  /// pairs of segment ends.
  /// GL state afterwards: depth test, culling and blending off, the same framebuffer bound.
  void draw(const core::Mesh& mesh, const core::Camera& cam, int width, int height, const RenderSettings& s,
            std::span<const LineVertex> lines = {});
  /// The GPU path (docs/gpu-path.md): draws the trees of `gpu`'s last prepare(), each rest mesh uploaded
  /// once per version and bent by the palette in the vertex shader; only the palette is sent every frame.
  /// Otherwise the same frame as draw(mesh, …).
  void draw(const core::GpuForest& gpu, const core::Camera& cam, int width, int height, const RenderSettings& s,
            std::span<const LineVertex> lines = {});
  /// Frees the rest meshes of the GPU path: the next draw(gpu, …) uploads every tree again. For a new
  /// GpuForest (whose versions start over).
  void forgetRestMeshes();
  /// Frees every GL object. Safe to call twice or without init().
  void shutdown();

  /// Statistics of the last draw().
  [[nodiscard]] const RenderStats& stats() const { return stats_; }

 private:
  /// A vertex + index buffer pair with its VAO; capacities only grow.
  struct GpuMesh {
    GLuint vao = 0, vbo = 0, ibo = 0;
    size_t vboCapacity = 0, iboCapacity = 0;  ///< bytes
    GLsizei indexCount = 0;
  };

  /// A tree's rest mesh on the GPU, packed (core/mesh/packed_rest_mesh.h): bark vertices and leaf instances.
  struct GpuRestTree {
    GLuint barkVao = 0, barkVbo = 0, barkIbo = 0, leafVao = 0, leafVbo = 0;
    GLsizei barkIndices = 0, leafCount = 0;
    bool wideIndices = false;  ///< 32-bit bark indices (more than 65,536 bark vertices), else 16-bit
    glm::vec3 boxMin{0.0f}, boxExtent{0.0f};  ///< the packed positions' box
    float droopCos = 1;
    uint32_t version = 0;
    bool uploaded = false;
    glm::vec3 center{0.0f};  ///< tree-local centre of its bounding box
    float radius = 0;        ///< m, half its diagonal
    float droopSin = 0;
  };
  /// Axis-aligned bounds of what casts shadows.
  struct CasterBounds {
    glm::vec3 min{1e30f}, max{-1e30f};
  };

  void uploadPart(GpuMesh& gpu, const core::MeshPart& part);
  void uploadRestTree(GpuRestTree& tree, const core::PackedRestMesh& packed, uint32_t version);
  void drawFrame(const CasterBounds& bounds, const core::Camera& cam, int width, int height, const RenderSettings& s);
  /// Issues the tree draw calls of the current source (CPU mesh or rest meshes) for one pass.
  void drawTrees(bool bark, bool shadow, GLuint program);
  void uploadLines(std::span<const LineVertex> lines);
  bool ensureShadowMap(int size);
  /// Light view-projection covering the shadow casters; returns the covered radius in m.
  float fitShadow(const CasterBounds& bounds, const core::Camera& cam, const RenderSettings& s,
                  glm::mat4& lightViewProj);
  void drawShadowPass(const glm::mat4& lightViewProj);
  void setSceneUniforms(GLuint program, const glm::mat4& viewProj, const glm::vec3& eye, const RenderSettings& s,
                        const glm::mat4& lightViewProj, bool shadowsOn, float shadowTexelWorld);

  bool initialized_ = false;
  GLuint skyProgram_ = 0, groundProgram_ = 0, barkProgram_ = 0, leafProgram_ = 0;
  GLuint shadowBarkProgram_ = 0, shadowLeafProgram_ = 0, lineProgram_ = 0;
  GLuint restBarkProgram_ = 0, restLeafProgram_ = 0, restShadowBarkProgram_ = 0, restShadowLeafProgram_ = 0;
  std::vector<GpuRestTree> restTrees_;         ///< per tree of the forest drawn by the GPU path
  std::vector<std::pair<float, uint32_t>> nearness_;  ///< draw(gpu, …): (distance, tree), scratch
  std::vector<uint32_t> nearFirst_;            ///< draw(gpu, …): the drawn trees, nearest first (colour pass)
  const core::GpuForest* restSource_ = nullptr;  ///< during draw(gpu, …): the trees to draw
  GLuint paletteBuffer_ = 0, paletteTexture_ = 0;
  size_t paletteCapacity_ = 0;  ///< bytes
  GpuMesh bark_, leaves_;
  GLuint lineVao_ = 0, lineVbo_ = 0;
  size_t lineCapacity_ = 0;  ///< bytes
  GLsizei lineVertexCount_ = 0;
  GLuint emptyVao_ = 0;      ///< core profile needs a VAO bound even for attribute-less draws
  GLuint shadowFbo_ = 0, shadowTexture_ = 0;
  int shadowSize_ = 0;
  /// What the shadow map holds (GPU path): light, trees with their rest-mesh versions, palette. Equal this
  /// frame: the shadow pass is skipped. Cleared by every CPU-path draw.
  struct ShadowKey {
    glm::mat4 light{0.0f};
    int size = 0;
    std::vector<uint32_t> trees;  ///< (tree, version) pairs
    std::vector<core::PaletteEntry> palette;
    bool valid = false;
  } shadowKey_;
  /// Whether the shadow map already holds this frame's casters (and records them as held when not).
  bool shadowUpToDate(const glm::mat4& lightViewProj);
  glm::mat4 lastShadowLight_{0.0f};  ///< the light of the last shadow pass drawn
  int lastShadowSize_ = 0;
  int shadowAge_ = 0;                ///< frames the shadow map has been kept although its casters moved
  RenderStats stats_;
};

}  // namespace seedwood::editor
