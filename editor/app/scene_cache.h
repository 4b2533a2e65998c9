#pragma once
/// Everything derived from the document for display: the runtime Forest, validation problems per
/// species, this frame's mesh and overlay lines. Never saved; rebuilt from the document at will.
#include <functional>
#include <memory>
#include <vector>

#include "forest/forest.h"
#include "forest/gpu_forest.h"
#include "forest/forest_desc.h"
#include "lod/lod_budget.h"
#include "mesh/mesh.h"
#include "parallel/job_system.h"
#include "app/view_state.h"
#include "render/line_vertex.h"
#include "species/validate_species.h"

namespace seedwood::editor {

/// What the built trees of one species measure per unit of scale: what a tree of it not built yet (the viewport's
/// forest is bounded by the view) counts as, for the map's crown circles and for Frame all.
struct SpeciesExtent {
  float crown = 0;         ///< the widest crown (SceneCache::crowns)
  float radius = 0;        ///< the largest bounds sphere's radius ...
  float centreHeight = 0;  ///< ... and the height of its centre above the root
};

/// Takes tree `t`'s bounds `b` into `e` (per unit of its scale) when they are the largest sphere yet.
void measureSphere(const core::BoundingSphere& b, const core::TreeInstance& t, SpeciesExtent& e);
/// The sphere a tree `t` not built yet counts as: its species' largest, at its position and scale.
[[nodiscard]] core::BoundingSphere standInSphere(const SpeciesExtent& e, const core::TreeInstance& t);

/// The derived scene of one document.
struct SceneCache {
  core::Forest forest;                               ///< built from `applied`, with `settings`
  /// The runtime settings the Forest is built with (the App keeps them those of ViewState::physics): bounded by
  /// the view, a new Forest builds no tree until an update may see it.
  core::ForestSettings settings = viewportForestSettings();
  core::ForestDesc source;                           ///< document the cache was last synced with
  core::ForestDesc applied;                          ///< what the Forest runs: `source` with invalid species
                                                     ///< replaced by their last valid parameters
  std::vector<std::vector<core::Problem>> problems;  ///< validateSpecies of each document species
  core::Mesh mesh;                                   ///< this frame's forest mesh (CPU path; capacity kept)
  /// The GPU path (docs/gpu-path.md): rest meshes kept per tree and this frame's palettes. Used instead of
  /// `mesh` when animateScene ran with `gpuPath`; recreated when the tree list changes (`gpuEpoch` counts it).
  std::unique_ptr<core::GpuForest> gpu = std::make_unique<core::GpuForest>();
  uint32_t gpuEpoch = 0;
  bool gpuDrawn = false;                             ///< this frame is in `gpu`, not in `mesh`
  size_t triangles = 0;                              ///< triangles of this frame, either path
  std::vector<LineVertex> lines;                     ///< this frame's overlay lines (capacity kept)
  std::vector<float> crowns;                         ///< m, horizontal reach of each tree's branches this frame
  std::vector<SpeciesExtent> speciesExtents;         ///< per species, from its trees built in the last frame that had one
  core::LodBudget budget;                            ///< the LOD loop's state when the viewport draws with LOD
  /// The GPU path's LOD loop (GpuForest solves G on each frame's predicted count, the hysteresis included).
  core::LodBudget gpuBudget;
  /// Runs the Forest's and the GPU path's per-tree work (not owned; set by useJobSystem; null: the calling thread).
  /// Used from the UI thread only: a scene built on an open job's worker has none until the App adopts it.
  core::JobSystem* jobs = nullptr;
  bool built = false;
  double lastTime = 0;                               ///< s, time of the last animate
  double updateMs = 0;                               ///< wall time of the last animate's Forest::update
};

/// Brings the cache up to date with `doc`: validates species and calls Forest::setDesc only when the
/// document changed since the last sync. A species with problems is not regenerated (the forest keeps
/// its last valid parameters) and its problems are listed in `problems`. Returns whether setDesc ran.
bool syncScene(SceneCache& cache, const core::ForestDesc& doc);

/// Runs `cache`'s Forest and GPU path, and those it makes later, on `jobs` (the same output on any thread count).
void useJobSystem(SceneCache& cache, core::JobSystem* jobs);

/// Drops the Forest and rebuilds it from `doc` (after New / Open: no state survives).
void rebuildScene(SceneCache& cache, const core::ForestDesc& doc);

/// The trees of `cache`'s Forest that a view of `camera` on a viewport of `viewport` px may see, built now, one at a
/// time (their sphere in the view: what the first update would build, bounded by the view), calling
/// `progress(built, of)` after each; it returns false to stop (then buildFirstView returns false). An open job runs it
/// on its worker, so that the first frame of a large forest does not wait for its trees.
bool buildFirstView(SceneCache& cache, const core::Camera& camera, glm::vec2 viewport,
                    const std::function<bool(size_t, size_t)>& progress);

/// Animates the forest at `time` (s), `dt` (s) after the last frame, and rebuilds `cache.mesh` and `crowns`:
/// every tree at `detail`, or, when `lodBudget` > 0, culled and with levels of detail held to that many
/// triangles for a viewport of `viewport` pixels. With `lodBudget` > 0 and `gpuPath`, nothing is meshed:
/// `cache.gpu` is prepared instead (rest meshes rebuilt where their LOD moved, palettes for this frame).
void animateScene(SceneCache& cache, double time, double dt, const core::Camera& camera,
                  const core::MeshDetail& detail, size_t lodBudget = 0, glm::vec2 viewport = glm::vec2(1.0f),
                  bool gpuPath = false);

/// Whether every species of the document is valid (nothing is being held back).
[[nodiscard]] bool sceneValid(const SceneCache& cache);

}  // namespace seedwood::editor
