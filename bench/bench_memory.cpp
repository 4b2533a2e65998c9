#include "bench/bench_memory.h"

#include <cstdio>
#include <vector>

#include <seedwood/parallel/thread_pool.h>

#include "bench/median.h"
#include "bench/tile_forest.h"

namespace seedwood::bench {
namespace {

std::string splitText(const Json& sp) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "skeletons %.1f, leaf caches %.1f, animation %.1f, mesh %.1f (output %.1f), other %.1f MB; %zu resident",
                sp["skeletons"].get<double>() / 1048576, sp["leafCaches"].get<double>() / 1048576,
                sp["animation"].get<double>() / 1048576, sp["meshBuffers"].get<double>() / 1048576,
                sp["outputMesh"].get<double>() / 1048576, sp["other"].get<double>() / 1048576,
                sp["residentTrees"].get<size_t>());
  return buf;
}

}  // namespace

Json benchMemory(const core::ForestDesc& base, const BenchSettings& settings) {
  core::ThreadPool pool(settings.threads);
  const Walk walk = walkAcross(base, settings.frames);
  const WalkOptions& lod = settings.walk;
  Json rows = Json::array();
  std::vector<double> counts, peaks, steadies, rssPeaks;
  for (int side : {1, 2, 4, 8}) {
    const size_t trees = base.trees.size() * static_cast<size_t>(side * side);
    if (!lod.memory.boundByView && side == 8) continue;
    if (side > 1 && trees > settings.maxTrees) continue;
    if (settings.onlyTrees != 0 && trees != settings.onlyTrees) continue;
    const core::ForestDesc tiled = tileForest(base, side);
    if (settings.progress) settings.progress("walk of " + std::to_string(tiled.trees.size()) + " trees");
    const WalkResult reference = runWalk(base, walk, lod, &pool);
    const WalkResult a = runWalk(tiled, walk, lod, &pool);
    Json row;
    row["trees"] = tiled.trees.size();
    row["withLod"] = walkReport(a);
    row["withLod"]["budget"] = budgetReport(a, lod.budget);
    // Every frame, for stalls beyond the five slowest (stall.slowest): ms of the frame and its phases, and
    // what the forest built in it (first builds, rebuilds, Leaf arrays, leaf caches, of them built ahead).
    row["withLod"]["perFrame"] = {{"frameMs", a.frameMs}, {"updateMs", a.updateMs}, {"lodMs", a.lodMs},
                                  {"meshMs", a.meshMs}, {"builds", buildsPerFrame(a)}};
    row["reference256FrameMs"] = median(reference.frameMs);
    row["lodFrameCostRatioTo256"] = median(a.frameMs) / median(reference.frameMs);
    counts.push_back(static_cast<double>(tiled.trees.size()));
    peaks.push_back(row["withLod"]["memory"]["peakBytes"].get<double>());
    steadies.push_back(row["withLod"]["memory"]["steadyBytes"].get<double>());
    rssPeaks.push_back(row["withLod"]["memory"]["rssPeakBytes"].get<double>());
    rows.push_back(row);
  }
  Json j = reportHeader(settings);
  j["scaling"] = rows;
  j["plot"] = {{"trees", counts}, {"memoryPeakBytes", peaks}, {"memorySteadyBytes", steadies}, {"rssPeakBytes", rssPeaks}};
  return j;
}

std::string memoryText(const Json& report) {
  std::string out;
  for (const Json& row : report["scaling"]) {
    const Json& m = row["withLod"]["memory"];
    const Json& st = row["withLod"]["stall"];
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "%zu trees: %.2f ms/frame (%.2fx the 256-tree %.2f ms); memory peak %.1f MB at frame %d (%s), "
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
    out += buf;
  }
  return out;
}

}  // namespace seedwood::bench
