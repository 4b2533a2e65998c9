// A game runtime's first program against the installed SDK: it includes only the facade, checks that
// the library it links is the version its headers (and the CMake package) name, grows a species and
// prints its skeleton hash (the test compares it with the golden hash: an installed build generates the
// very same trees), then ships a small forest of it as a seed pack, loads it from memory and runs it through the
// game-facing calls.
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <vector>

#include <seedwood/seedwood.h>

namespace sw = seedwood::core;

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  // argv[2]: the version the CMake package was found with (its seedwoodConfigVersion.cmake).
  const seedwood::Version v = seedwood::version();
  char linked[32];
  std::snprintf(linked, sizeof linked, "%d.%d.%d", v.major, v.minor, v.patch);
  if (std::strcmp(linked, SEEDWOOD_VERSION_STRING) != 0 || std::strcmp(linked, argv[2]) != 0) {
    std::fprintf(stderr, "version mismatch: library %s, headers %s, package %s\n", linked, SEEDWOOD_VERSION_STRING, argv[2]);
    return 3;
  }
  const auto species = sw::loadSpeciesFile(argv[1]);
  if (!species) {
    std::fputs(sw::formatErrors(species.errors()).c_str(), stderr);
    return 1;
  }
  const sw::Skeleton s = sw::generateSkeleton(species.value(), 1);

  // Four trees, the game's own matrices, a budget and two threads: every call a frame loop makes.
  sw::ForestDesc desc;
  desc.species.push_back(sw::SpeciesEntry{"tree", "", species.value()});
  for (uint32_t i = 0; i < 4; ++i) desc.trees.push_back(sw::TreeInstance{0, 1 + i, sw::Transform{{6.0f * i, 0, 0}, 0, 1}});
  // Shipped as a seed pack and loaded back from memory: the very same forest.
  const std::vector<std::byte> pack = sw::writePack(desc);
  const auto loaded = sw::loadPack(pack, "consumer.swpack");
  if (!loaded || !(loaded.value() == desc)) {
    std::fprintf(stderr, "the pack (%zu bytes) did not load back as the forest written\n", pack.size());
    return 5;
  }
  sw::Forest forest(loaded.value());
  sw::ThreadPool pool(2);
  forest.setJobSystem(&pool);
  sw::Camera camera;
  camera.target = {9, 0, 4};
  camera.distance = 30;
  sw::LodBudget budget;
  budget.targetTriangles = 20000;
  sw::Mesh mesh;
  for (int k = 0; k < 5; ++k) {
    const sw::LodView view = sw::makeLodView(sw::cameraView(camera), sw::cameraProjection(camera, 16.0f / 9.0f), 720);
    forest.update(k / 30.0, 1 / 30.0, view);
    mesh.clear();
    forest.appendMesh(view, &budget, mesh);
  }
  if (mesh.triangleCount() == 0 || forest.drawnTrees().empty()) return 4;
  std::printf("%016" PRIx64 "\n", sw::hashSkeleton(s));
  return 0;
}
