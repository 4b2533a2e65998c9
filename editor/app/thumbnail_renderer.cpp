#include "app/thumbnail_renderer.h"

#include <algorithm>
#include <vector>

#include "io/species_binary.h"
#include "math/rng.h"
#include "mesh/build_mesh.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/generate_skeleton.h"
#include "skeleton/pose.h"
#include "math/transform.h"
#include "forest/forest.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "view/frame_tree.h"

namespace seedwood::editor {

uint64_t thumbnailKey(const core::SpeciesParams& params, uint32_t seed) {
  core::SpeciesParams shape = params;
  shape.curatedSeeds.clear();
  shape.name.clear();
  shape.physics = {};  // the response changes no picture
  uint64_t h = core::mix64(seed + 0x7A11ull);
  for (const uint8_t b : core::encodeSpeciesBinary(shape)) h = core::mix64(h ^ b);
  return h;
}

ThumbnailScene speciesThumbnail(const core::SpeciesParams& params, uint32_t seed) {
  ThumbnailScene out;
  const core::Skeleton skeleton = core::generateSkeleton(params, seed);
  core::Pose pose;
  core::restPose(skeleton, pose);
  std::vector<core::BranchFrame> frames;
  core::forwardKinematics(skeleton, pose, core::instanceFrame(core::Transform{}), 1.0f, frames);
  core::MeshDetail detail;  // coarse: a thumbnail is a few hundred pixels
  detail.radialSegments = 5;
  detail.lengthSegments = 2;
  core::buildMesh(skeleton, frames, 1.0f, detail, out.mesh);
  core::Camera angles;
  angles.pitch = 8.0f;
  angles.yaw = 25.0f;
  out.camera = core::frameTree(skeleton, angles);
  out.camera.distance *= 0.85f;  // a thumbnail is small: the crown fills more of it
  return out;
}

ThumbnailScene forestThumbnail(const core::ForestDesc& forest, size_t triangles, int size) {
  ThumbnailScene out;
  out.camera = forest.camera;
  core::Forest live(forest);
  const core::LodView view = core::makeLodView(out.camera, static_cast<float>(size), static_cast<float>(size));
  core::LodBudget lod;
  lod.targetTriangles = triangles;
  for (int i = 0; i < 3; ++i) {  // the budget loop settles within a few passes
    out.mesh.clear();
    live.appendMesh(view, &lod, out.mesh);
  }
  return out;
}

bool ThumbnailRenderer::render(const core::SpeciesParams& params, uint32_t seed, std::string* error) {
  return render(thumbnailKey(params, seed), speciesThumbnail(params, seed), error);
}

bool ThumbnailRenderer::render(uint64_t key, const ThumbnailScene& scene, std::string* error) {
  if (!ready_) {
    if (!renderer_.init(error)) return false;
    ready_ = true;
  }
  auto slot = std::find_if(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.key == key; });
  if (slot == slots_.end() && slots_.size() < capacity_) {
    Slot fresh;
    glGenTextures(1, &fresh.texture);
    allocateColorTexture(fresh.texture, size_, size_);  // app/viewport_target.h: the target's own format
    slots_.push_back(fresh);
    slot = slots_.end() - 1;
  } else if (slot == slots_.end()) {
    slot = std::min_element(slots_.begin(), slots_.end(), [](const Slot& a, const Slot& b) { return a.lastUse < b.lastUse; });
  }
  slot->key = key;
  slot->lastUse = ++clock_;

  RenderSettings settings;
  settings.shadowMapSize = 512;
  settings.fogDistance = 2000.0f;
  target_.begin(size_, size_, 4);
  renderer_.draw(scene.mesh, scene.camera, size_, size_, settings);
  target_.end();

  target_.copyTo(slot->texture);  // the slot keeps its own copy of the picture
  ++renders_;
  return true;
}

ThumbnailRenderer::~ThumbnailRenderer() {
  for (const Slot& s : slots_) glDeleteTextures(1, &s.texture);
}

unsigned ThumbnailRenderer::texture(uint64_t key) {
  for (Slot& s : slots_) {
    if (s.key != key) continue;
    s.lastUse = ++clock_;
    return s.texture;
  }
  return 0u;
}

std::vector<uint8_t> ThumbnailRenderer::readRgba(uint64_t key) {
  const unsigned tex = texture(key);
  if (tex == 0) return {};
  std::vector<uint8_t> px(static_cast<size_t>(size_) * static_cast<size_t>(size_) * 4);
  glBindTexture(GL_TEXTURE_2D, tex);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return px;
}

}  // namespace seedwood::editor
