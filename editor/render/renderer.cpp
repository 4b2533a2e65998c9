#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/link_program.h"
#include "render/shaders.h"

namespace seedwood::editor {
namespace {

/// Points the VAO's attributes 0..3 at a MeshVertex buffer bound to GL_ARRAY_BUFFER.
void setMeshVertexLayout() {
  constexpr GLsizei kStride = sizeof(core::MeshVertex);
  const auto offset = [](size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(core::MeshVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(core::MeshVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(core::MeshVertex, uv)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, kStride, offset(offsetof(core::MeshVertex, color)));
}

/// Refills the buffer bound to `target` with `bytes` from `data`, orphaning its old contents: the mapping
/// invalidates the whole buffer, so the driver may hand out fresh storage instead of waiting for the GPU.
/// (glBufferData(nullptr) orphaning measured 50x slower on llvmpipe: it reallocates.) Capacity grows by
/// 1.5x steps and never shrinks.
void streamBuffer(GLenum target, size_t bytes, const void* data, size_t& capacity) {
  if (bytes == 0) return;
  if (bytes > capacity) {
    capacity = std::max(bytes, capacity + capacity / 2);
    glBufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
  }
  void* mapped =
      glMapBufferRange(target, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
  if (mapped != nullptr) {
    std::memcpy(mapped, data, bytes);
    if (glUnmapBuffer(target) == GL_TRUE) return;
  }
  glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);  // mapping failed or its storage was lost
}

void setVec3(GLuint program, const char* name, const glm::vec3& v) {
  glUniform3fv(glGetUniformLocation(program, name), 1, glm::value_ptr(v));
}
void setMat4(GLuint program, const char* name, const glm::mat4& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, glm::value_ptr(m));
}
void setFloat(GLuint program, const char* name, float v) { glUniform1f(glGetUniformLocation(program, name), v); }
void setInt(GLuint program, const char* name, int v) { glUniform1i(glGetUniformLocation(program, name), v); }

void deleteProgram(GLuint& program) {
  if (program != 0) glDeleteProgram(program);
  program = 0;
}

template <class Bounds>
void growBounds(Bounds& b, const core::MeshPart& part) {
  for (const core::MeshVertex& v : part.vertices) {
    b.min = glm::min(b.min, v.position);
    b.max = glm::max(b.max, v.position);
  }
}

constexpr GLint kShadowTextureUnit = 1;
constexpr GLint kPaletteTextureUnit = 2;

}  // namespace

Renderer::~Renderer() { shutdown(); }

bool Renderer::init(std::string* error) {
  if (initialized_) return true;
  if (!GLAD_GL_VERSION_3_3) {
    if (error) *error = "Renderer::init: no OpenGL 3.3 context (is a context current and glad loaded?)";
    return false;
  }
  struct ProgramSpec {
    GLuint* program;
    const char* label;
    std::vector<const char*> vertex;
    std::vector<const char*> fragment;
  };
  const ProgramSpec specs[] = {
      {&skyProgram_, "sky", {kGlslVersion, kGlslCommon, kSkyVertexShader},
       {kGlslVersion, kGlslCommon, kGlslLighting, kSkyFragmentShader}},
      {&groundProgram_, "ground", {kGlslVersion, kGlslCommon, kGroundVertexShader},
       {kGlslVersion, kGlslCommon, kGlslLighting, kGroundFragmentShader}},
      {&barkProgram_, "bark", {kGlslVersion, kGlslCommon, kGlslMeshOutput, kMeshVertexShader},
       {kGlslVersion, kGlslCommon, kGlslLighting, kBarkFragmentShader}},
      {&leafProgram_, "leaf", {kGlslVersion, kGlslCommon, kGlslMeshOutput, kMeshVertexShader},
       {kGlslVersion, kGlslCommon, kGlslLighting, kGlslLeafShape, kLeafFragmentShader}},
      {&restBarkProgram_, "rest bark", {kGlslVersion, kGlslCommon, kGlslMeshOutput, kGlslPalette, kGlslPackedRest, kRestBarkVertexShader},
       {kGlslVersion, kGlslCommon, kGlslLighting, kBarkFragmentShader}},
      {&restLeafProgram_, "rest leaf", {kGlslVersion, kGlslCommon, kGlslMeshOutput, kGlslPalette, kGlslPackedRest, kRestLeafVertexShader},
       {kGlslVersion, kGlslCommon, kGlslLighting, kGlslLeafShape, kLeafFragmentShader}},
      {&restShadowBarkProgram_, "rest bark shadow",
       {kGlslVersion, kGlslCommon, kGlslMeshOutput, kGlslPalette, kGlslPackedRest, kRestBarkVertexShader},
       {kGlslVersion, kShadowBarkFragmentShader}},
      {&restShadowLeafProgram_, "rest leaf shadow",
       {kGlslVersion, kGlslCommon, kGlslMeshOutput, kGlslPalette, kGlslPackedRest, kRestLeafVertexShader},
       {kGlslVersion, kGlslLeafShape, kShadowLeafFragmentShader}},
      {&shadowBarkProgram_, "bark shadow", {kGlslVersion, kShadowVertexShader},
       {kGlslVersion, kShadowBarkFragmentShader}},
      {&shadowLeafProgram_, "leaf shadow", {kGlslVersion, kShadowVertexShader},
       {kGlslVersion, kGlslLeafShape, kShadowLeafFragmentShader}},
      {&lineProgram_, "line", {kGlslVersion, kGlslCommon, kLineVertexShader},
       {kGlslVersion, kLineFragmentShader}},
  };
  for (const ProgramSpec& spec : specs) {
    *spec.program = linkProgram(spec.label, spec.vertex, spec.fragment, error);
    if (*spec.program == 0) {
      shutdown();
      return false;
    }
  }

  for (GpuMesh* gpu : {&bark_, &leaves_}) {
    glGenVertexArrays(1, &gpu->vao);
    glGenBuffers(1, &gpu->vbo);
    glGenBuffers(1, &gpu->ibo);
    glBindVertexArray(gpu->vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu->vbo);
    setMeshVertexLayout();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu->ibo);
  }
  glGenVertexArrays(1, &lineVao_);
  glGenBuffers(1, &lineVbo_);
  glBindVertexArray(lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, color)));
  glGenVertexArrays(1, &emptyVao_);
  glGenBuffers(1, &paletteBuffer_);
  glGenTextures(1, &paletteTexture_);
  glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer_);
  glBufferData(GL_TEXTURE_BUFFER, sizeof(core::PaletteEntry), nullptr, GL_DYNAMIC_DRAW);
  paletteCapacity_ = sizeof(core::PaletteEntry);
  glBindTexture(GL_TEXTURE_BUFFER, paletteTexture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, paletteBuffer_);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  initialized_ = true;
  if (!ensureShadowMap(RenderSettings{}.shadowMapSize)) {
    if (error) *error = "Renderer::init: the shadow map framebuffer is incomplete";
    shutdown();
    return false;
  }
  return true;
}

