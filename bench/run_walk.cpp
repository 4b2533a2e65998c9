// The walk of docs/performance.md: every timed phase is one call of the runtime (Forest::update,
// Forest::appendMesh or GpuForest::prepare); counts, memory and hashes are taken outside the timers.
#include "bench/run_walk.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <glm/vec2.hpp>

#include <seedwood/lod/lod_budget.h>
#include <seedwood/lod/lod_view.h>

// Internal: the mode of each depth (animation census), the physical records per tree, the packed rest meshes
// a renderer uploads, the hasher of the golden hashes.
#include "animation/animate_tree.h"
#include "animation/physical_store.h"
#include "math/hash.h"
#include "mesh/packed_rest_mesh.h"

#include "bench/mesh_bytes.h"
#include "bench/nearest_tree.h"
#include "bench/process_memory.h"

namespace seedwood::bench {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void hashMesh(const core::Mesh& m, core::Hasher& h) {
  h.bytes(m.bark.vertices.data(), m.bark.vertices.size() * sizeof(core::MeshVertex));
  h.bytes(m.bark.indices.data(), m.bark.indices.size() * sizeof(uint32_t));
  h.bytes(m.leaves.vertices.data(), m.leaves.vertices.size() * sizeof(core::MeshVertex));
  h.bytes(m.leaves.indices.data(), m.leaves.indices.size() * sizeof(uint32_t));
}

/// Branch count per depth of each tree, for the mode census: taken when a tree is first seen animated (a forest
/// bounded by the view builds its trees when they are needed).
class DepthCensus {
 public:
  explicit DepthCensus(size_t trees) : perDepth_(trees), counted_(trees, 0) {}
  const std::array<uint32_t, core::kDepthCount>& of(const core::Forest& forest, uint32_t t) {
    if (counted_[t] == 0 && forest.treeResident(core::TreeId{t})) {
      counted_[t] = 1;
      perDepth_[t].fill(0);
      for (const core::Branch& b : forest.skeleton(core::TreeId{t}).branches) {
        if (b.depth < core::kDepthCount) ++perDepth_[t][b.depth];
      }
    }
    return perDepth_[t];
  }

 private:
  std::vector<std::array<uint32_t, core::kDepthCount>> perDepth_;
  std::vector<uint8_t> counted_;
};

}  // namespace

