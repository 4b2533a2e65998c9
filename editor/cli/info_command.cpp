// seedwood info FILE... [--json]: what the seeds of a species, forest or seed pack expand to, and
// what they weigh (file, binary species, seed pack).
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/parse_args.h"
#include "io/load_scene.h"
#include "io/seed_pack.h"
#include "io/species_binary.h"
#include "mesh/build_mesh.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::editor {
namespace {

struct TreeInfo {
  size_t branches = 0, leaves = 0, vertices = 0, triangles = 0;
  uint64_t hash = 0;
};

TreeInfo describeTree(const core::SpeciesParams& sp, const core::TreeInstance& t, core::Skeleton& skeleton,
                      core::Pose& pose, std::vector<core::BranchFrame>& frames, core::Mesh& mesh) {
  core::generateSkeleton(sp, t.seed, skeleton);
  core::restPose(skeleton, pose);
  core::forwardKinematics(skeleton, pose, core::instanceFrame(t.transform), t.transform.scale, frames);
  mesh.clear();
  core::buildMesh(skeleton, frames, t.transform.scale, core::MeshDetail{}, mesh);
  return {skeleton.branches.size(), skeleton.leaves.size(), mesh.vertexCount(), mesh.triangleCount(),
          core::hashSkeleton(skeleton)};
}

std::string hex(uint64_t v) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, v);
  return buf;
}

/// The description of one file, printed as text unless `json` (then returned for the caller to print).
std::optional<nlohmann::ordered_json> describeFile(const std::string& file, uint32_t seed, bool json) {
  const auto scene = loadSceneOrReport(file, seed);
  if (!scene) return std::nullopt;
  const core::ForestDesc& forest = scene->forest;

  nlohmann::ordered_json out;
  out["file"] = file;
  out["kind"] = scene->kind == core::DocumentKind::Species ? "species" : scene->kind == core::DocumentKind::Pack ? "pack" : "forest";
  std::error_code ec;
  const auto fileBytes = std::filesystem::file_size(file, ec);
  out["fileBytes"] = ec ? 0 : fileBytes;
  const std::vector<std::byte> pack = core::writePack(forest);
  const core::PackHeader header = core::readPackHeader(pack);
  out["packBytes"] = pack.size();
  out["packPayloadBytes"] = header.payloadBytes;
  out["packDeflated"] = header.deflated;
  nlohmann::ordered_json species = nlohmann::ordered_json::array();
  for (const core::SpeciesEntry& e : forest.species) {
    species.push_back({{"id", e.id}, {"name", e.params.name}, {"binaryBytes", core::encodeSpeciesBinary(e.params).size()}});
  }
  out["species"] = species;

  core::Skeleton skeleton;
  core::Pose pose;
  std::vector<core::BranchFrame> frames;
  core::Mesh mesh;
  TreeInfo total;
  nlohmann::ordered_json trees = nlohmann::ordered_json::array();
  for (size_t i = 0; i < forest.trees.size(); ++i) {
    const core::TreeInstance& t = forest.trees[i];
    const core::SpeciesEntry& e = forest.species[t.species];
    const TreeInfo ti = describeTree(e.params, t, skeleton, pose, frames, mesh);
    total.branches += ti.branches;
    total.leaves += ti.leaves;
    total.vertices += ti.vertices;
    total.triangles += ti.triangles;
    trees.push_back({{"index", i}, {"species", e.id}, {"seed", t.seed}, {"branches", ti.branches},
                     {"leaves", ti.leaves}, {"vertices", ti.vertices}, {"triangles", ti.triangles},
                     {"skeletonHash", hex(ti.hash)}});
  }
  out["trees"] = trees;
  out["total"] = {{"trees", forest.trees.size()}, {"branches", total.branches}, {"leaves", total.leaves},
                  {"vertices", total.vertices}, {"triangles", total.triangles}};
  out["winds"] = forest.winds.size();

  if (json) return out;
  std::printf("%s (%s, %zu bytes)\n", file.c_str(), out["kind"].get<std::string>().c_str(), out["fileBytes"].get<size_t>());
  std::printf("  seed pack %zu bytes (payload %zu bytes%s)\n", pack.size(), header.payloadBytes, header.deflated ? ", deflated" : "");
  for (const auto& s : species)
    std::printf("  species %-10s %-20s binary %4zu bytes\n", s["id"].get<std::string>().c_str(),
                s["name"].get<std::string>().c_str(), s["binaryBytes"].get<size_t>());
  const bool many = trees.size() > 12;
  for (size_t i = 0; i < trees.size() && (!many || i < 8); ++i) {
    const auto& t = trees[i];
    std::printf("  tree %3zu %-8s seed %-6u %6zu branches %7zu leaves %8zu vertices %8zu triangles  hash %s\n", i,
                t["species"].get<std::string>().c_str(), t["seed"].get<uint32_t>(), t["branches"].get<size_t>(),
                t["leaves"].get<size_t>(), t["vertices"].get<size_t>(), t["triangles"].get<size_t>(),
                t["skeletonHash"].get<std::string>().c_str());
  }
  if (many) std::printf("  ... %zu more trees (use --json for all)\n", trees.size() - 8);
  std::printf("  total: %zu trees, %zu branches, %zu leaves, %zu vertices, %zu triangles, %zu winds\n",
              forest.trees.size(), total.branches, total.leaves, total.vertices, total.triangles, forest.winds.size());
  return out;
}

}  // namespace

int runInfoCommand(int argc, char** argv) {
  CLI::App app("Describe what species, forests or seed packs generate (at full detail, rest pose) and their sizes.",
               "seedwood info");
  std::vector<std::string> files;
  bool json = false;
  uint32_t seed = 1;
  app.add_option("FILE", files, "species or forest JSON files, or seed packs")->required();
  app.add_flag("--json", json, "print JSON instead of text (an array when several files are given)");
  app.add_option("--seed", seed, "seed of the tree when FILE is a species")->capture_default_str();
  if (auto code = parseArgs(app, argc, argv)) return *code;

  bool failed = false;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const std::string& file : files) {
    auto out = describeFile(file, seed, json);
    if (!out) failed = true;
    else all.push_back(std::move(*out));
  }
  if (json && !all.empty()) std::printf("%s\n", (files.size() == 1 ? all[0] : all).dump(2).c_str());
  return failed ? kExitInvalidInput : kExitOk;
}

}  // namespace seedwood::editor
