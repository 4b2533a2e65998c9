// seedwood bench: the CPU side of a frame measured on a scripted walk (docs/model.md §7 E2, E6; the paper's
// "27 fps with LOD against about 1 fps without"). Every figure is a median over the walk's frames, and
// every comparison runs in the same process on the same frames. Timings are reported, never asserted:
// docs/performance.md records one run and the machine it ran on.
#include "cli/bench_command.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <malloc.h>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "animation/animate_tree.h"
#include "animation/physics_step.h"
#include "cli/command_line.h"
#include "cli/parse_args.h"
#include "forest/forest.h"
#include "forest/gpu_forest.h"
#include "io/load_scene.h"
#include "io/species_io.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "mesh/build_mesh.h"
#include "parallel/thread_pool.h"
#include "render/renderer.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::editor {
namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

constexpr float kViewWidth = 1920, kViewHeight = 1080;
constexpr double kFrameStep = 1.0 / 30.0;  // s of wind time per walk frame

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

size_t meshCapacityBytes(const core::Mesh& m) {
  return (m.bark.vertices.capacity() + m.leaves.vertices.capacity()) * sizeof(core::MeshVertex) +
         (m.bark.indices.capacity() + m.leaves.indices.capacity()) * sizeof(uint32_t);
}

/// A line of /proc/self/status in bytes (VmRSS: resident now, VmHWM: peak resident), 0 if unreadable.
size_t procStatusBytes(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(key);
  while (std::getline(in, line)) {
    if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':') return std::stoull(line.substr(n + 1)) * 1024;
  }
  return 0;
}

/// Resets the peak resident size (VmHWM) to the current one (Linux: "5" to /proc/self/clear_refs).
void resetPeakResident() {
  malloc_trim(0);  // give freed blocks back first, so the next walk starts from what is really held
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
}

size_t meshBytes(const core::Mesh& m) {
  return m.vertexCount() * sizeof(core::MeshVertex) +
         (m.bark.indices.size() + m.leaves.indices.size()) * sizeof(uint32_t);
}

/// FNV-1a over 64-bit words (the thread-count identity check; not timed).
struct WordHash {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      uint64_t w;
      std::memcpy(&w, c + i, 8);
      h = (h ^ w) * 1099511628211ull;
    }
    for (; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  void mesh(const core::Mesh& m) {
    bytes(m.bark.vertices.data(), m.bark.vertices.size() * sizeof(core::MeshVertex));
    bytes(m.bark.indices.data(), m.bark.indices.size() * sizeof(uint32_t));
    bytes(m.leaves.vertices.data(), m.leaves.vertices.size() * sizeof(core::MeshVertex));
    bytes(m.leaves.indices.data(), m.leaves.indices.size() * sizeof(uint32_t));
  }
};

/// The scripted walk: a straight line across the base forest's bounding box (10 % in from two opposite
/// corners), the camera 10 m behind the walker looking along the path, 60° field of view, fog at 250 m.
struct Walk {
  glm::vec3 from{0.0f}, to{0.0f};
  int frames = 240;

  [[nodiscard]] core::Camera camera(int k) const {
    const float u = frames > 1 ? static_cast<float>(k) / static_cast<float>(frames - 1) : 0.0f;
    core::Camera c;
    c.target = from + u * (to - from);
    const glm::vec3 d = to - from;
    c.yaw = glm::degrees(std::atan2(-d.x, d.y));  // yaw 0 looks along +y
    c.pitch = 8.0f;
    c.distance = 10.0f;
    c.fovY = 60.0f;
    c.farPlane = 250.0f;
    return c;
  }
};

Walk makeWalk(const core::ForestDesc& desc, int frames) {
  glm::vec3 lo(0.0f), hi(0.0f);
  for (size_t i = 0; i < desc.trees.size(); ++i) {
    const glm::vec3 p = desc.trees[i].transform.position;
    lo = i == 0 ? p : glm::min(lo, p);
    hi = i == 0 ? p : glm::max(hi, p);
  }
  Walk w;
  w.from = glm::vec3(lo.x + 0.1f * (hi.x - lo.x), lo.y + 0.1f * (hi.y - lo.y), 3.0f);
  w.to = glm::vec3(hi.x - 0.1f * (hi.x - lo.x), hi.y - 0.1f * (hi.y - lo.y), 3.0f);
  w.frames = frames;
  return w;
}

/// The forest tiled `side` × `side` times (side² × its trees), each copy with new seeds and its own copy
/// of the wind primitives, the original at the centre-most tile so the same walk crosses it.
core::ForestDesc tileForest(const core::ForestDesc& base, int side) {
  if (side <= 1) return base;
  glm::vec2 lo(0.0f), hi(0.0f);
  for (size_t i = 0; i < base.trees.size(); ++i) {
    const glm::vec2 p(base.trees[i].transform.position);
    lo = i == 0 ? p : glm::min(lo, p);
    hi = i == 0 ? p : glm::max(hi, p);
  }
  const glm::vec2 pitch = (hi - lo) + glm::vec2(10.0f);
  core::ForestDesc out = base;
  out.trees.clear();
  out.winds.clear();
  const int origin = (side - 1) / 2;
  uint32_t copy = 0;
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x, ++copy) {
      const glm::vec2 shift = glm::vec2(static_cast<float>(x - origin), static_cast<float>(y - origin)) * pitch;
      const bool original = x == origin && y == origin;
      for (core::TreeInstance t : base.trees) {
        t.transform.position += glm::vec3(shift, 0.0f);
        if (!original) t.seed = t.seed + 100000u * copy;
        out.trees.push_back(t);
      }
      for (core::WindPrimitive w : base.winds) {
        for (core::TrajectoryKey& key : w.trajectory.keys) key.center += shift;
        out.winds.push_back(w);
      }
    }
  }
  return out;
}

struct WalkOptions {
  bool lod = true;               // geometric LOD + budget + animation LOD; false: full detail, all depths mobile
  bool cull = true;              // frustum culling; false: every tree animated and meshed (the paper's no LOD)
  bool regenerate = false;       // ForestSettings::regenerateEveryFrame
  size_t budget = 200000;        // triangles
  bool hash = false;             // hash poses and meshes of every frame (identity check)
  bool gpu = false;              // the GPU path (docs/gpu-path.md): rest meshes + palettes instead of meshing
  core::ForestMemorySettings memory;  // ForestSettings::memory
  size_t rebuildTriangles = 0;   // GpuForestSettings::rebuildTriangles (0: no allowance)
};

