// The engine seams of the runtime API (docs/runtime.md): a game's own job system, its own view and
// projection matrices, the y-up conversion, per-tree mesh ranges, edits that touch one tree only, and the
// version. Each test compares against the path the rest of the suite already checks.
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "forest/forest.h"
#include "io/forest_io.h"
#include "io/load_scene.h"
#include "lod/lod_view.h"
#include "mesh_measures.h"
#include "parallel/job_system.h"
#include "parallel/thread_pool.h"
#include "version.h"
#include "view/up_axis.h"

namespace seedwood::core {
namespace {

constexpr double kStep = 1.0 / 30.0;

ForestDesc grove() {
  const auto scene = loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json");
  EXPECT_TRUE(scene.ok());
  return scene.ok() ? scene.value().forest : ForestDesc{};
}

/// A job system as a game might write one: runs every loop on the calling thread, last index first,
/// naming the threads 2, 1, 0, 2, 1, … so that per-thread scratch is really shared out.
class SerialReversedJobs final : public JobSystem {
 public:
  [[nodiscard]] unsigned threadCount() const override { return 3; }
  void parallelFor(size_t count, Job job, void* context) override {
    ++loops;
    for (size_t k = count; k-- > 0;) job(context, k, static_cast<unsigned>(k % 3));
  }
  int loops = 0;
};

/// Plays `frames` frames of a slow orbit with a grab, meshing with the budget; returns the last mesh.
Mesh play(Forest& f, int frames) {
  LodBudget budget;
  budget.targetTriangles = 60000;
  Mesh mesh;
  for (int k = 0; k < frames; ++k) {
    Camera c = f.desc().camera;
    c.yaw += 2.0f * static_cast<float>(k);
    const LodView view = makeLodView(c, 640, 360);
    if (k == 3) f.grab(TreeId{0}, 1, f.frames(TreeId{0})[1].origin + glm::vec3(0.3f, 0, 0.2f));
    if (k == 8) f.release();
    f.update(k * kStep, kStep, view);
    mesh.clear();
    f.appendMesh(view, &budget, mesh);
  }
  return mesh;
}

TEST(RuntimeApi, GameJobSystemGivesTheSameBytesAsThePoolAndTheCallingThread) {
  const ForestDesc d = grove();
  Forest inline_(d), pooled(d), game(d);
  ThreadPool pool(2);
  SerialReversedJobs jobs;
  pooled.setJobSystem(&pool);
  game.setJobSystem(&jobs);
  const Mesh a = play(inline_, 12), b = play(pooled, 12), c = play(game, 12);
  ASSERT_GT(a.triangleCount(), 0u);
  EXPECT_TRUE(test::sameMeshBytes(a, b));
  EXPECT_TRUE(test::sameMeshBytes(a, c));
  EXPECT_GT(jobs.loops, 12);  // the forest did run its loops through the game's job system
  for (uint32_t t = 0; t < inline_.treeCount(); ++t) {
    EXPECT_EQ(inline_.pose(TreeId{t}).theta, game.pose(TreeId{t}).theta);
    EXPECT_EQ(inline_.pose(TreeId{t}).phi, game.pose(TreeId{t}).phi);
  }
}

TEST(RuntimeApi, ViewFromMatricesSelectsLikeTheOrbitCamera) {
  const ForestDesc d = grove();
  for (const float distance : {8.0f, 25.0f, 60.0f, 140.0f}) {
    Camera c = d.camera;
    c.distance = distance;
    const float w = 800, h = 450;
    const LodView orbit = makeLodView(c, w, h);
    const LodView game = makeLodView(cameraView(c), cameraProjection(c, w / h), h);
    EXPECT_NEAR(game.kappa, orbit.kappa, 1e-5f * orbit.kappa);
    EXPECT_NEAR(glm::length(game.eye - orbit.eye), 0.0f, 1e-4f * distance);
    Forest a(d), b(d);
    Mesh ma, mb;
    a.update(0, 0, orbit);
    b.update(0, 0, game);
    a.appendMesh(orbit, 1.0f, ma);
    b.appendMesh(game, 1.0f, mb);
    ASSERT_EQ(a.meshedTrees(), b.meshedTrees()) << distance;
    for (uint32_t t = 0; t < a.treeCount(); ++t) {
      const auto la = a.branchLod(TreeId{t}), lb = b.branchLod(TreeId{t});
      ASSERT_EQ(la.size(), lb.size());
      for (size_t i = 0; i < la.size(); ++i) {
        EXPECT_EQ(la[i].radial, lb[i].radial) << distance << " tree " << t << " branch " << i;
        EXPECT_EQ(la[i].rings, lb[i].rings) << distance << " tree " << t << " branch " << i;
        EXPECT_NEAR(la[i].scale, lb[i].scale, 1e-4f) << distance << " tree " << t << " branch " << i;
      }
    }
    EXPECT_EQ(ma.triangleCount(), mb.triangleCount()) << distance;
  }
}

TEST(RuntimeApi, UpAxisHelpersAreInverseRotations) {
  const glm::vec3 p(1.5f, -2.0f, 7.0f);
  EXPECT_EQ(toYUp(p), glm::vec3(1.5f, 7.0f, 2.0f));  // the sky (z) becomes y
  EXPECT_EQ(fromYUp(toYUp(p)), p);
  EXPECT_EQ(glm::vec3(zUpToYUp() * glm::vec4(p, 1)), toYUp(p));
  EXPECT_EQ(yUpToZUp() * zUpToYUp(), glm::mat4(1.0f));
  // A y-up engine's view matrix times zUpToYUp is the z-up view Seedwood needs: same LOD view.
  const Camera c = grove().camera;
  const glm::mat4 yUpView = cameraView(c) * yUpToZUp();
  const LodView a = makeLodView(cameraView(c), cameraProjection(c, 2), 300);
  const LodView b = makeLodView(yUpView * zUpToYUp(), cameraProjection(c, 2), 300);
  EXPECT_NEAR(glm::length(a.eye - b.eye), 0.0f, 1e-4f);
}

TEST(RuntimeApi, DrawnTreesTileTheMergedBuffers) {
  Forest f(grove());
  const LodView view = makeLodView(f.desc().camera, 640, 360);
  f.update(0, 0, view);
  Mesh mesh;
  f.appendMesh(view, 1.0f, mesh);
  const auto draws = f.drawnTrees();
  ASSERT_EQ(draws.size(), f.meshedTrees());
  ASSERT_GT(draws.size(), 1u);
  size_t bv = 0, bi = 0, lv = 0, li = 0;
  for (const TreeDraw& d : draws) {
    EXPECT_EQ(d.barkVertices.first, bv);
    EXPECT_EQ(d.barkIndices.first, bi);
    EXPECT_EQ(d.leafVertices.first, lv);
    EXPECT_EQ(d.leafIndices.first, li);
    EXPECT_EQ(d.lodFactor, 1.0f);
    for (size_t k = 0; k < d.barkIndices.count; ++k) {  // a tree's indices address its own vertices
      const uint32_t v = mesh.bark.indices[d.barkIndices.first + k];
      ASSERT_GE(v, d.barkVertices.first);
      ASSERT_LT(v, d.barkVertices.first + d.barkVertices.count);
    }
    bv += d.barkVertices.count, bi += d.barkIndices.count, lv += d.leafVertices.count, li += d.leafIndices.count;
  }
  EXPECT_EQ(bv, mesh.bark.vertices.size());
  EXPECT_EQ(bi, mesh.bark.indices.size());
  EXPECT_EQ(lv, mesh.leaves.vertices.size());
  EXPECT_EQ(li, mesh.leaves.indices.size());
}

/// Each tree's branch array, by address: a tree that was not rebuilt keeps its very buffer.
std::vector<const Branch*> branchBuffers(const Forest& f) {
  std::vector<const Branch*> out;
  for (uint32_t t = 0; t < f.treeCount(); ++t) out.push_back(f.skeleton(TreeId{t}).branches.data());
  return out;
}

TEST(RuntimeApi, RemovingAddingAndMovingATreeLeavesTheOthersUntouched) {
  const ForestDesc d = grove();
  ASSERT_GE(d.trees.size(), 4u);
  Forest f(d);
  f.update(0, 0, unculledView(d.camera));
  f.update(kStep, kStep, unculledView(d.camera));
  const auto before = branchBuffers(f);
  std::vector<std::vector<float>> poses;
  for (uint32_t t = 0; t < f.treeCount(); ++t) poses.push_back(f.pose(TreeId{t}).theta);

  f.removeTree(TreeId{0});  // every other tree shifts down one id, with its skeleton and pose
  auto after = branchBuffers(f);
  ASSERT_EQ(after.size(), before.size() - 1);
  for (size_t t = 0; t < after.size(); ++t) {
    EXPECT_EQ(after[t], before[t + 1]) << t;
    EXPECT_EQ(f.pose(TreeId{static_cast<uint32_t>(t)}).theta, poses[t + 1]) << t;
  }
  const TreeId added = f.addTree(d.trees[0]);
  EXPECT_EQ(added.value, f.treeCount() - 1);
  EXPECT_EQ(hashSkeleton(f.skeleton(added)), hashSkeleton(Forest(d).skeleton(TreeId{0})));
  after = branchBuffers(f);
  for (size_t t = 0; t + 1 < after.size(); ++t) EXPECT_EQ(after[t], before[t + 1]) << t;

  Transform moved = f.transform(TreeId{1});
  moved.position += glm::vec3(3, -2, 0);
  f.moveTree(TreeId{1}, moved);
  const auto movedBuffers = branchBuffers(f);
  EXPECT_EQ(movedBuffers, after);  // the moved tree keeps its skeleton too: same species and seed
  EXPECT_EQ(f.frames(TreeId{1})[0].origin, moved.position);
  EXPECT_EQ(f.desc().trees[1].transform, moved);

  // The same through setDesc, as an editor applies a document: removing the first tree rebuilds nothing.
  ForestDesc fewer = d;
  fewer.trees.erase(fewer.trees.begin());
  Forest g(d);
  const auto gBefore = branchBuffers(g);
  g.setDesc(fewer);
  const auto gAfter = branchBuffers(g);
  for (size_t t = 0; t < gAfter.size(); ++t) EXPECT_EQ(gAfter[t], gBefore[t + 1]) << t;
  // And the result is the forest built from scratch, bit for bit.
  Forest fresh(fewer);
  for (uint32_t t = 0; t < fresh.treeCount(); ++t) {
    EXPECT_EQ(hashSkeleton(g.skeleton(TreeId{t})), hashSkeleton(fresh.skeleton(TreeId{t})));
  }
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RuntimeApi, ForestFromMemoryWithASpeciesResolverIsTheForestFromFiles) {
  const std::string dir = std::string(SEEDWOOD_PRESETS_DIR) + "/forests/";
  const auto files = loadForestFile(dir + "grove.json");
  ASSERT_TRUE(files.ok());
  // The game's asset system: species texts by the path the forest names, no file system behind it.
  std::map<std::string, std::string> assets;
  for (const SpeciesEntry& e : files.value().species) {
    if (!e.path.empty()) assets[e.path] = fileText(dir + e.path);
  }
  ASSERT_FALSE(assets.empty());
  std::vector<std::string> asked;
  const SpeciesResolver resolve = [&](const std::string& path) -> Expected<ResolvedSpecies> {
    asked.push_back(path);
    const auto it = assets.find(path);
    if (it == assets.end()) return Expected<ResolvedSpecies>::failure({LoadError{path, "", "not in the asset pack"}});
    return ResolvedSpecies{path, it->second};
  };
  const auto memory = parseForest(fileText(dir + "grove.json"), "grove.json", resolve);
  ASSERT_TRUE(memory.ok()) << formatErrors(memory.errors());
  EXPECT_EQ(memory.value(), files.value());
  EXPECT_EQ(asked.size(), assets.size());

  // A species the game does not have: the error names the entry's path and the resolver's reason.
  assets.erase(assets.begin());
  const auto missing = parseForest(fileText(dir + "grove.json"), "grove.json", resolve);
  ASSERT_FALSE(missing.ok());
  const std::string text = formatErrors(missing.errors());
  EXPECT_NE(text.find("/path"), std::string::npos) << text;
  EXPECT_NE(text.find("not in the asset pack"), std::string::npos) << text;
}

TEST(RuntimeApi, VersionOfTheLibraryIsTheHeadersOne) {
  const Version v = seedwood::version();
  EXPECT_EQ(v, (Version{SEEDWOOD_VERSION_MAJOR, SEEDWOOD_VERSION_MINOR, SEEDWOOD_VERSION_PATCH}));
  EXPECT_EQ(std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch),
            SEEDWOOD_VERSION_STRING);
}

}  // namespace
}  // namespace seedwood::core
