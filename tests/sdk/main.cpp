// Loads a species through the installed SDK and prints its skeleton hash for seed 1: the test
// compares it with the golden hash, so an installed build generates the very same trees.
#include <cinttypes>
#include <cstdio>

#include "io/species_io.h"
#include "skeleton/generate_skeleton.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto species = seedwood::core::loadSpeciesFile(argv[1]);
  if (!species) {
    std::fputs(seedwood::core::formatErrors(species.errors()).c_str(), stderr);
    return 1;
  }
  const seedwood::core::Skeleton s = seedwood::core::generateSkeleton(species.value(), 1);
  std::printf("%016" PRIx64 "\n", seedwood::core::hashSkeleton(s));
  return 0;
}