struct WalkResult {
  std::vector<double> updateMs, lodMs, meshMs, frameMs, triangles, vertices, bytesPerSecond;
  std::vector<double> physical, procedural, fixed, culledTrees, physicsSteps, physicalBranchSteps;
  std::vector<size_t> trianglesPerFrame;
  std::vector<double> uploadBytes, meshUploadBytes, paletteBytes, rebuiltTrees;  // per frame, what the renderer sends
  std::vector<core::ForestBuildStats> builds;  // per frame: what the forest built (Forest::buildStats)
  std::vector<double> memoryBytes;  // per frame: Forest::memoryUse().total() + output mesh (+ rest meshes), capacities
  core::ForestMemory steadyMemory;  // memoryUse() after the last frame
  core::ForestMemory peakMemory;    // memoryUse() after the frame of the largest total
  size_t peakMeshBytes = 0;         // the output mesh (and rest meshes) after that frame
  int peakFrame = -1;
  size_t peakAnimated = 0, peakMeshed = 0;  // trees animated and meshed in that frame
  size_t steadyMeshBytes = 0;       // the output mesh (and, on the GPU path, the rest meshes) after the last frame
  size_t rssStart = 0, rssPeak = 0, rssEnd = 0;  // process resident bytes before the forest, peak, after the walk
  uint64_t hash = 0;
  size_t maxTrees = 0;
  size_t trees = 0;
};

/// Plays the walk on a fresh forest: frame k at t = k/30 s; a branch of the tree nearest the walker is
/// grabbed over the second quarter of the walk, its cursor swaying, then released.
WalkResult runWalk(const core::ForestDesc& desc, const Walk& walk, const WalkOptions& opt, core::ThreadPool* pool) {
  core::ForestSettings settings;
  settings.animationLod = opt.lod;
  settings.regenerateEveryFrame = opt.regenerate;
  settings.memory = opt.memory;
  WalkResult r;
  resetPeakResident();
  r.rssStart = procStatusBytes("VmRSS");
  r.trees = desc.trees.size();
  core::Forest forest(desc, settings);
  forest.setJobSystem(pool);
  core::LodBudget budget;
  budget.targetTriangles = opt.budget;
  core::Mesh mesh;
  core::GpuForest gpu;
  gpu.setJobSystem(pool);
  gpu.settings().rebuildTriangles = opt.rebuildTriangles;
  WordHash hash;
  // Branch count per depth of each tree, for the mode census (taken outside the timers, when a tree is first
  // seen animated: a forest bounded by the view builds its trees when they are needed).
  std::vector<std::array<uint32_t, core::kDepthCount>> perDepth(forest.treeCount());
  std::vector<uint8_t> counted(forest.treeCount(), 0);
  auto census = [&](uint32_t t) {
    if (counted[t] != 0 || !forest.treeResident(core::TreeId{t})) return;
    counted[t] = 1;
    perDepth[t].fill(0);
    for (const core::Branch& b : forest.skeleton(core::TreeId{t}).branches) {
      if (b.depth < core::kDepthCount) ++perDepth[t][b.depth];
    }
  };
  const int grabStart = walk.frames / 4, grabEnd = walk.frames / 2;
  glm::vec3 grabBase(0.0f);
  for (int k = 0; k < walk.frames; ++k) {
    const core::Camera cam = walk.camera(k);
    const double time = k * kFrameStep;
    if (k == grabStart && forest.treeCount() > 0) {
      uint32_t best = 0;
      float bestD = 1e30f;
      for (uint32_t t = 0; t < forest.treeCount(); ++t) {
        const float d = glm::length(glm::vec2(forest.desc().trees[t].transform.position - cam.target));
        if (d < bestD) bestD = d, best = t;
      }
      forest.makeResident(core::TreeId{best});  // the nearest tree may stand behind the camera, reduced
      const core::Skeleton& s = forest.skeleton(core::TreeId{best});
      core::BranchIndex b = 0;
      for (core::BranchIndex i = 0; i < s.branches.size(); ++i) {
        if (s.branches[i].depth == std::min<int>(2, s.levels)) {
          b = i;
          break;
        }
      }
      const core::BranchFrame f = forest.frames(core::TreeId{best})[b];
      grabBase = f.origin + forest.scale(core::TreeId{best}) * s.branches[b].length * f.rotation[2];
      forest.grab(core::TreeId{best}, b, grabBase + glm::vec3(0.5f, 0.0f, 0.0f));
    } else if (k > grabStart && k < grabEnd) {
      forest.moveGrab(grabBase + glm::vec3(0.5f + 0.3f * std::sin(0.2f * static_cast<float>(k)), 0.0f, 0.0f));
    } else if (k == grabEnd) {
      forest.release();
    }
    const core::LodView view = core::makeLodView(cam, kViewWidth, kViewHeight);
    mesh.clear();
    const auto t0 = Clock::now();
    core::LodView frameView = view;
    frameView.cull = opt.cull;
    forest.update(time, kFrameStep, frameView);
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
      for (const uint32_t t : gpu.rebuilt()) restBytes += restMeshUploadBytes(gpu.restMesh(core::TreeId{t}));
      for (const uint32_t t : gpu.drawn()) vertices += gpu.restMesh(core::TreeId{t}).mesh.vertexCount();
      r.triangles.push_back(static_cast<double>(gpuTriangles));
      r.trianglesPerFrame.push_back(gpuTriangles);
      r.vertices.push_back(static_cast<double>(vertices));
      r.bytesPerSecond.push_back(0.0);
      r.meshUploadBytes.push_back(static_cast<double>(restBytes));
      r.paletteBytes.push_back(static_cast<double>(gpu.palette().size_bytes()));
      r.uploadBytes.push_back(static_cast<double>(restBytes + gpu.palette().size_bytes()));
      r.rebuiltTrees.push_back(static_cast<double>(gpu.rebuilt().size()));
    } else {
      r.triangles.push_back(static_cast<double>(mesh.triangleCount()));
      r.trianglesPerFrame.push_back(mesh.triangleCount());
      r.vertices.push_back(static_cast<double>(mesh.vertexCount()));
      r.bytesPerSecond.push_back(meshMs > 0 ? static_cast<double>(meshBytes(mesh)) / (meshMs * 1e-3) : 0.0);
      r.meshUploadBytes.push_back(static_cast<double>(meshBytes(mesh)));
      r.paletteBytes.push_back(0.0);
      r.uploadBytes.push_back(static_cast<double>(meshBytes(mesh)));
      r.rebuiltTrees.push_back(0.0);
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
      census(t);
      for (int d = 0; d < core::kDepthCount; ++d) {
        const auto n = static_cast<double>(perDepth[t][d]);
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
      hash.mesh(mesh);
      if (opt.gpu) {
        hash.bytes(gpu.palette().data(), gpu.palette().size_bytes());
        for (const uint32_t t : gpu.rebuilt()) {
          const core::RestMesh& rest = gpu.restMesh(core::TreeId{t});
          hash.mesh(rest.mesh);
          hash.bytes(rest.leaves.data(), rest.leaves.size() * sizeof(core::RestLeaf));
        }
      }
    }
  }
  r.hash = hash.h;
  r.rssPeak = procStatusBytes("VmHWM");
  r.rssEnd = procStatusBytes("VmRSS");
  return r;
}

