#include "bench/bench_forest.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <vector>

#include <seedwood/parallel/thread_pool.h>

#include "bench/copy_bandwidth.h"
#include "bench/forest_physics_cost.h"
#include "bench/gpu_comparison.h"
#include "bench/median.h"
#include "bench/tile_forest.h"

namespace seedwood::bench {
namespace {

/// Walks on 1 and N threads taken in turn, this many pairs: on a shared machine the load drifts between runs,
/// and a pair run back to back sees about the same machine.
constexpr int kThreadPairs = 3;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void appendf(std::string& out, const char* format, ...) {
  char buf[2048];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  out += buf;
}

}  // namespace

Json benchForest(const core::ForestDesc& base, const BenchSettings& settings) {
  const auto say = [&](const std::string& what) {
    if (settings.progress) settings.progress(what);
  };
  core::ThreadPool pool(settings.threads);
  core::ThreadPool single(1);
  const Walk walk = walkAcross(base, settings.frames);
  const Walk coarseWalk = walkAcross(base, std::min(settings.frames, 16));
  const WalkOptions& lod = settings.walk;
  const size_t budget = lod.budget;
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

  say("256-tree walk with LOD");
  const WalkResult withLod = runWalk(base, walk, lod, &pool);
  // Both paths on the same walk, back to back: CPU meshing against the GPU path.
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
  // The identity check is a separate pair of hashed walks (hashing every frame's mesh evicts the caches the next
  // frame uses).
  say("256-tree walks on 1 and N threads in turn, then hashed on both");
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
  const ForestPhysicsCost physics = forestPhysicsCost(base);

  Json scaling = Json::array();
  std::vector<double> lodMs{median(withLod.frameMs)}, cullMs{median(cullingOnly.frameMs)},
      noLodMs{median(withoutLod.frameMs)}, gpuMs{median(gpuWalk.frameMs)};
  std::vector<size_t> counts{base.trees.size()};
  std::vector<double> memoryPeak{walkReport(withLod)["memory"]["peakBytes"].get<double>()};
  for (int side : {2, 4, 8}) {
    if (!lod.memory.boundByView && side == 8) continue;  // every skeleton of 16,384 trees kept: ~25 GB
    const core::ForestDesc tiled = tileForest(base, side);
    say(side == 2 ? "1,024-tree walks" : side == 4 ? "4,096-tree walks" : "16,384-tree walk");
    // The ratio to 256 trees from a 256-tree walk run just before, for the same reason as the thread pairs.
    const WalkResult reference = runWalk(base, walk, lod, &pool);
    const WalkResult a = runWalk(tiled, walk, lod, &pool);
    counts.push_back(tiled.trees.size());
    lodMs.push_back(median(a.frameMs));
    Json row;
    row["trees"] = tiled.trees.size();
    row["withLod"] = walkReport(a);
    memoryPeak.push_back(row["withLod"]["memory"]["peakBytes"].get<double>());
    if (side < 8) {  // 16,384 trees: the LOD walk only
      const WalkResult ga = runWalk(tiled, walk, gpuPath, &pool);
      const WalkResult b = runWalk(tiled, coarseWalk, cullOnly, &pool);
      cullMs.push_back(median(b.frameMs));
      row["cullingOnly"] = walkReport(b);
      row["gpuPath"] = walkReport(ga);
      row["gpuPath"]["cpuFrameRatio"] = median(ga.frameMs) / median(a.frameMs);
      row["gpuPath"]["uploadRatio"] = median(ga.uploadBytes) / median(a.uploadBytes);
      gpuMs.push_back(median(ga.frameMs));
    }
    // Every tree at full detail holds 12 M triangles per 256 trees: run to 1,024 trees (2.5 GB of mesh), not
    // 4,096 (10 GB).
    if (side == 2) {
      const WalkResult c = runWalk(tiled, coarseWalk, noLod, &pool);
      noLodMs.push_back(median(c.frameMs));
      row["withoutLod"] = walkReport(c);
    }
    row["reference256FrameMs"] = median(reference.frameMs);
    row["lodFrameCostRatioTo256"] = median(a.frameMs) / median(reference.frameMs);
    row["budget"] = budgetReport(a, budget);
    scaling.push_back(row);
  }

  Json j = reportHeader(settings);
  j["framesWithoutLod"] = coarseWalk.frames;
  j["walk"] = {{"from", {walk.from.x, walk.from.y}}, {"to", {walk.to.x, walk.to.y}}, {"frameStep", kWalkFrameStep},
               {"viewport", {kWalkViewWidth, kWalkViewHeight}}, {"grabFrames", {settings.frames / 4, settings.frames / 2}}};
  j["withLod"] = walkReport(withLod);
  j["withLod"]["budget"] = budgetReport(withLod, budget);
  j["withoutLod"] = walkReport(withoutLod);
  j["cullingOnly"] = walkReport(cullingOnly);
  {
    Json g = gpuComparison(gpuWalk, cpuWalk, gpuPath);
    g["cpuMeshingUploadBytesPerFrame"] = median(cpuWalk.uploadBytes);
    g["meanUploadRatio"] = g["meanUploadBytesPerFrame"].get<double>() / walkReport(cpuWalk)["meanUploadBytesPerFrame"].get<double>();
    g["identicalOutputOneAndNThreads"] = gpuIdentical;
    j["gpuPath"] = g;
  }
  j["lodSpeedup"] = median(withoutLod.frameMs) / median(withLod.frameMs);
  j["lodSpeedupOverCullingOnly"] = median(cullingOnly.frameMs) / median(withLod.frameMs);
  j["regenerateEveryFrame"] = walkReport(regenerated);
  j["regenerateCostRatio"] = median(regenerated.frameMs) / median(withLod.frameMs);
  j["memcpyBytesPerSecond"] = copyBytesPerSecond;
  j["meshToCopyBandwidth"] = median(withLod.bytesPerSecond) / copyBytesPerSecond;
  j["meshToCopyBandwidthWithoutLod"] = median(withoutLod.bytesPerSecond) / copyBytesPerSecond;
  j["meshToCopyBandwidthCullingOnly"] = median(cullingOnly.bytesPerSecond) / copyBytesPerSecond;
  // One stepPhysics alone is BM_PhysicsStep (tests/bench/pipeline_bench.cpp).
  j["physics"] = {{"branches", physics.branches},
                  {"forestUpdateNsPerBranchStep", physics.forestNsPerBranch},
                  {"walkPhysicsStepsPerFrame", median(withLod.physicsSteps)}};
  j["scaling"] = scaling;
  j["threadSpeedup"] = {{"threads", settings.threads},
                        {"oneThreadFrameMs", median(oneThreadMs)},
                        {"nThreadFrameMs", median(nThreadMs)},
                        {"speedup", median(pairSpeedups)},
                        {"pairSpeedups", pairSpeedups},
                        {"identicalOutput", identicalOutput}};
  j["plot"] = {{"trees", counts}, {"withLodMs", lodMs}, {"cullingOnlyMs", cullMs}, {"withoutLodMs", noLodMs},
               {"gpuPathMs", gpuMs}, {"memoryPeakBytes", memoryPeak}};
  return j;
}

std::string forestText(const Json& j) {
  std::string out;
  const Json& gp = j["gpuPath"];
  appendf(out,
          "GPU path (same walk): %.2f ms/frame against %.2f CPU meshing (%.2fx); upload %.0f KB/frame "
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
  appendf(out, "seedwood bench %s: %d frames, %u threads, budget %zu triangles\n", j["forest"].get<std::string>().c_str(),
          j["frames"].get<int>(), j["threads"].get<unsigned>(), j["budget"].get<size_t>());
  appendf(out, "256 trees   with LOD: %.2f ms/frame (update %.2f, LOD %.2f, mesh %.2f), %.0f triangles, %.0f vertices\n",
          wl["frameMs"].get<double>(), wl["updateMs"].get<double>(), wl["lodMs"].get<double>(), wl["meshMs"].get<double>(),
          wl["triangles"].get<double>(), wl["vertices"].get<double>());
  appendf(out, "         memory: peak %.1f MB, steady %.1f MB (%.0f B/tree), RSS peak %.1f MB; p99/median frame %.2f\n",
          wl["memory"]["peakBytes"].get<double>() / 1048576, wl["memory"]["steadyBytes"].get<double>() / 1048576,
          wl["memory"]["bytesPerTree"].get<double>(), wl["memory"]["rssPeakBytes"].get<double>() / 1048576,
          wl["stall"]["p99OverMedian"].get<double>());
  appendf(out, "         without LOD: %.2f ms/frame (update %.2f, mesh %.2f), %.0f triangles, %.0f vertices\n",
          wo["frameMs"].get<double>(), wo["updateMs"].get<double>(), wo["meshMs"].get<double>(),
          wo["triangles"].get<double>(), wo["vertices"].get<double>());
  appendf(out, "       culling only: %.2f ms/frame (update %.2f, mesh %.2f), %.0f triangles, %.0f vertices\n",
          wc["frameMs"].get<double>(), wc["updateMs"].get<double>(), wc["meshMs"].get<double>(),
          wc["triangles"].get<double>(), wc["vertices"].get<double>());
  appendf(out, "         LOD speed-up: %.1fx over no LOD, %.1fx over culling only\n", j["lodSpeedup"].get<double>(),
          j["lodSpeedupOverCullingOnly"].get<double>());
  appendf(out, "         budget: within 10%% from frame %d, worst deviation after frame 5: %.1f%%\n",
          wl["budget"]["withinTenPercentFromFrame"].get<int>(), 100.0 * wl["budget"]["maxDeviationAfterFrame5"].get<double>());
  appendf(out,
          "         branches (median, animated trees): physical %.0f (max %.0f), procedural %.0f, fixed %.0f; "
          "%.0f trees culled\n",
          wl["branches"]["physical"].get<double>(), wl["maxPhysicalBranches"].get<double>(),
          wl["branches"]["procedural"].get<double>(), wl["branches"]["fixed"].get<double>(), wl["culledTrees"].get<double>());
  appendf(out, "         regenerate every frame: %.2f ms/frame (%.2fx)\n", j["regenerateEveryFrame"]["frameMs"].get<double>(),
          j["regenerateCostRatio"].get<double>());
  appendf(out, "mesh write: %.2f GB/s with LOD, %.2f GB/s without; memcpy %.2f GB/s: %.0f %% / %.0f %%\n",
          wl["meshBytesPerSecond"].get<double>() * 1e-9, wo["meshBytesPerSecond"].get<double>() * 1e-9,
          j["memcpyBytesPerSecond"].get<double>() * 1e-9, 100.0 * j["meshToCopyBandwidth"].get<double>(),
          100.0 * j["meshToCopyBandwidthWithoutLod"].get<double>());
  appendf(out,
          "physics: %.1f ns per physical branch per step with the whole forest update (%zu branches; one stepPhysics "
          "alone: BM_PhysicsStep)\n",
          j["physics"]["forestUpdateNsPerBranchStep"].get<double>(), j["physics"]["branches"].get<size_t>());
  for (const Json& row : j["scaling"]) {
    appendf(out, "%zu trees with LOD: %.2f ms/frame (%.2fx the 256-tree cost), %.0f triangles; culling only %.2f ms",
            row["trees"].get<size_t>(), row["withLod"]["frameMs"].get<double>(), row["lodFrameCostRatioTo256"].get<double>(),
            row["withLod"]["triangles"].get<double>(),
            row.contains("cullingOnly") ? row["cullingOnly"]["frameMs"].get<double>() : 0.0);
    if (row.contains("withoutLod")) appendf(out, "; without LOD %.2f ms", row["withoutLod"]["frameMs"].get<double>());
    if (row.contains("gpuPath")) {
      appendf(out, "; GPU path %.2f ms (%.2fx), upload %.3fx", row["gpuPath"]["frameMs"].get<double>(),
              row["gpuPath"]["cpuFrameRatio"].get<double>(), row["gpuPath"]["uploadRatio"].get<double>());
    }
    appendf(out, "; memory peak %.1f MB\n", row["withLod"]["memory"]["peakBytes"].get<double>() / 1048576);
  }
  const Json& ts = j["threadSpeedup"];
  appendf(out, "threads: 1 -> %u: %.2f -> %.2f ms/frame, speed-up %.2fx (median of %d back-to-back pairs), identical output: %s\n",
          ts["threads"].get<unsigned>(), ts["oneThreadFrameMs"].get<double>(), ts["nThreadFrameMs"].get<double>(),
          ts["speedup"].get<double>(), static_cast<int>(ts["pairSpeedups"].size()), ts["identicalOutput"].get<bool>() ? "yes" : "NO");
  return out;
}

}  // namespace seedwood::bench