void Renderer::shutdown() {
  for (GLuint* program : {&skyProgram_, &groundProgram_, &barkProgram_, &leafProgram_, &shadowBarkProgram_,
                          &shadowLeafProgram_, &lineProgram_, &restBarkProgram_, &restLeafProgram_,
                          &restShadowBarkProgram_, &restShadowLeafProgram_}) {
    deleteProgram(*program);
  }
  if (!initialized_) return;
  for (GpuMesh* gpu : {&bark_, &leaves_}) {
    glDeleteVertexArrays(1, &gpu->vao);
    glDeleteBuffers(1, &gpu->vbo);
    glDeleteBuffers(1, &gpu->ibo);
    *gpu = GpuMesh{};
  }
  glDeleteVertexArrays(1, &lineVao_);
  glDeleteBuffers(1, &lineVbo_);
  glDeleteVertexArrays(1, &emptyVao_);
  lineVao_ = lineVbo_ = emptyVao_ = 0;
  forgetRestMeshes();
  glDeleteBuffers(1, &paletteBuffer_);
  glDeleteTextures(1, &paletteTexture_);
  paletteBuffer_ = paletteTexture_ = 0;
  paletteCapacity_ = 0;
  lineCapacity_ = 0;
  if (shadowFbo_ != 0) glDeleteFramebuffers(1, &shadowFbo_);
  if (shadowTexture_ != 0) glDeleteTextures(1, &shadowTexture_);
  shadowFbo_ = shadowTexture_ = 0;
  shadowSize_ = lastShadowSize_ = 0;
  initialized_ = false;
}

