// seedwood bench: the command over the benchmark suite beside the library (bench/, docs/performance.md): parse
// the flags, load the forest, run one suite, print its report as text or JSON.
#include "cli/bench_command.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include "bench/bench_forest.h"
#include "bench/bench_gpu_path.h"
#include "bench/bench_memory.h"
#include "bench/generation_report.h"
#include "cli/command_line.h"
#include "cli/parse_args.h"
#include "io/load_scene.h"
#include "io/species_io.h"
#include "parallel/thread_pool.h"

namespace seedwood::editor {
namespace {

std::string findDefaultForest() {
  namespace fs = std::filesystem;
  for (const fs::path& p : {fs::path("presets/forests/forest256.json"), fs::path("../presets/forests/forest256.json"),
                            fs::path(SEEDWOOD_PRESETS_DIR) / "forests/forest256.json"}) {
    if (fs::exists(p)) return p.string();
  }
  return (fs::path(SEEDWOOD_PRESETS_DIR) / "forests/forest256.json").string();
}

int runGenerate(const std::string& path, bool json) {
  const auto species = core::loadSpeciesFile(path);
  if (!species) {
    std::fputs(core::formatErrors(species.errors()).c_str(), stderr);
    return kExitInvalidInput;
  }
  const bench::Json j = bench::generationReport(species.value(), path);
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

}  // namespace

int runBenchCommand(int argc, char** argv) {
  CLI::App app{"Measure the CPU side of a frame on a scripted walk (docs/performance.md)", "seedwood bench"};
  std::string file;
  std::string generate;
  unsigned threads = 0;
  bool json = false;
  bool memoryOnly = false, unbounded = false, gpuOnly = false;
  size_t idleMb = 4, leafCacheMb = 8, idleRestMb = 8;
  bench::BenchSettings s;
  s.walk.memory.aheadMargin = 12.0f;
  s.walk.gpuSettings.rebuildTriangles = 25000;  // an eighth of the default budget
  app.add_option("FOREST", file, "forest file (default: presets/forests/forest256.json)");
  app.add_option("--generate", generate, "instead: regenerate this species from seeds 1..256 at full detail");
  app.add_option("--frames", s.frames, "frames of the walk")->check(CLI::Range(8, 100000))->capture_default_str();
  app.add_option("--threads", threads, "threads (0: hardware concurrency)")->check(CLI::Range(0u, 256u));
  app.add_option("--budget", s.walk.budget, "triangle budget of the LOD loop")
      ->check(CLI::Range(size_t{1000}, size_t{100000000}))->capture_default_str();
  app.add_flag("--json", json, "print the results as JSON");
  app.add_flag("--memory", memoryOnly,
               "only the walks with LOD at 256, 1,024, 4,096 and 16,384 trees: memory, frame cost, stalls");
  app.add_flag("--gpu-only", gpuOnly, "only the 256-tree walk on the GPU path and CPU meshing, back to back");
  app.add_flag("--unbounded", unbounded, "every tree keeps its skeleton and caches (ForestSettings::memory off)");
  app.add_option("--max-trees", s.maxTrees, "with --memory: only the walks of at most this many trees")
      ->check(CLI::Range(size_t{1}, size_t{1} << 30))->capture_default_str();
  app.add_option("--only-trees", s.onlyTrees, "with --memory: only the walk of this many trees (256, 1024, 4096, 16384)")
      ->check(CLI::Range(size_t{0}, size_t{1} << 30));
  app.add_option("--rebuild-triangles", s.walk.gpuSettings.rebuildTriangles,
                 "GPU path: optional rest-mesh rebuilds per frame at most this many triangles (0: no allowance)")
      ->check(CLI::Range(size_t{0}, size_t{100000000}))->capture_default_str();
  app.add_option("--idle-rest-mb", idleRestMb, "GPU path: MB of rest meshes kept for trees not drawn")
      ->check(CLI::Range(size_t{0}, size_t{1} << 20))->capture_default_str();
  app.add_option("--ahead-m", s.walk.memory.aheadMargin, "memory bound: build trees up to this many metres ahead of the view (0: off)")
      ->check(CLI::Range(0.0f, 1000.0f))->capture_default_str();
  app.add_option("--builds-ahead", s.walk.memory.buildsAhead, "memory bound: trees built ahead per frame at most")
      ->check(CLI::Range(0u, 1000u))->capture_default_str();
  app.add_option("--ahead-branches", s.walk.memory.aheadBranches,
                 "memory bound: branches of the trees built ahead per frame at most (one tree at least)")
      ->check(CLI::Range(0u, 100000000u))->capture_default_str();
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
  s.forestName = file;
  s.threads = core::resolveThreadCount(threads);
  s.walk.memory.boundByView = !unbounded;
  s.walk.memory.idleBytes = idleMb << 20;
  s.walk.memory.leafCacheBytes = leafCacheMb << 20;
  s.walk.gpuSettings.idleRestBytes = idleRestMb << 20;
  if (!json) s.progress = [](const std::string& what) { std::fprintf(stderr, "  running %s...\n", what.c_str()); };

  const bench::Json report = memoryOnly ? bench::benchMemory(base, s)
                             : gpuOnly  ? bench::benchGpuPath(base, s)
                                        : bench::benchForest(base, s);
  if (json) {
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    const std::string text = memoryOnly ? bench::memoryText(report) : gpuOnly ? bench::gpuPathText(report) : bench::forestText(report);
    std::fputs(text.c_str(), stdout);
  }
  return kExitOk;
}

}  // namespace seedwood::editor