/// Memory bandwidth of a plain copy of 256 MiB (bytes written per second, median of 5).
double copyBandwidth() {
  const size_t bytes = size_t{256} << 20;
  std::vector<unsigned char> a(bytes, 1), b(bytes, 0);
  std::vector<double> rates;
  for (int i = 0; i < 6; ++i) {
    const auto t0 = Clock::now();
    std::memcpy(b.data(), a.data(), bytes);
    const double ms = msSince(t0);
    if (i > 0) rates.push_back(static_cast<double>(bytes) / (ms * 1e-3));  // the first pass faults pages in
    a[static_cast<size_t>(i)] = b[bytes - 1 - static_cast<size_t>(i)];
  }
  return median(rates);
}

struct PhysicsCost {
  size_t branches = 0;
  double stepNsPerBranch = 0;    // stepPhysics alone
  double forestNsPerBranch = 0;  // Forest::update with every branch physical, per branch per step
};

/// Physics on the first trees of `desc` holding ≥ 10,000 branches, every branch physical, one core.
PhysicsCost physicsCost(const core::ForestDesc& desc) {
  PhysicsCost out;
  core::ForestDesc sub = desc;
  sub.trees.clear();
  {
    core::Forest probe(desc);
    for (uint32_t t = 0; t < probe.treeCount() && out.branches < 10000; ++t) {
      out.branches += probe.skeleton(core::TreeId{t}).branches.size();
      sub.trees.push_back(desc.trees[t]);
    }
  }
  core::ForestSettings settings;
  settings.physicalDepth = core::kDepthCount;
  core::Forest forest(sub, settings);
  // stepPhysics alone, tree by tree, as the runtime gathers it (no wind; the feed-forward reference at rest).
  {
    core::AnimationParams params;
    struct Tree {
      core::ProceduralRest rest;
      core::InsertionCache insertions;
      std::vector<uint8_t> physical;
      std::vector<core::JointMotion> procedural;
      std::vector<core::JointState> joints;
    };
    std::vector<Tree> trees(forest.treeCount());
    for (uint32_t t = 0; t < forest.treeCount(); ++t) {
      const core::Skeleton& s = forest.skeleton(core::TreeId{t});
      const size_t n = s.branches.size();
      core::buildProceduralRest(s, core::BranchFrame{}, 1.0f, params, trees[t].rest);
      core::cacheInsertions(s, trees[t].insertions);
      trees[t].physical.assign(n, 1);
      trees[t].procedural.assign(n, core::JointMotion{});
      trees[t].joints.resize(n);
      for (size_t i = 0; i < n; ++i) {
        trees[t].joints[i].angle[0] = core::restTheta(s.branches[i]) + 0.02f;
        trees[t].joints[i].angle[1] = s.branches[i].phi0;
      }
    }
    core::PhysicsScratch scratch;
    std::vector<double> ns;
    for (int step = 0; step < 60; ++step) {
      const auto t0 = Clock::now();
      for (uint32_t t = 0; t < forest.treeCount(); ++t) {
        core::PhysicsInput in;
        in.skeleton = &forest.skeleton(core::TreeId{t});
        in.rest = &trees[t].rest;
        in.insertions = &trees[t].insertions;
        in.params = &params;
        in.physical = trees[t].physical;
        in.procedural = trees[t].procedural;
        in.time = step * params.physicsStep;
        core::stepPhysics(in, trees[t].joints, scratch);
      }
      ns.push_back(msSince(t0) * 1e6 / static_cast<double>(out.branches));
    }
    out.stepNsPerBranch = median(ns);
  }
  // The whole forest update, one physics step per frame, in the forest's wind.
  {
    const double h = forest.settings().params.physicsStep;
    core::Camera cam = desc.camera;
    std::vector<double> ns;
    for (int k = 0; k < 60; ++k) {
      const auto t0 = Clock::now();
      forest.update((k + 1) * h, h, core::unculledView(cam));
      const double ms = msSince(t0);
      if (k > 0 && forest.physicsSteps() > 0) {
        ns.push_back(ms * 1e6 / (static_cast<double>(forest.physicalStore().size()) *
                                 static_cast<double>(forest.physicsSteps()) / static_cast<double>(forest.treeCount())));
      }
    }
    out.forestNsPerBranch = median(ns);
  }
  return out;
}

std::string findDefaultForest() {
  namespace fs = std::filesystem;
  for (const fs::path& p : {fs::path("presets/forests/forest256.json"), fs::path("../presets/forests/forest256.json"),
                            fs::path(SEEDWOOD_PRESETS_DIR) / "forests/forest256.json"}) {
    if (fs::exists(p)) return p.string();
  }
  return (fs::path(SEEDWOOD_PRESETS_DIR) / "forests/forest256.json").string();
}