void Renderer::forgetRestMeshes() {
  shadowKey_.valid = false;
  lastShadowSize_ = 0;
  for (GpuRestTree& t : restTrees_) {
    if (!t.uploaded) continue;
    for (GLuint* vao : {&t.barkVao, &t.leafVao}) glDeleteVertexArrays(1, vao);
    for (GLuint* buffer : {&t.barkVbo, &t.barkIbo, &t.leafVbo}) glDeleteBuffers(1, buffer);
  }
  restTrees_.clear();
}

void Renderer::uploadPart(GpuMesh& gpu, const core::MeshPart& part) {
  glBindVertexArray(gpu.vao);  // the element buffer binding is VAO state
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  streamBuffer(GL_ARRAY_BUFFER, part.vertices.size() * sizeof(core::MeshVertex), part.vertices.data(), gpu.vboCapacity);
  streamBuffer(GL_ELEMENT_ARRAY_BUFFER, part.indices.size() * sizeof(uint32_t), part.indices.data(), gpu.iboCapacity);
  gpu.indexCount = static_cast<GLsizei>(part.indices.size());
  stats_.meshBytes += part.vertices.size() * sizeof(core::MeshVertex) + part.indices.size() * sizeof(uint32_t);
}

void Renderer::uploadRestTree(GpuRestTree& tree, const core::PackedRestMesh& packed, uint32_t version) {
  const auto offset = [](size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  if (!tree.uploaded) {
    glGenVertexArrays(1, &tree.barkVao);
    glGenVertexArrays(1, &tree.leafVao);
    for (GLuint* buffer : {&tree.barkVbo, &tree.barkIbo, &tree.leafVbo}) glGenBuffers(1, buffer);
    glBindVertexArray(tree.barkVao);
    glBindBuffer(GL_ARRAY_BUFFER, tree.barkVbo);
    using V = core::PackedBarkVertex;
    constexpr GLsizei kBarkStride = sizeof(V);
    glVertexAttribPointer(0, 3, GL_UNSIGNED_SHORT, GL_TRUE, kBarkStride, offset(offsetof(V, position)));
    glVertexAttribPointer(1, 2, GL_SHORT, GL_TRUE, kBarkStride, offset(offsetof(V, normal)));
    glVertexAttribPointer(2, 2, GL_HALF_FLOAT, GL_FALSE, kBarkStride, offset(offsetof(V, uv)));
    glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, kBarkStride, offset(offsetof(V, color)));
    glVertexAttribIPointer(4, 1, GL_UNSIGNED_SHORT, kBarkStride, offset(offsetof(V, bone)));
    for (GLuint a = 0; a < 5; ++a) glEnableVertexAttribArray(a);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, tree.barkIbo);
    glBindVertexArray(tree.leafVao);
    glBindBuffer(GL_ARRAY_BUFFER, tree.leafVbo);
    using L = core::PackedLeaf;
    constexpr GLsizei kStride = sizeof(L);
    glVertexAttribPointer(0, 3, GL_UNSIGNED_SHORT, GL_TRUE, kStride, offset(offsetof(L, point)));
    glVertexAttribPointer(1, 2, GL_SHORT, GL_TRUE, kStride, offset(offsetof(L, tangent)));
    glVertexAttribPointer(2, 2, GL_SHORT, GL_TRUE, kStride, offset(offsetof(L, lean)));
    glVertexAttribPointer(3, 2, GL_SHORT, GL_TRUE, kStride, offset(offsetof(L, across)));
    glVertexAttribIPointer(4, 1, GL_UNSIGNED_SHORT, kStride, offset(offsetof(L, bone)));
    glVertexAttribPointer(5, 4, GL_UNSIGNED_BYTE, GL_TRUE, kStride, offset(offsetof(L, color)));
    glVertexAttribPointer(6, 2, GL_HALF_FLOAT, GL_FALSE, kStride, offset(offsetof(L, length)));
    for (GLuint a = 0; a < 7; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribDivisor(a, 1);
    }
    tree.uploaded = true;
  }
  glBindVertexArray(tree.barkVao);
  const auto fill = [](GLenum target, size_t bytes, const void* data) {
    glBufferData(target, static_cast<GLsizeiptr>(bytes), bytes > 0 ? data : nullptr, GL_STATIC_DRAW);
    return bytes;
  };
  size_t bytes = 0;
  glBindBuffer(GL_ARRAY_BUFFER, tree.barkVbo);
  bytes += fill(GL_ARRAY_BUFFER, packed.bark.size() * sizeof(core::PackedBarkVertex), packed.bark.data());
  tree.wideIndices = !packed.indices32.empty();
  bytes += tree.wideIndices
               ? fill(GL_ELEMENT_ARRAY_BUFFER, packed.indices32.size() * sizeof(uint32_t), packed.indices32.data())
               : fill(GL_ELEMENT_ARRAY_BUFFER, packed.indices16.size() * sizeof(uint16_t), packed.indices16.data());
  glBindVertexArray(tree.leafVao);
  glBindBuffer(GL_ARRAY_BUFFER, tree.leafVbo);
  bytes += fill(GL_ARRAY_BUFFER, packed.leaves.size() * sizeof(core::PackedLeaf), packed.leaves.data());
  tree.barkIndices = static_cast<GLsizei>(packed.indexCount());
  tree.leafCount = static_cast<GLsizei>(packed.leaves.size());
  tree.version = version;
  tree.droopSin = packed.droopSin;
  tree.droopCos = packed.droopCos;
  tree.boxMin = packed.boxMin;
  tree.boxExtent = packed.boxExtent;
  // The box of bark vertices and leaf points, and the leaves reaching past it.
  const bool any = !packed.bark.empty() || !packed.leaves.empty();
  tree.center = any ? packed.boxMin + 0.5f * packed.boxExtent : glm::vec3(0.0f);
  tree.radius = any ? 0.5f * glm::length(packed.boxExtent) + packed.leafReach : 0.0f;
  stats_.meshBytes += bytes;
}

