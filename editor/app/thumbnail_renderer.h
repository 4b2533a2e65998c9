#pragma once
/// Small offscreen pictures of one tree (a species with a seed), for the variation gallery and the preset
/// browser: its own Renderer (so the viewport's GPU state is never touched) and one texture per slot.
/// A thumbnail costs one generation, one coarse mesh and one 4x-multisampled draw with a 512² shadow map:
/// callers render at most a few per frame (app/variation_gallery.cpp renders one) so the UI never stalls.
/// Needs a current GL 3.3 context for every call, including the destructor. Not copyable.
#include <cstdint>
#include <string>
#include <vector>

#include "app/viewport_target.h"
#include "render/renderer.h"
#include "forest/forest_desc.h"
#include "mesh/mesh.h"
#include "species/species_params.h"
#include "view/camera.h"

namespace seedwood::editor {

/// What a thumbnail shows: a mesh and the camera framing it. Made on any thread (pure CPU work).
struct ThumbnailScene {
  core::Mesh mesh;
  core::Camera camera;
};

/// The rest pose of (params, seed), coarse, framed like a species preview. Pure.
[[nodiscard]] ThumbnailScene speciesThumbnail(const core::SpeciesParams& params, uint32_t seed);
/// A forest from its document camera, at rest, its levels of detail held to `triangles`. Pure (it may
/// take seconds for hundreds of trees: the preset browser makes it on a worker thread).
[[nodiscard]] ThumbnailScene forestThumbnail(const core::ForestDesc& forest, size_t triangles, int size);

/// The picture key of (species, seed): equal keys draw the same tree. The curated seed list and the
/// name, which change no tree, are left out. Pure.
[[nodiscard]] uint64_t thumbnailKey(const core::SpeciesParams& params, uint32_t seed);

/// Renders trees into textures of `size` x `size` pixels, cached by thumbnailKey: the `capacity` most
/// recently used pictures are kept, so a grid that reorders (a seed starred) or comes back to a species
/// it showed redraws nothing.
class ThumbnailRenderer {
 public:
  explicit ThumbnailRenderer(int size = 160, size_t capacity = 48) : size_(size), capacity_(capacity) {}
  ThumbnailRenderer(const ThumbnailRenderer&) = delete;
  ThumbnailRenderer& operator=(const ThumbnailRenderer&) = delete;
  ~ThumbnailRenderer();  ///< frees the GL objects (context current)

  /// Draws the rest pose of (params, seed), framed, into the texture of thumbnailKey(params, seed) (reusing
  /// the least recently used one when full). Returns false with `*error` set when the renderer cannot be
  /// created. Restores the bound framebuffer.
  bool render(const core::SpeciesParams& params, uint32_t seed, std::string* error);
  /// Draws `scene` into the texture of `key` (same caching and errors as render()).
  bool render(uint64_t key, const ThumbnailScene& scene, std::string* error);
  /// The texture holding the picture of `key` (0 when it is not cached); marks it used.
  [[nodiscard]] unsigned texture(uint64_t key);
  /// RGBA8 pixels of the picture of `key`, rows bottom-up (tests); empty when not cached.
  [[nodiscard]] std::vector<uint8_t> readRgba(uint64_t key);
  [[nodiscard]] int size() const { return size_; }
  /// Thumbnails drawn so far (tests check the gallery's incremental work with it).
  [[nodiscard]] uint64_t renders() const { return renders_; }

 private:
  /// One cached picture: a plain RGBA8 texture (the multisampled target is shared).
  struct Slot {
    uint64_t key = 0;
    uint64_t lastUse = 0;
    GLuint texture = 0;
  };
  int size_;
  size_t capacity_;
  bool ready_ = false;
  Renderer renderer_;
  ViewportTarget target_;   ///< drawn into, then copied into the slot's texture (ViewportTarget::copyTo)
  std::vector<Slot> slots_;
  uint64_t renders_ = 0, clock_ = 0;
};

}  // namespace seedwood::editor