Json walkSummary(const WalkResult& r) {
  Json j;
  j["frameMs"] = median(r.frameMs);
  j["updateMs"] = median(r.updateMs);
  j["lodMs"] = median(r.lodMs);
  j["meshMs"] = median(r.meshMs);
  j["triangles"] = median(r.triangles);
  j["vertices"] = median(r.vertices);
  j["meshBytesPerSecond"] = median(r.bytesPerSecond);
  j["branches"] = {{"physical", median(r.physical)}, {"procedural", median(r.procedural)}, {"fixed", median(r.fixed)}};
  j["maxPhysicalBranches"] = *std::max_element(r.physical.begin(), r.physical.end());
  j["culledTrees"] = median(r.culledTrees);
  j["uploadBytesPerFrame"] = median(r.uploadBytes);
  j["meshUploadBytesPerFrame"] = median(r.meshUploadBytes);
  j["paletteBytesPerFrame"] = median(r.paletteBytes);
  j["meanUploadBytesPerFrame"] = r.uploadBytes.empty() ? 0.0 : std::accumulate(r.uploadBytes.begin(), r.uploadBytes.end(), 0.0) / static_cast<double>(r.uploadBytes.size());
  j["rebuiltTreesPerFrame"] = median(r.rebuiltTrees);
  if (!r.memoryBytes.empty()) {
    // Runtime memory of the forest from its buffers' capacities (Forest::memoryUse) plus the output mesh (and
    // the GPU path's rest meshes): peak over the walk and steady (after its last frame); the process's
    // resident size over the walk as the OS saw it (peak and at the end, less the size before the forest).
    const core::ForestMemory& m = r.steadyMemory;
    const double steady = static_cast<double>(m.total() + r.steadyMeshBytes);
    Json mem;
    mem["peakBytes"] = *std::max_element(r.memoryBytes.begin(), r.memoryBytes.end());
    mem["steadyBytes"] = steady;
    mem["bytesPerTree"] = r.trees > 0 ? steady / static_cast<double>(r.trees) : 0.0;
    auto split = [](const core::ForestMemory& f, size_t meshBytes) {
      return Json{{"skeletons", f.skeletons}, {"leafCaches", f.leafCaches}, {"animation", f.animation},
                  {"meshBuffers", f.meshBuffers + meshBytes}, {"outputMesh", meshBytes}, {"other", f.other},
                  {"residentTrees", f.residentTrees}, {"leafCachedTrees", f.leafCachedTrees}};
    };
    mem["steady"] = split(m, r.steadyMeshBytes);
    mem["peak"] = split(r.peakMemory, r.peakMeshBytes);
    mem["peakFrame"] = r.peakFrame;
    mem["peakAnimatedTrees"] = r.peakAnimated;
    mem["peakMeshedTrees"] = r.peakMeshed;
    mem["rssPeakBytes"] = static_cast<double>(r.rssPeak) - static_cast<double>(r.rssStart);
    mem["rssSteadyBytes"] = static_cast<double>(r.rssEnd) - static_cast<double>(r.rssStart);
    j["memory"] = mem;
  }
  if (r.frameMs.size() > 2) {
    // Stalls: frames after the first against the median (the camera walks into new areas all along).
    std::vector<double> later(r.frameMs.begin() + 1, r.frameMs.end());
    const double med = median(later);
    std::sort(later.begin(), later.end());
    const double p99 = later[static_cast<size_t>(0.99 * static_cast<double>(later.size() - 1))];
    j["stall"] = {{"firstFrameMs", r.frameMs.front()}, {"p99Ms", p99}, {"maxMs", later.back()},
                  {"p99OverMedian", med > 0 ? p99 / med : 0.0}, {"maxOverMedian", med > 0 ? later.back() / med : 0.0},
                  {"firstFrameTriangles", r.trianglesPerFrame.empty() ? 0 : r.trianglesPerFrame.front()}};
    // The slowest later frames and what the forest built in them (the work behind a stall).
    std::vector<size_t> slow(r.frameMs.size() - 1);
    for (size_t k = 0; k < slow.size(); ++k) slow[k] = k + 1;
    std::sort(slow.begin(), slow.end(), [&](size_t a, size_t b) { return r.frameMs[a] > r.frameMs[b]; });
    Json worst = Json::array();
    for (size_t k = 0; k < std::min<size_t>(5, slow.size()); ++k) {
      const size_t f = slow[k];
      const core::ForestBuildStats& b = r.builds[f];
      worst.push_back({{"frame", f}, {"ms", r.frameMs[f]}, {"overMedian", med > 0 ? r.frameMs[f] / med : 0.0},
                       {"firstBuilds", b.firstBuilds}, {"rebuilds", b.rebuilds}, {"leafArrays", b.leafArrays},
                       {"leafCaches", b.leafCaches}, {"ahead", b.ahead}});
    }
    j["stall"]["slowest"] = worst;
    size_t first = 0, rebuilt = 0, arrays = 0, caches = 0, ahead = 0;
    for (const core::ForestBuildStats& b : r.builds) {
      first += b.firstBuilds, rebuilt += b.rebuilds, arrays += b.leafArrays, caches += b.leafCaches, ahead += b.ahead;
    }
    j["builds"] = {{"firstBuilds", first}, {"rebuilds", rebuilt}, {"leafArrays", arrays}, {"leafCaches", caches},
                   {"ahead", ahead}};
  }
  return j;
}

/// Budget tracking: the first frame from which every later frame is within ±10 % of the target, and the
/// largest deviation after frame 5.
Json budgetSummary(const WalkResult& r, size_t target) {
  int settledFrom = -1;
  for (int k = static_cast<int>(r.trianglesPerFrame.size()) - 1; k >= 0; --k) {
    const double dev = std::fabs(static_cast<double>(r.trianglesPerFrame[k]) / static_cast<double>(target) - 1.0);
    if (dev > 0.10) break;
    settledFrom = k;
  }
  double worst = 0;
  for (size_t k = 5; k < r.trianglesPerFrame.size(); ++k) {
    worst = std::max(worst, std::fabs(static_cast<double>(r.trianglesPerFrame[k]) / static_cast<double>(target) - 1.0));
  }
  return Json{{"target", target}, {"withinTenPercentFromFrame", settledFrom}, {"maxDeviationAfterFrame5", worst}};
}

int runGenerate(const std::string& path, bool json) {
  const auto species = core::loadSpeciesFile(path);
  if (!species) {
    std::fputs(core::formatErrors(species.errors()).c_str(), stderr);
    return kExitInvalidInput;
  }
  core::Skeleton s;
  core::Pose pose;
  std::vector<core::BranchFrame> frames;
  core::Mesh mesh;
  size_t vertices = 0, triangles = 0, branches = 0, leaves = 0;
  double skeletonMs = 0, meshMs = 0;
  for (uint32_t seed = 0; seed <= 256; ++seed) {  // seed 0 warms the buffers up and is not counted
    const auto t0 = Clock::now();
    core::generateSkeleton(species.value(), seed == 0 ? 1 : seed, s);
    core::restPose(s, pose);
    core::forwardKinematics(s, pose, core::BranchFrame{}, 1.0f, frames);
    const double ms0 = msSince(t0);
    mesh.clear();
    const auto t1 = Clock::now();
    core::buildMesh(s, frames, 1.0f, core::MeshDetail{}, mesh);
    const double ms1 = msSince(t1);
    if (seed == 0) continue;
    skeletonMs += ms0, meshMs += ms1;
    vertices += mesh.vertexCount(), triangles += mesh.triangleCount();
    branches += s.branches.size(), leaves += s.leaves.size();
  }
  const double trees = 256;
  Json j;
  j["species"] = path;
  j["seeds"] = "1..256";
  j["detail"] = Json{{"radialSegments", core::MeshDetail{}.radialSegments},
                     {"lengthSegments", core::MeshDetail{}.lengthSegments}, {"leafDensity", 1}};
  j["branchesPerTree"] = static_cast<double>(branches) / trees;
  j["leavesPerTree"] = static_cast<double>(leaves) / trees;
  j["verticesPerTree"] = static_cast<double>(vertices) / trees;
  j["trianglesPerTree"] = static_cast<double>(triangles) / trees;
  j["skeletonMsPerTree"] = skeletonMs / trees;
  j["meshMsPerTree"] = meshMs / trees;
  j["msPerTree"] = (skeletonMs + meshMs) / trees;
  j["verticesPerMs"] = static_cast<double>(vertices) / (skeletonMs + meshMs);
  if (json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s, seeds 1..256, full detail, one thread\n", path.c_str());
    std::printf("  per tree: %.0f branches, %.0f leaves, %.0f vertices, %.0f triangles\n",
                j["branchesPerTree"].get<double>(), j["leavesPerTree"].get<double>(),
                j["verticesPerTree"].get<double>(), j["trianglesPerTree"].get<double>());
    std::printf("  ms per tree: %.3f (skeleton + FK %.3f, mesh %.3f); %.0f vertices per ms\n",
                j["msPerTree"].get<double>(), j["skeletonMsPerTree"].get<double>(), j["meshMsPerTree"].get<double>(),
                j["verticesPerMs"].get<double>());
  }
  return kExitOk;
}