void Renderer::uploadLines(std::span<const LineVertex> lines) {
  glBindVertexArray(lineVao_);
  glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
  streamBuffer(GL_ARRAY_BUFFER, lines.size_bytes(), lines.data(), lineCapacity_);
  lineVertexCount_ = static_cast<GLsizei>(lines.size() & ~size_t{1});
}

bool Renderer::ensureShadowMap(int size) {
  size = std::clamp(size, 256, 8192);
  if (size == shadowSize_) return true;
  if (shadowTexture_ == 0) glGenTextures(1, &shadowTexture_);
  if (shadowFbo_ == 0) glGenFramebuffers(1, &shadowFbo_);
  glBindTexture(GL_TEXTURE_2D, shadowTexture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // with comparison: 2x2 PCF for free
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);

  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTexture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  shadowSize_ = complete ? size : 0;
  return complete;
}

float Renderer::fitShadow(const CasterBounds& bounds, const core::Camera& cam, const RenderSettings& s,
                          glm::mat4& lightViewProj) {
  glm::vec3 center;
  float radius;
  if (s.shadowRadius > 0.0f || bounds.min.x > bounds.max.x) {
    center = cam.target;
    radius = s.shadowRadius > 0.0f ? s.shadowRadius : 10.0f;
  } else {
    center = 0.5f * (bounds.min + bounds.max);
    radius = std::max(0.5f * glm::length(bounds.max - bounds.min), 1.0f);
  }
  // Quantise the radius (steps of 2^(1/4)) and snap the centre to whole texels so the shadow of a tree
  // that sways from frame to frame does not shimmer.
  radius = std::exp2(std::ceil(std::log2(radius) * 4.0f) / 4.0f);
  const float texel = 2.0f * radius / static_cast<float>(shadowSize_);

  const glm::vec3 toSun = glm::normalize(s.sunDirection);
  const glm::vec3 up = std::abs(toSun.z) > 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::mat4 rotation = glm::lookAt(glm::vec3(0.0f), -toSun, up);
  glm::vec3 c = glm::vec3(rotation * glm::vec4(center, 1.0f));
  c.x = std::round(c.x / texel) * texel;
  c.y = std::round(c.y / texel) * texel;
  // Depth range: the caster sphere, extended away from the sun far enough to reach the ground the lowest
  // caster can shade. Casters nearer than the near plane are kept by GL_DEPTH_CLAMP in the shadow pass.
  const float groundReach = (std::max(center.z, 0.0f) + radius) / std::max(toSun.z, 0.1f);
  const float nearDistance = -c.z - radius;
  const float farDistance = -c.z + radius + groundReach;
  lightViewProj =
      glm::ortho(c.x - radius, c.x + radius, c.y - radius, c.y + radius, nearDistance, farDistance) * rotation;
  return radius;
}

