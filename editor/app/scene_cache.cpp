#include "app/scene_cache.h"

#include <algorithm>
#include <chrono>

#include <glm/geometric.hpp>

#include "lod/lod_view.h"

namespace seedwood::editor {
namespace {

/// `doc` with each invalid species replaced by what `previous` ran for it (or the defaults).
core::ForestDesc applicableDesc(const core::ForestDesc& doc, const core::ForestDesc& previous,
                                std::vector<std::vector<core::Problem>>& problems) {
  core::ForestDesc out = doc;
  problems.resize(doc.species.size());
  for (size_t i = 0; i < doc.species.size(); ++i) {
    problems[i] = core::validateSpecies(doc.species[i].params);
    if (problems[i].empty()) continue;
    out.species[i].params = i < previous.species.size() ? previous.species[i].params : core::SpeciesParams{};
  }
  // A tree pointing at a species that does not exist (mid-edit) is shown with the first species.
  for (core::TreeInstance& t : out.trees) {
    if (t.species >= out.species.size()) t.species = 0;
  }
  if (out.species.empty()) out.trees.clear();
  return out;
}

/// Starts the GPU path afresh (a new tree list): no rest mesh of the old one is kept, on the CPU or the GPU.
void resetGpu(SceneCache& cache) {
  cache.gpu = std::make_unique<core::GpuForest>();
  cache.gpu->setJobSystem(cache.jobs);
  ++cache.gpuEpoch;
}

/// Tells the GPU path which trees Forest::setDesc regenerated (`before` -> `after`, same tree count): a tree
/// whose instance or species changed gets a new rest mesh; the others keep theirs.
void invalidateChangedTrees(core::GpuForest& gpu, const core::ForestDesc& before, const core::ForestDesc& after) {
  for (size_t i = 0; i < after.trees.size(); ++i) {
    const core::TreeInstance& a = before.trees[i];
    const core::TreeInstance& b = after.trees[i];
    const bool sameSpecies = a.species < before.species.size() && b.species < after.species.size() &&
                             before.species[a.species].params == after.species[b.species].params;
    if (!(a == b) || !sameSpecies) gpu.invalidate(core::TreeId{static_cast<uint32_t>(i)});
  }
}

/// Each tree's crown from its frames. A tree the forest holds no frames of (bounded by the view: not seen yet, or
/// reduced) gets the widest crown per unit of scale of its species' trees that have frames, this frame or the
/// last one that had any, so that the map draws every tree.
void updateCrowns(SceneCache& cache) {
  // Per built tree its crown; per species the widest crown and the largest sphere of its built trees, per unit of
  // scale (kept from an earlier frame for a species none of whose trees is built now); the trees not built count so.
  const core::Forest& forest = cache.forest;
  const std::vector<core::TreeInstance>& trees = forest.desc().trees;
  std::vector<SpeciesExtent>& extents = cache.speciesExtents;
  extents.resize(forest.desc().species.size());
  std::vector<SpeciesExtent> seen(extents.size());
  cache.crowns.assign(forest.treeCount(), 0.0f);
  for (size_t i = 0; i < cache.crowns.size(); ++i) {
    const core::TreeId t{static_cast<uint32_t>(i)};
    const auto frames = forest.frames(t);
    if (frames.empty()) continue;
    float crown = 0.5f;
    for (const core::BranchFrame& f : frames) crown = std::max(crown, glm::length(glm::vec2(f.origin - frames[0].origin)));
    cache.crowns[i] = crown + 0.5f;  // the outermost branch bases plus a little for their twigs
    const uint32_t species = i < trees.size() ? trees[i].species : 0;
    if (species >= seen.size()) continue;
    const float scale = std::max(forest.scale(t), 1e-3f);
    SpeciesExtent& e = seen[species];
    e.crown = std::max(e.crown, cache.crowns[i] / scale);
    if (i < trees.size()) measureSphere(forest.bounds(t), trees[i], e);
  }
  for (size_t k = 0; k < seen.size(); ++k) {
    if (seen[k].crown > 0.0f) extents[k] = seen[k];
  }
  for (size_t i = 0; i < cache.crowns.size(); ++i) {
    if (cache.crowns[i] > 0.0f) continue;
    const uint32_t species = i < trees.size() ? trees[i].species : 0;
    const float ratio = species < extents.size() ? extents[species].crown : 0.0f;
    cache.crowns[i] = ratio > 0.0f && i < trees.size() ? ratio * trees[i].transform.scale : 1.0f;
  }
}

}  // namespace

void measureSphere(const core::BoundingSphere& b, const core::TreeInstance& t, SpeciesExtent& e) {
  const float scale = std::max(t.transform.scale, 1e-3f);
  if (b.radius / scale <= e.radius) return;
  e.radius = b.radius / scale;
  e.centreHeight = (b.center.z - t.transform.position.z) / scale;
}

core::BoundingSphere standInSphere(const SpeciesExtent& e, const core::TreeInstance& t) {
  return core::BoundingSphere{t.transform.position + glm::vec3(0.0f, 0.0f, e.centreHeight * t.transform.scale),
                              e.radius * t.transform.scale};
}

bool syncScene(SceneCache& cache, const core::ForestDesc& doc) {
  if (cache.built && doc == cache.source) return false;
  const core::ForestDesc before = cache.applied;
  cache.applied = applicableDesc(doc, cache.applied, cache.problems);
  cache.source = doc;
  if (cache.built) {
    cache.forest.setDesc(cache.applied);
    if (before.trees.size() == cache.applied.trees.size()) {
      invalidateChangedTrees(*cache.gpu, before, cache.applied);
    } else {
      resetGpu(cache);
    }
  } else {
    cache.forest = core::Forest(cache.applied, cache.settings);
    cache.forest.setJobSystem(cache.jobs);
    cache.built = true;
    resetGpu(cache);
  }
  return true;
}

void useJobSystem(SceneCache& cache, core::JobSystem* jobs) {
  if (cache.jobs == jobs) return;
  cache.jobs = jobs;
  cache.forest.setJobSystem(jobs);
  cache.gpu->setJobSystem(jobs);
}

void rebuildScene(SceneCache& cache, const core::ForestDesc& doc) {
  cache.built = false;
  cache.speciesExtents.clear();
  cache.applied = {};
  cache.lastTime = 0;
  syncScene(cache, doc);
}

bool buildFirstView(SceneCache& cache, const core::Camera& camera, glm::vec2 viewport,
                    const std::function<bool(size_t, size_t)>& progress) {
  core::Forest& forest = cache.forest;
  const core::LodView view = core::makeLodView(camera, std::max(viewport.x, 1.0f), std::max(viewport.y, 1.0f));
  std::vector<core::TreeId> seen;
  for (uint32_t i = 0; i < forest.treeCount(); ++i) {
    const core::TreeId t{i};
    const core::BoundingSphere b = forest.bounds(t);
    if (!forest.treeResident(t) && core::sphereVisible(view, b.center, b.radius)) seen.push_back(t);
  }
  for (size_t k = 0; k < seen.size(); ++k) {
    forest.makeResident(seen[k]);
    if (!progress(k + 1, seen.size())) return false;
  }
  return true;
}

void animateScene(SceneCache& cache, double time, double dt, const core::Camera& camera,
                  const core::MeshDetail& detail, size_t lodBudget, glm::vec2 viewport, bool gpuPath) {
  cache.lastTime = time;
  cache.mesh.clear();
  cache.gpuDrawn = false;
  const auto start = std::chrono::steady_clock::now();
  const auto updated = [&] {
    cache.updateMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  if (lodBudget > 0) {
    const core::LodView view = core::makeLodView(camera, std::max(viewport.x, 1.0f), std::max(viewport.y, 1.0f));
    cache.forest.update(time, dt, view);
    updated();
    cache.budget.targetTriangles = lodBudget;
    cache.gpuBudget.targetTriangles = lodBudget;
    if (gpuPath) {
      cache.triangles = cache.gpu->prepare(cache.forest, view, cache.gpuBudget);
      cache.gpuDrawn = true;
    } else {
      cache.triangles = cache.forest.appendMesh(view, &cache.budget, cache.mesh);
    }
  } else {
    const core::LodView all = core::unculledView(camera);
    cache.forest.update(time, dt, all);
    updated();
    cache.triangles = cache.forest.appendMesh(all, detail, cache.mesh);
  }
  updateCrowns(cache);
}

bool sceneValid(const SceneCache& cache) {
  for (const auto& p : cache.problems) {
    if (!p.empty()) return false;
  }
  return true;
}

}  // namespace seedwood::editor