/// Bytes per vertex, index, leaf quad and palette entry of both paths (the GPU path's packed rest meshes,
/// render/renderer.h).
Json bytesPerVertexJson() {
  return {{"cpuMesh", sizeof(core::MeshVertex)}, {"cpuIndex", sizeof(uint32_t)}, {"gpuBarkVertex", kRestBarkVertexBytes},
          {"gpuIndex", kRestIndexBytes}, {"gpuLeafQuad", kRestLeafBytes},
          {"cpuLeafQuad", 4 * sizeof(core::MeshVertex) + 6 * sizeof(uint32_t)}, {"paletteEntry", sizeof(core::PaletteEntry)}};
}

}  // namespace

int runBenchCommand(int argc, char** argv) {
  CLI::App app{"Measure the CPU side of a frame on a scripted walk (docs/performance.md)", "seedwood bench"};
  std::string file;
  std::string generate;
  int frames = 240;
  unsigned threads = 0;
  size_t budget = 200000;
  bool json = false;
  bool memoryOnly = false, unbounded = false, gpuOnly = false;
  size_t idleMb = 4, leafCacheMb = 8;
  float aheadM = 12.0f;
  size_t rebuildTriangles = 25000;  // an eighth of the default budget
  unsigned buildsAhead = 2;
  size_t maxTrees = 16384, onlyTrees = 0;
  app.add_option("FOREST", file, "forest file (default: presets/forests/forest256.json)");
  app.add_option("--generate", generate, "instead: regenerate this species from seeds 1..256 at full detail");
  app.add_option("--frames", frames, "frames of the walk")->check(CLI::Range(8, 100000))->capture_default_str();
  app.add_option("--threads", threads, "threads (0: hardware concurrency)")->check(CLI::Range(0u, 256u));
  app.add_option("--budget", budget, "triangle budget of the LOD loop")->check(CLI::Range(size_t{1000}, size_t{100000000}))
      ->capture_default_str();
  app.add_flag("--json", json, "print the results as JSON");
  app.add_flag("--memory", memoryOnly,
               "only the walks with LOD at 256, 1,024, 4,096 and 16,384 trees: memory, frame cost, stalls");
  app.add_flag("--gpu-only", gpuOnly, "only the 256-tree walk on the GPU path and CPU meshing, back to back");
  app.add_flag("--unbounded", unbounded, "every tree keeps its skeleton and caches (ForestSettings::memory off)");
  app.add_option("--max-trees", maxTrees, "with --memory: only the walks of at most this many trees")
      ->check(CLI::Range(size_t{1}, size_t{1} << 30))->capture_default_str();
  app.add_option("--only-trees", onlyTrees, "with --memory: only the walk of this many trees (256, 1024, 4096, 16384)")
      ->check(CLI::Range(size_t{0}, size_t{1} << 30));
  app.add_option("--rebuild-triangles", rebuildTriangles,
                 "GPU path: optional rest-mesh rebuilds per frame at most this many triangles (0: no allowance)")
      ->check(CLI::Range(size_t{0}, size_t{100000000}))->capture_default_str();
  app.add_option("--ahead-m", aheadM, "memory bound: build trees up to this many metres ahead of the view (0: off)")
      ->check(CLI::Range(0.0f, 1000.0f))->capture_default_str();
  app.add_option("--builds-ahead", buildsAhead, "memory bound: trees built ahead per frame at most")
      ->check(CLI::Range(0u, 1000u))->capture_default_str();
  app.add_option("--idle-mb", idleMb, "memory bound: MB of derived data kept for trees out of view")
      ->check(CLI::Range(size_t{0}, size_t{1} << 20))->capture_default_str();
  app.add_option("--leaf-cache-mb", leafCacheMb, "memory bound: MB of leaf caches")
      ->check(CLI::Range(size_t{0}, size_t{1} << 20))->capture_default_str();
  if (auto code = parseArgs(app, argc, argv)) return *code;
  if (!generate.empty()) return runGenerate(generate, json);

  if (file.empty()) file = findDefaultForest();
  const auto scene = core::loadSceneFile(file);
  if (!scene) {
    std::fputs(core::formatErrors(scene.errors()).c_str(), stderr);
    return kExitInvalidInput;
  }
  const core::ForestDesc& base = scene.value().forest;
  const unsigned n = core::resolveThreadCount(threads);
  core::ThreadPool pool(n);
  core::ThreadPool single(1);
  const Walk walk = makeWalk(base, frames);
  // Without LOD a frame costs seconds at 4,096 trees: those runs sample the same path with fewer frames.
  const Walk coarseWalk = makeWalk(base, std::min(frames, 16));
  auto say = [&](const char* what) {
    if (!json) std::fprintf(stderr, "  running %s...\n", what);
  };

  WalkOptions lod;
  lod.budget = budget;
  lod.memory.boundByView = !unbounded;
  lod.memory.idleBytes = idleMb << 20;
  lod.memory.leafCacheBytes = leafCacheMb << 20;
  lod.memory.aheadMargin = aheadM;
  lod.memory.buildsAhead = buildsAhead;
  lod.rebuildTriangles = rebuildTriangles;
  const Json memorySettings = {{"boundByView", !unbounded}, {"idleBytes", idleMb << 20}, {"leafCacheBytes", leafCacheMb << 20},
                               {"aheadMargin", aheadM}, {"buildsAhead", buildsAhead}};
  // What every report starts with: the forest, the walk's length, threads, budget and memory settings.
  const auto reportHeader = [&] {
    Json j;
    j["forest"] = file;
    j["frames"] = frames;
    j["threads"] = n;
    j["budget"] = budget;
    j["memorySettings"] = memorySettings;
    return j;
  };
  // The GPU path against CPU meshing on the same walk: the gpuPath block of the full bench and of --gpu-only.
  const auto gpuComparison = [&](const WalkResult& gpuWalk, const WalkResult& cpuWalk) {
    Json g = walkSummary(gpuWalk);
    g["budget"] = budgetSummary(gpuWalk, budget);
    g["cpuMeshingFrameMs"] = median(cpuWalk.frameMs);
    g["cpuFrameRatio"] = median(gpuWalk.frameMs) / median(cpuWalk.frameMs);
    g["uploadRatio"] = median(gpuWalk.uploadBytes) / median(cpuWalk.uploadBytes);
    g["rebuildTriangles"] = rebuildTriangles;
    g["bytesPerVertex"] = bytesPerVertexJson();
    return g;
  };
  if (memoryOnly) {
    // Tree count against memory and frame cost: each count's walk after a 256-tree reference walk run just
    // before it (the ratio's denominator). 16,384 trees are not run unbounded (every skeleton kept: ~25 GB).
    Json rows = Json::array();
    std::vector<double> counts, peaks, steadies, rssPeaks;
    for (int side : {1, 2, 4, 8}) {
      if (unbounded && side == 8) continue;
      if (side > 1 && base.trees.size() * static_cast<size_t>(side * side) > maxTrees) continue;
      if (onlyTrees != 0 && base.trees.size() * static_cast<size_t>(side * side) != onlyTrees) continue;
      const core::ForestDesc tiled = tileForest(base, side);
      say(("walk of " + std::to_string(tiled.trees.size()) + " trees").c_str());
      const WalkResult reference = runWalk(base, walk, lod, &pool);
      const WalkResult a = runWalk(tiled, walk, lod, &pool);
      Json row;
      row["trees"] = tiled.trees.size();
      row["withLod"] = walkSummary(a);
      row["withLod"]["budget"] = budgetSummary(a, budget);
      row["reference256FrameMs"] = median(reference.frameMs);
      row["lodFrameCostRatioTo256"] = median(a.frameMs) / median(reference.frameMs);
      counts.push_back(static_cast<double>(tiled.trees.size()));
      peaks.push_back(row["withLod"]["memory"]["peakBytes"].get<double>());
      steadies.push_back(row["withLod"]["memory"]["steadyBytes"].get<double>());
      rssPeaks.push_back(row["withLod"]["memory"]["rssPeakBytes"].get<double>());
      rows.push_back(row);
      if (!json) {
        const Json& m = row["withLod"]["memory"];
        const Json& st = row["withLod"]["stall"];
        auto splitText = [](const Json& sp) {
          char buf[256];
          std::snprintf(buf, sizeof buf,
                        "skeletons %.1f, leaf caches %.1f, animation %.1f, mesh %.1f (output %.1f), other %.1f MB; %zu resident",
                        sp["skeletons"].get<double>() / 1048576, sp["leafCaches"].get<double>() / 1048576,
                        sp["animation"].get<double>() / 1048576, sp["meshBuffers"].get<double>() / 1048576,
                        sp["outputMesh"].get<double>() / 1048576, sp["other"].get<double>() / 1048576,
                        sp["residentTrees"].get<size_t>());
          return std::string(buf);
        };
        std::printf("%zu trees: %.2f ms/frame (%.2fx the 256-tree %.2f ms); memory peak %.1f MB at frame %d (%s), "
                    "%zu animated, %zu meshed; steady %.1f MB (%.0f B/tree; %s), RSS peak %.1f MB; first frame %.0f ms, %zu triangles; "
                    "p99/median %.2f\n",
                    row["trees"].get<size_t>(), row["withLod"]["frameMs"].get<double>(),
                    row["lodFrameCostRatioTo256"].get<double>(), row["reference256FrameMs"].get<double>(),
                    m["peakBytes"].get<double>() / 1048576, m["peakFrame"].get<int>(), splitText(m["peak"]).c_str(),
                    m["peakAnimatedTrees"].get<size_t>(), m["peakMeshedTrees"].get<size_t>(),
                    m["steadyBytes"].get<double>() / 1048576, m["bytesPerTree"].get<double>(),
                    splitText(m["steady"]).c_str(), m["rssPeakBytes"].get<double>() / 1048576,
                    st["firstFrameMs"].get<double>(), st["firstFrameTriangles"].get<size_t>(),
                    st["p99OverMedian"].get<double>());
      }
    }
    Json j = reportHeader();
    j["scaling"] = rows;
    j["plot"] = {{"trees", counts}, {"memoryPeakBytes", peaks}, {"memorySteadyBytes", steadies}, {"rssPeakBytes", rssPeaks}};
    if (json) std::printf("%s\n", j.dump(2).c_str());
    return kExitOk;
  }
  WalkOptions cullOnly = lod;  // no geometric or animation LOD, frustum culling kept
  cullOnly.lod = false;
  WalkOptions noLod = cullOnly;  // the paper's "without LOD": every tree, full detail, every depth animated
  noLod.cull = false;
  WalkOptions regen = lod;
  regen.regenerate = true;
  WalkOptions hashed = lod;
  hashed.hash = true;
  WalkOptions gpuPath = lod;
  gpuPath.gpu = true;
  WalkOptions gpuHashed = gpuPath;
  gpuHashed.hash = true;

  if (gpuOnly) {
    // The GPU-path comparison alone (the figures of the full bench's gpuPath block, without the other walks).
    const WalkResult gpuWalk = runWalk(base, walk, gpuPath, &pool);
    const WalkResult cpuWalk = runWalk(base, walk, lod, &pool);
    Json j = reportHeader();
    Json g = gpuComparison(gpuWalk, cpuWalk);
    g["cpuMeshing"] = walkSummary(cpuWalk);
    g["cpuPerFrame"] = Json::array();
    for (size_t k = 0; k < cpuWalk.builds.size(); ++k) {
      const core::ForestBuildStats& b = cpuWalk.builds[k];
      g["cpuPerFrame"].push_back({cpuWalk.frameMs[k], b.firstBuilds, b.rebuilds, b.leafArrays, b.leafCaches, b.ahead});
    }
    g["perFrame"] = {{"frameMs", gpuWalk.frameMs}, {"updateMs", gpuWalk.updateMs}, {"prepareMs", gpuWalk.meshMs},
                     {"rebuiltTrees", gpuWalk.rebuiltTrees}, {"cpuMeshingFrameMs", cpuWalk.frameMs}};
    for (const core::ForestBuildStats& b : gpuWalk.builds) {
      g["perFrame"]["builds"].push_back({b.firstBuilds, b.rebuilds, b.leafArrays, b.leafCaches, b.ahead});
    }
    j["gpuPath"] = g;
    if (json) {
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("GPU path: %.2f ms/frame (update %.2f, prepare %.2f; p99/median %.2f) against CPU meshing %.2f "
                  "(update %.2f, LOD %.2f, mesh %.2f; p99/median %.2f): %.3fx; upload %.3fx\n",
                  g["frameMs"].get<double>(), g["updateMs"].get<double>(), g["meshMs"].get<double>(),
                  g["stall"]["p99OverMedian"].get<double>(), g["cpuMeshingFrameMs"].get<double>(),
                  g["cpuMeshing"]["updateMs"].get<double>(), g["cpuMeshing"]["lodMs"].get<double>(),
                  g["cpuMeshing"]["meshMs"].get<double>(), g["cpuMeshing"]["stall"]["p99OverMedian"].get<double>(),
                  g["cpuFrameRatio"].get<double>(), g["uploadRatio"].get<double>());
    }
    return kExitOk;
  }

  say("256-tree walk with LOD");
  const WalkResult withLod = runWalk(base, walk, lod, &pool);
  // Both paths on the same walk, back to back: CPU meshing (withLod) against the GPU path.
  say("256-tree walk on the GPU path");
  const WalkResult gpuWalk = runWalk(base, walk, gpuPath, &pool);
  const WalkResult cpuWalk = runWalk(base, walk, lod, &pool);
  const bool gpuIdentical = runWalk(base, walk, gpuHashed, &single).hash == runWalk(base, walk, gpuHashed, &pool).hash;
  say("256-tree walk without LOD");
  const WalkResult withoutLod = runWalk(base, coarseWalk, noLod, &pool);
  say("256-tree walk with culling only");
  const WalkResult cullingOnly = runWalk(base, coarseWalk, cullOnly, &pool);
  say("256-tree walk regenerating skeletons every frame");
  const WalkResult regenerated = runWalk(base, walk, regen, &pool);
  // The thread speed-up from walks on 1 and N threads taken in turn, three pairs: on a shared machine the
  // load drifts between runs, and a pair run back to back sees about the same machine. The identity check
  // is a separate pair of hashed walks (hashing every frame's mesh evicts the caches the next frame uses).
  say("256-tree walks on 1 and N threads in turn, then hashed on both");
  constexpr int kThreadPairs = 3;
  std::vector<double> pairSpeedups, oneThreadMs, nThreadMs;
  for (int k = 0; k < kThreadPairs; ++k) {
    const WalkResult one = runWalk(base, walk, lod, &single);
    const WalkResult many = runWalk(base, walk, lod, &pool);
    oneThreadMs.push_back(median(one.frameMs));
    nThreadMs.push_back(median(many.frameMs));
    pairSpeedups.push_back(oneThreadMs.back() / nThreadMs.back());
  }
  const bool identicalOutput = runWalk(base, walk, hashed, &single).hash == runWalk(base, walk, hashed, &pool).hash;
  say("memcpy bandwidth");
  const double copyBytesPerSecond = copyBandwidth();
  say("physics");
  const PhysicsCost physics = physicsCost(base);

  Json scaling = Json::array();
  std::vector<double> lodMs{median(withLod.frameMs)}, cullMs{median(cullingOnly.frameMs)},
      noLodMs{median(withoutLod.frameMs)}, gpuMs{median(gpuWalk.frameMs)};
  std::vector<size_t> counts{base.trees.size()};
  std::vector<double> memoryPeak{walkSummary(withLod)["memory"]["peakBytes"].get<double>()};
  for (int side : {2, 4, 8}) {
    if (unbounded && side == 8) continue;  // every skeleton of 16,384 trees kept: ~25 GB
    const core::ForestDesc tiled = tileForest(base, side);
    say(side == 2 ? "1,024-tree walks" : side == 4 ? "4,096-tree walks" : "16,384-tree walk");
    // The ratio to 256 trees from a 256-tree walk run just before, for the same reason as the thread pairs.
    const WalkResult reference = runWalk(base, walk, lod, &pool);
    const WalkResult a = runWalk(tiled, walk, lod, &pool);
    counts.push_back(tiled.trees.size());
    lodMs.push_back(median(a.frameMs));
    Json row;
    row["trees"] = tiled.trees.size();
    row["withLod"] = walkSummary(a);
    memoryPeak.push_back(row["withLod"]["memory"]["peakBytes"].get<double>());
    if (side < 8) {  // 16,384 trees: the LOD walk only
      const WalkResult ga = runWalk(tiled, walk, gpuPath, &pool);
      const WalkResult b = runWalk(tiled, coarseWalk, cullOnly, &pool);
      cullMs.push_back(median(b.frameMs));
      row["cullingOnly"] = walkSummary(b);
      row["gpuPath"] = walkSummary(ga);
      row["gpuPath"]["cpuFrameRatio"] = median(ga.frameMs) / median(a.frameMs);
      row["gpuPath"]["uploadRatio"] = median(ga.uploadBytes) / median(a.uploadBytes);
      gpuMs.push_back(median(ga.frameMs));
    }
    // Every tree at full detail holds 12 M triangles per 256 trees: run to 1,024 trees (2.5 GB of mesh),
    // not 4,096 (10 GB).
    if (side == 2) {
      const WalkResult c = runWalk(tiled, coarseWalk, noLod, &pool);
      noLodMs.push_back(median(c.frameMs));
      row["withoutLod"] = walkSummary(c);
    }
    row["reference256FrameMs"] = median(reference.frameMs);
    row["lodFrameCostRatioTo256"] = median(a.frameMs) / median(reference.frameMs);
    row["budget"] = budgetSummary(a, budget);
    scaling.push_back(row);
  }

  Json j = reportHeader();
  j["framesWithoutLod"] = coarseWalk.frames;
  j["walk"] = {{"from", {walk.from.x, walk.from.y}}, {"to", {walk.to.x, walk.to.y}}, {"frameStep", kFrameStep},
               {"viewport", {kViewWidth, kViewHeight}}, {"grabFrames", {frames / 4, frames / 2}}};
  j["withLod"] = walkSummary(withLod);
  j["withLod"]["budget"] = budgetSummary(withLod, budget);
  j["withoutLod"] = walkSummary(withoutLod);
  j["cullingOnly"] = walkSummary(cullingOnly);
  {
    Json g = gpuComparison(gpuWalk, cpuWalk);
    g["cpuMeshingUploadBytesPerFrame"] = median(cpuWalk.uploadBytes);
    g["meanUploadRatio"] = g["meanUploadBytesPerFrame"].get<double>() / walkSummary(cpuWalk)["meanUploadBytesPerFrame"].get<double>();
    g["identicalOutputOneAndNThreads"] = gpuIdentical;
    j["gpuPath"] = g;
  }
  j["lodSpeedup"] = median(withoutLod.frameMs) / median(withLod.frameMs);
  j["lodSpeedupOverCullingOnly"] = median(cullingOnly.frameMs) / median(withLod.frameMs);
  j["regenerateEveryFrame"] = walkSummary(regenerated);
  j["regenerateCostRatio"] = median(regenerated.frameMs) / median(withLod.frameMs);
  j["memcpyBytesPerSecond"] = copyBytesPerSecond;
  j["meshToCopyBandwidth"] = median(withLod.bytesPerSecond) / copyBytesPerSecond;
  j["meshToCopyBandwidthWithoutLod"] = median(withoutLod.bytesPerSecond) / copyBytesPerSecond;
  j["meshToCopyBandwidthCullingOnly"] = median(cullingOnly.bytesPerSecond) / copyBytesPerSecond;
  j["physics"] = {{"branches", physics.branches},
                  {"stepNsPerBranch", physics.stepNsPerBranch},
                  {"stepMsFor10000Branches", physics.stepNsPerBranch * 1e-2},
                  {"forestUpdateNsPerBranchStep", physics.forestNsPerBranch},
                  {"walkPhysicsStepsPerFrame", median(withLod.physicsSteps)}};
  j["scaling"] = scaling;
  j["threadSpeedup"] = {{"threads", n},
                        {"oneThreadFrameMs", median(oneThreadMs)},
                        {"nThreadFrameMs", median(nThreadMs)},
                        {"speedup", median(pairSpeedups)},
                        {"pairSpeedups", pairSpeedups},
                        {"identicalOutput", identicalOutput}};
  j["plot"] = {{"trees", counts}, {"withLodMs", lodMs}, {"cullingOnlyMs", cullMs}, {"withoutLodMs", noLodMs},
               {"gpuPathMs", gpuMs}, {"memoryPeakBytes", memoryPeak}};

  if (json) {
    std::printf("%s\n", j.dump(2).c_str());
    return kExitOk;
  }
  const Json& gp = j["gpuPath"];
  std::printf("GPU path (same walk): %.2f ms/frame against %.2f CPU meshing (%.2fx); upload %.0f KB/frame "
              "(rest meshes %.0f, palettes %.0f) against %.0f KB (%.3fx; mean %.3fx); %.0f triangles, %.1f rebuilds/frame, "
              "identical on 1 and N threads: %s\n",
              gp["frameMs"].get<double>(), gp["cpuMeshingFrameMs"].get<double>(), gp["cpuFrameRatio"].get<double>(),
              gp["uploadBytesPerFrame"].get<double>() / 1024, gp["meshUploadBytesPerFrame"].get<double>() / 1024,
              gp["paletteBytesPerFrame"].get<double>() / 1024, gp["cpuMeshingUploadBytesPerFrame"].get<double>() / 1024,
              gp["uploadRatio"].get<double>(), gp["meanUploadRatio"].get<double>(), gp["triangles"].get<double>(),
              gp["rebuiltTreesPerFrame"].get<double>(), gp["identicalOutputOneAndNThreads"].get<bool>() ? "yes" : "NO");
  const Json& wl = j["withLod"];
  const Json& wo = j["withoutLod"];
  const Json& wc = j["cullingOnly"];
  std::printf("seedwood bench %s: %d frames, %u threads, budget %zu triangles\n", file.c_str(), frames, n, budget);
  std::printf("256 trees   with LOD: %.2f ms/frame (update %.2f, LOD %.2f, mesh %.2f), %.0f triangles, %.0f vertices\n",
              wl["frameMs"].get<double>(), wl["updateMs"].get<double>(), wl["lodMs"].get<double>(), wl["meshMs"].get<double>(),
              wl["triangles"].get<double>(), wl["vertices"].get<double>());
  std::printf("         memory: peak %.1f MB, steady %.1f MB (%.0f B/tree), RSS peak %.1f MB; p99/median frame %.2f\n",
              wl["memory"]["peakBytes"].get<double>() / 1048576, wl["memory"]["steadyBytes"].get<double>() / 1048576,
              wl["memory"]["bytesPerTree"].get<double>(), wl["memory"]["rssPeakBytes"].get<double>() / 1048576,
              wl["stall"]["p99OverMedian"].get<double>());
  std::printf("         without LOD: %.2f ms/frame (update %.2f, mesh %.2f), %.0f triangles, %.0f vertices\n",
              wo["frameMs"].get<double>(), wo["updateMs"].get<double>(), wo["meshMs"].get<double>(),
              wo["triangles"].get<double>(), wo["vertices"].get<double>());
  std::printf("       culling only: %.2f ms/frame (update %.2f, mesh %.2f), %.0f triangles, %.0f vertices\n",
              wc["frameMs"].get<double>(), wc["updateMs"].get<double>(), wc["meshMs"].get<double>(),
              wc["triangles"].get<double>(), wc["vertices"].get<double>());
  std::printf("         LOD speed-up: %.1fx over no LOD, %.1fx over culling only\n", j["lodSpeedup"].get<double>(),
              j["lodSpeedupOverCullingOnly"].get<double>());
  std::printf("         budget: within 10%% from frame %d, worst deviation after frame 5: %.1f%%\n",
              wl["budget"]["withinTenPercentFromFrame"].get<int>(),
              100.0 * wl["budget"]["maxDeviationAfterFrame5"].get<double>());
  std::printf("         branches (median, animated trees): physical %.0f (max %.0f), procedural %.0f, fixed %.0f; "
              "%.0f trees culled\n",
              wl["branches"]["physical"].get<double>(), wl["maxPhysicalBranches"].get<double>(),
              wl["branches"]["procedural"].get<double>(), wl["branches"]["fixed"].get<double>(),
              wl["culledTrees"].get<double>());
  std::printf("         regenerate every frame: %.2f ms/frame (%.2fx)\n",
              j["regenerateEveryFrame"]["frameMs"].get<double>(), j["regenerateCostRatio"].get<double>());
  std::printf("mesh write: %.2f GB/s with LOD, %.2f GB/s without; memcpy %.2f GB/s: %.0f %% / %.0f %%\n",
              wl["meshBytesPerSecond"].get<double>() * 1e-9, wo["meshBytesPerSecond"].get<double>() * 1e-9,
              copyBytesPerSecond * 1e-9, 100.0 * j["meshToCopyBandwidth"].get<double>(),
              100.0 * j["meshToCopyBandwidthWithoutLod"].get<double>());
  std::printf("physics: %.1f ns per physical branch per step (stepPhysics, %zu branches: %.3f ms per step for "
              "10,000); %.1f ns with the whole forest update\n",
              physics.stepNsPerBranch, physics.branches, physics.stepNsPerBranch * 1e-2, physics.forestNsPerBranch);
  for (const Json& row : scaling) {
    std::printf("%zu trees with LOD: %.2f ms/frame (%.2fx the 256-tree cost), %.0f triangles; culling only %.2f ms",
                row["trees"].get<size_t>(), row["withLod"]["frameMs"].get<double>(),
                row["lodFrameCostRatioTo256"].get<double>(), row["withLod"]["triangles"].get<double>(),
                row.contains("cullingOnly") ? row["cullingOnly"]["frameMs"].get<double>() : 0.0);
    if (row.contains("withoutLod")) std::printf("; without LOD %.2f ms", row["withoutLod"]["frameMs"].get<double>());
    if (row.contains("gpuPath")) {
      std::printf("; GPU path %.2f ms (%.2fx), upload %.3fx", row["gpuPath"]["frameMs"].get<double>(),
                  row["gpuPath"]["cpuFrameRatio"].get<double>(), row["gpuPath"]["uploadRatio"].get<double>());
    }
    std::printf("; memory peak %.1f MB", row["withLod"]["memory"]["peakBytes"].get<double>() / 1048576);
    std::printf("\n");
  }
  std::printf("threads: 1 -> %u: %.2f -> %.2f ms/frame, speed-up %.2fx (median of %d back-to-back pairs), "
              "identical output: %s\n", n,
              j["threadSpeedup"]["oneThreadFrameMs"].get<double>(), j["threadSpeedup"]["nThreadFrameMs"].get<double>(),
              j["threadSpeedup"]["speedup"].get<double>(), kThreadPairs,
              j["threadSpeedup"]["identicalOutput"].get<bool>() ? "yes" : "NO");
  return kExitOk;
}

}  // namespace seedwood::editor