bool Renderer::shadowUpToDate(const glm::mat4& lightViewProj) {
  ShadowKey& k = shadowKey_;
  if (restSource_ == nullptr) {
    k.valid = false;
    return false;
  }
  const core::GpuForest& gpu = *restSource_;
  const std::span<const core::PaletteEntry> palette = gpu.palette();
  bool same = k.valid && k.light == lightViewProj && k.size == shadowSize_ && k.trees.size() == 2 * gpu.drawn().size() &&
              k.palette.size() == palette.size() &&
              std::memcmp(k.palette.data(), palette.data(), palette.size_bytes()) == 0;
  for (size_t j = 0; same && j < gpu.drawn().size(); ++j) {
    const uint32_t i = gpu.drawn()[j];
    same = k.trees[2 * j] == i && k.trees[2 * j + 1] == gpu.restVersion(core::TreeId{i});
  }
  if (same) return true;
  k.light = lightViewProj;
  k.size = shadowSize_;
  k.trees.clear();
  for (const uint32_t i : gpu.drawn()) k.trees.insert(k.trees.end(), {i, gpu.restVersion(core::TreeId{i})});
  k.palette.assign(palette.begin(), palette.end());
  k.valid = true;
  return false;
}

void Renderer::drawShadowPass(const glm::mat4& lightViewProj) {
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
  glViewport(0, 0, shadowSize_, shadowSize_);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_DEPTH_CLAMP);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  glDisable(GL_CULL_FACE);  // thin branches and two-sided leaves must both cast

  for (const bool bark : {true, false}) {
    GLuint program = bark ? shadowBarkProgram_ : shadowLeafProgram_;
    if (restSource_ != nullptr) program = bark ? restShadowBarkProgram_ : restShadowLeafProgram_;
    glUseProgram(program);
    setMat4(program, restSource_ != nullptr ? "uViewProj" : "uLightViewProj", lightViewProj);
    if (restSource_ != nullptr) setFloat(program, "uColorVariation", 0.0f);
    drawTrees(bark, true, program);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_DEPTH_CLAMP);
}

void Renderer::setSceneUniforms(GLuint program, const glm::mat4& viewProj, const glm::vec3& eye,
                                const RenderSettings& s, const glm::mat4& lightViewProj, bool shadowsOn,
                                float shadowTexelWorld) {
  glUseProgram(program);
  setMat4(program, "uViewProj", viewProj);
  setVec3(program, "uCameraPos", eye);
  setVec3(program, "uSunDir", glm::normalize(s.sunDirection));
  setVec3(program, "uSunRadiance", s.sunColor * s.sunIntensity);
  setVec3(program, "uSkyZenith", s.skyZenith);
  setVec3(program, "uSkyHorizon", s.skyHorizon);
  setVec3(program, "uGroundColor", s.groundColor);
  setFloat(program, "uFogDistance", std::max(s.fogDistance, 1.0f));
  setFloat(program, "uExposure", s.exposure);
  setMat4(program, "uLightViewProj", lightViewProj);
  setInt(program, "uShadowMap", kShadowTextureUnit);
  setInt(program, "uShadowsOn", shadowsOn ? 1 : 0);
  setFloat(program, "uShadowTexelWorld", shadowTexelWorld);
  setInt(program, "uShadowFilter", std::clamp(s.shadowFilter, 0, 2));
}

void Renderer::draw(const core::Mesh& mesh, const core::Camera& cam, int width, int height, const RenderSettings& s,
                    std::span<const LineVertex> lines) {
  if (!initialized_ || width <= 0 || height <= 0) return;
  stats_ = RenderStats{};
  restSource_ = nullptr;
  uploadPart(bark_, mesh.bark);
  uploadPart(leaves_, mesh.leaves);
  uploadLines(lines);
  stats_.uploadedBytes = stats_.meshBytes;
  stats_.triangles = mesh.triangleCount();
  stats_.vertices = mesh.vertexCount();
  CasterBounds bounds;
  growBounds(bounds, mesh.bark);
  growBounds(bounds, mesh.leaves);
  drawFrame(bounds, cam, width, height, s);
}