WalkResult runWalk(const core::ForestDesc& desc, const Walk& walk, const WalkOptions& opt, core::JobSystem* jobs) {
  core::ForestSettings settings;
  settings.animationLod = opt.lod;
  settings.regenerateEveryFrame = opt.regenerate;
  settings.memory = opt.memory;
  WalkResult r;
  resetPeakResident();
  r.rssStart = processMemory().resident;
  r.trees = desc.trees.size();
  core::Forest forest(desc, settings);
  forest.setJobSystem(jobs);
  core::LodBudget budget;
  budget.targetTriangles = opt.budget;
  core::Mesh mesh;
  core::GpuForest gpu;
  gpu.setJobSystem(jobs);
  gpu.settings() = opt.gpuSettings;
  core::Hasher hash;
  DepthCensus census(forest.treeCount());
  const int grabStart = walk.frames / 4, grabEnd = walk.frames / 2;
  glm::vec3 grabBase(0.0f);
  for (int k = 0; k < walk.frames; ++k) {
    const core::Camera cam = walk.camera(k);
    const double time = k * kWalkFrameStep;
    if (k == grabStart && forest.treeCount() > 0) {
      const core::TreeId tree = nearestTree(forest, cam.target);
      forest.makeResident(tree);  // the nearest tree may stand behind the camera, reduced
      const core::Skeleton& s = forest.skeleton(tree);
      core::BranchIndex b = 0;
      for (core::BranchIndex i = 0; i < s.branches.size(); ++i) {
        if (s.branches[i].depth == std::min<int>(2, s.levels)) {
          b = i;
          break;
        }
      }
      const core::BranchFrame f = forest.frames(tree)[b];
      grabBase = f.origin + forest.scale(tree) * s.branches[b].length * f.rotation[2];
      forest.grab(tree, b, grabBase + glm::vec3(0.5f, 0.0f, 0.0f));
    } else if (k > grabStart && k < grabEnd) {
      forest.moveGrab(grabBase + glm::vec3(0.5f + 0.3f * std::sin(0.2f * static_cast<float>(k)), 0.0f, 0.0f));
    } else if (k == grabEnd) {
      forest.release();
    }
    const core::LodView view = core::makeLodView(cam, kWalkViewWidth, kWalkViewHeight);
    mesh.clear();
    const auto t0 = Clock::now();
    core::LodView frameView = view;
    frameView.cull = opt.cull;
    forest.update(time, kWalkFrameStep, frameView);
    const double updateMs = msSince(t0);
    // The budget in its same-frame form: G corrected on this frame's exact count before meshing.
    core::MeshTimings phases;
    size_t gpuTriangles = 0;
    if (opt.gpu) {
      const auto t2 = Clock::now();
      gpuTriangles = gpu.prepare(forest, view, budget);  // rest-mesh rebuilds past the hysteresis + palettes
      phases.writeMs = msSince(t2);
    } else if (opt.lod) {
      forest.appendMesh(frameView, &budget, mesh, &phases);
    } else {
      forest.appendMesh(frameView, core::MeshDetail{}, mesh, &phases);
    }
    const double lodMs = phases.selectMs;
    const double meshMs = phases.writeMs;
    r.updateMs.push_back(updateMs);
    r.lodMs.push_back(lodMs);
    r.meshMs.push_back(meshMs);
    r.frameMs.push_back(updateMs + lodMs + meshMs);
    r.builds.push_back(forest.buildStats());
    if (opt.gpu) {
      size_t restBytes = 0, vertices = 0;
      for (const uint32_t t : gpu.rebuilt()) restBytes += gpu.packedRestMesh(core::TreeId{t}).uploadBytes();  // what a renderer uploads
      for (const uint32_t t : gpu.drawn()) vertices += gpu.restMesh(core::TreeId{t}).vertexCount();
      r.triangles.push_back(static_cast<double>(gpuTriangles));
      r.trianglesPerFrame.push_back(gpuTriangles);
      r.vertices.push_back(static_cast<double>(vertices));
      r.bytesPerSecond.push_back(0.0);
      r.meshUploadBytes.push_back(static_cast<double>(restBytes));
      r.paletteBytes.push_back(static_cast<double>(gpu.palette().size_bytes()));
      r.uploadBytes.push_back(static_cast<double>(restBytes + gpu.palette().size_bytes()));
      r.rebuiltTrees.push_back(static_cast<double>(gpu.rebuilt().size()));
      r.rebuiltVertices.push_back(static_cast<double>(gpu.rebuiltVertices()));
    } else {
      r.triangles.push_back(static_cast<double>(mesh.triangleCount()));
      r.trianglesPerFrame.push_back(mesh.triangleCount());
      r.vertices.push_back(static_cast<double>(mesh.vertexCount()));
      r.bytesPerSecond.push_back(meshMs > 0 ? static_cast<double>(meshBytes(mesh)) / (meshMs * 1e-3) : 0.0);
      r.meshUploadBytes.push_back(static_cast<double>(meshBytes(mesh)));
      r.paletteBytes.push_back(0.0);
      r.uploadBytes.push_back(static_cast<double>(meshBytes(mesh)));
      r.rebuiltTrees.push_back(0.0);
      r.rebuiltVertices.push_back(0.0);
    }
    {
      const core::ForestMemory m = forest.memoryUse();
      size_t extra = meshCapacityBytes(mesh);
      if (opt.gpu) extra += gpu.restMeshBytes() + gpu.scratchBytes();
      r.memoryBytes.push_back(static_cast<double>(m.total() + extra));
      if (r.peakFrame < 0 || m.total() + extra > r.peakMemory.total() + r.peakMeshBytes) {
        r.peakMemory = m, r.peakMeshBytes = extra, r.peakFrame = k;
        r.peakAnimated = forest.animatedTrees();
        r.peakMeshed = opt.gpu ? gpu.drawn().size() : forest.meshedTrees();
      }
      if (k == walk.frames - 1) r.steadyMemory = m, r.steadyMeshBytes = extra;
    }
    double phys = 0, proc = 0, fixed = 0, culled = 0, physicalBranches = 0;
    for (uint32_t t = 0; t < forest.treeCount(); ++t) {
      const core::TreeId id{t};
      if (!forest.treeAnimated(id)) {
        ++culled;
        continue;
      }
      const auto& perDepth = census.of(forest, t);
      for (int d = 0; d < core::kDepthCount; ++d) {
        const auto n = static_cast<double>(perDepth[d]);
        switch (core::depthMode(forest.animation(id), d)) {
          case core::BranchMode::Physical:
          case core::BranchMode::Blending: phys += n; break;
          case core::BranchMode::Procedural: proc += n; break;
          case core::BranchMode::Fixed: fixed += n; break;
        }
      }
      physicalBranches += static_cast<double>(forest.physicalStore().countTree(t));
    }
    r.physical.push_back(phys);
    r.procedural.push_back(proc);
    r.fixed.push_back(fixed);
    r.culledTrees.push_back(culled);
    r.physicsSteps.push_back(static_cast<double>(forest.physicsSteps()));
    r.physicalBranchSteps.push_back(physicalBranches * static_cast<double>(forest.physicsSteps()));
    if (opt.hash) {
      for (uint32_t t = 0; t < forest.treeCount(); ++t) {
        const core::Pose& p = forest.pose(core::TreeId{t});
        hash.bytes(p.theta.data(), p.theta.size() * sizeof(float));
        hash.bytes(p.phi.data(), p.phi.size() * sizeof(float));
      }
      hashMesh(mesh, hash);
      if (opt.gpu) {
        hash.bytes(gpu.palette().data(), gpu.palette().size_bytes());
        for (const uint32_t t : gpu.rebuilt()) {
          const core::PackedRestMesh& rest = gpu.packedRestMesh(core::TreeId{t});  // what GpuForest keeps
          hash.bytes(rest.bark.data(), rest.bark.size() * sizeof(core::PackedBarkVertex));
          hash.bytes(rest.indices16.data(), rest.indices16.size() * sizeof(uint16_t));
          hash.bytes(rest.indices32.data(), rest.indices32.size() * sizeof(uint32_t));
          hash.bytes(rest.leaves.data(), rest.leaves.size() * sizeof(core::PackedLeaf));
        }
      }
    }
  }
  r.hash = hash.digest();
  const ProcessMemory end = processMemory();
  r.rssPeak = end.peak;
  r.rssEnd = end.resident;
  return r;
}

}  // namespace seedwood::bench