void Renderer::draw(const core::GpuForest& gpu, const core::Camera& cam, int width, int height,
                    const RenderSettings& s, std::span<const LineVertex> lines) {
  if (!initialized_ || width <= 0 || height <= 0) return;
  stats_ = RenderStats{};
  restSource_ = &gpu;
  uploadLines(lines);
  const std::span<const uint32_t> drawn = gpu.drawn();
  const uint32_t treeCount = drawn.empty() ? 0 : drawn.back() + 1;
  if (restTrees_.size() < treeCount) restTrees_.resize(treeCount);
  CasterBounds bounds;
  const glm::vec3 eye = core::cameraEye(cam);
  nearness_.clear();
  for (const uint32_t i : drawn) {
    const core::TreeId t{i};
    GpuRestTree& tree = restTrees_[i];
    const core::RestMesh& rest = gpu.restMesh(t);
    if (!tree.uploaded || tree.version != gpu.restVersion(t)) {
      uploadRestTree(tree, gpu.packedRestMesh(t), gpu.restVersion(t));
    }
    stats_.triangles += rest.triangleCount();
    stats_.vertices += rest.vertexCount();
    // The tree's bounds moved by its trunk's entry, grown a little for the sway of its branches.
    const core::PaletteEntry& e = gpu.palette()[gpu.paletteOffset(t)];
    const glm::vec3 c = core::rotateByQuaternion(e.rotation, tree.center) + glm::vec3(e.translation);
    bounds.min = glm::min(bounds.min, c - 1.05f * tree.radius);
    bounds.max = glm::max(bounds.max, c + 1.05f * tree.radius);
    nearness_.emplace_back(std::max(glm::length(c - eye) - tree.radius, 0.0f), i);
  }
  // The colour pass draws the nearest trees first: what they hide fails the depth test before it is shaded.
  std::sort(nearness_.begin(), nearness_.end());
  nearFirst_.clear();
  for (const auto& [distance, i] : nearness_) nearFirst_.push_back(i);
  glBindBuffer(GL_TEXTURE_BUFFER, paletteBuffer_);
  streamBuffer(GL_TEXTURE_BUFFER, gpu.palette().size_bytes(), gpu.palette().data(), paletteCapacity_);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  stats_.paletteBytes = gpu.palette().size_bytes();
  stats_.uploadedBytes = stats_.meshBytes + stats_.paletteBytes;
  glActiveTexture(GL_TEXTURE0 + kPaletteTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, paletteTexture_);
  glActiveTexture(GL_TEXTURE0);
  drawFrame(bounds, cam, width, height, s);
  glActiveTexture(GL_TEXTURE0 + kPaletteTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glActiveTexture(GL_TEXTURE0);
  restSource_ = nullptr;
}

void Renderer::drawTrees(bool bark, bool shadow, GLuint program) {
  if (restSource_ == nullptr) {
    const GpuMesh& part = bark ? bark_ : leaves_;
    if (part.indexCount == 0) return;
    glBindVertexArray(part.vao);
    glDrawElements(GL_TRIANGLES, part.indexCount, GL_UNSIGNED_INT, nullptr);
    return;
  }
  setInt(program, "uPalette", kPaletteTextureUnit);
  const GLint base = glGetUniformLocation(program, "uPaletteBase");
  const GLint droop = glGetUniformLocation(program, "uDroopSin");
  const GLint droopCos = glGetUniformLocation(program, "uDroopCos");
  const GLint boxMin = glGetUniformLocation(program, "uBoxMin");
  const GLint boxExtent = glGetUniformLocation(program, "uBoxExtent");
  for (const uint32_t i : shadow ? restSource_->drawn() : std::span<const uint32_t>(nearFirst_)) {
    const GpuRestTree& tree = restTrees_[i];
    if (bark ? tree.barkIndices == 0 : tree.leafCount == 0) continue;
    glUniform1i(base, static_cast<GLint>(restSource_->paletteOffset(core::TreeId{i})));
    glUniform3fv(boxMin, 1, glm::value_ptr(tree.boxMin));
    glUniform3fv(boxExtent, 1, glm::value_ptr(tree.boxExtent));
    if (bark) {
      glBindVertexArray(tree.barkVao);
      glDrawElements(GL_TRIANGLES, tree.barkIndices, tree.wideIndices ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT, nullptr);
    } else {
      glUniform1f(droop, tree.droopSin);
      glUniform1f(droopCos, tree.droopCos);
      glBindVertexArray(tree.leafVao);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, tree.leafCount);
    }
  }
}

void Renderer::drawFrame(const CasterBounds& bounds, const core::Camera& cam, int width, int height,
                         const RenderSettings& s) {
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);

  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  glm::mat4 lightViewProj(1.0f);
  const bool hasCasters = restSource_ != nullptr ? !restSource_->drawn().empty()
                                                 : bark_.indexCount > 0 || leaves_.indexCount > 0;
  const bool shadowsOn = s.shadows && hasCasters && ensureShadowMap(s.shadowMapSize);
  float shadowTexelWorld = 0.0f;
  if (shadowsOn) {
    stats_.shadowRadius = fitShadow(bounds, cam, s, lightViewProj);
    shadowTexelWorld = 2.0f * stats_.shadowRadius / static_cast<float>(shadowSize_);
    stats_.shadowReused = shadowUpToDate(lightViewProj);
    if (!stats_.shadowReused && shadowAge_ < s.shadowReuseFrames && lastShadowLight_ == lightViewProj &&
        lastShadowSize_ == shadowSize_) {
      ++shadowAge_;  // a moving scene on a software renderer: last frame's shadows, one frame late
      stats_.shadowStale = true;
      shadowKey_.valid = false;  // the map does not hold this frame's casters
    } else if (!stats_.shadowReused) {
      drawShadowPass(lightViewProj);
      shadowAge_ = 0;
      lastShadowLight_ = lightViewProj;
      lastShadowSize_ = shadowSize_;
    }
  } else {
    shadowKey_.valid = false;
    lastShadowSize_ = 0;  // the map is not kept up to date meanwhile
  }
  glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
  glBindTexture(GL_TEXTURE_2D, shadowTexture_);
  glActiveTexture(GL_TEXTURE0);

  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  glViewport(0, 0, width, height);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::mat4 viewProj = core::cameraProjection(cam, aspect) * core::cameraView(cam);
  const glm::vec3 eye = core::cameraEye(cam);
  const auto bindScene = [&](GLuint program) {
    setSceneUniforms(program, viewProj, eye, s, lightViewProj, shadowsOn, shadowTexelWorld);
  };

  glDepthMask(GL_TRUE);
  glClearColor(s.skyHorizon.r, s.skyHorizon.g, s.skyHorizon.b, 1.0f);
  glClear(GL_DEPTH_BUFFER_BIT | (s.drawSky ? 0u : GL_COLOR_BUFFER_BIT));
  glDisable(GL_CULL_FACE);

  // Opaque geometry front to back, so the costly fragments behind it are never shaded (early depth test: a
  // software renderer shades every fragment it draws): trees, then the ground, then the sky where nothing is.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (hasCasters) {
    const GLuint bark = restSource_ != nullptr ? restBarkProgram_ : barkProgram_;
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    bindScene(bark);
    setFloat(bark, "uColorVariation", 0.0f);
    drawTrees(true, false, bark);
    glDisable(GL_CULL_FACE);
  }

  if (hasCasters) {
    const GLuint leaf = restSource_ != nullptr ? restLeafProgram_ : leafProgram_;
    const bool alphaToCoverage = samples > 1;
    if (alphaToCoverage) {
      glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
      glEnable(GL_SAMPLE_ALPHA_TO_ONE);  // coverage, not alpha, carries the edge: keep the image opaque
    }
    bindScene(leaf);
    setFloat(leaf, "uColorVariation", 0.12f);
    setFloat(leaf, "uTranslucency", std::clamp(s.leafTranslucency, 0.0f, 1.0f));
    setInt(leaf, "uAlphaToCoverage", alphaToCoverage ? 1 : 0);
    drawTrees(false, false, leaf);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDisable(GL_SAMPLE_ALPHA_TO_ONE);
  }

  if (s.drawGround) {
    const float radius = std::min(2.5f * std::max(s.fogDistance, 1.0f), 0.8f * cam.farPlane);
    bindScene(groundProgram_);
    glUniform2f(glGetUniformLocation(groundProgram_, "uGroundCenter"), eye.x, eye.y);
    setFloat(groundProgram_, "uGroundRadius", radius);
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }

  if (s.drawSky) {  // at the far plane (depth 1), drawn where the depth buffer is still clear
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    bindScene(skyProgram_);
    setMat4(skyProgram_, "uInvViewProj", glm::inverse(viewProj));
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  }

  if (lineVertexCount_ > 0) {
    glDepthFunc(GL_LEQUAL);
    bindScene(lineProgram_);
    glBindVertexArray(lineVao_);
    glDrawArrays(GL_LINES, 0, lineVertexCount_);
    glDepthFunc(GL_LESS);
  }

  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(0);
  glUseProgram(0);
  glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace seedwood::editor
