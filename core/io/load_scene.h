#pragma once
/// Loads what a user points a command at: a forest file as is, a seed pack (core/io/seed_pack.h,
/// told by its magic bytes) as the forest it holds, or a species file as a one-tree forest (seed
/// given, camera framing the tree). JSON files are told apart by their "format" field.
#include <cstdint>
#include <string>

#include "forest/forest_desc.h"
#include "io/forest_io.h"
#include "io/load_result.h"

namespace seedwood::core {

/// What kind of Seedwood document a file holds.
enum class DocumentKind { Species, Forest, Pack };

/// A loaded scene: the forest, and whether it came from a species file.
struct Scene {
  ForestDesc forest;
  DocumentKind kind = DocumentKind::Forest;
};

/// Loads a species file, a forest file (read and parsed once) or a seed pack (told by its magic). A species becomes a forest of one tree
/// with `seed`, framed; a forest's species paths follow `rules` (fileSpeciesResolver). A pack is refused over
/// kMaxForestBytes as a forest file is (what the tools load may be built at full detail; loadPack reads any pack).
/// Never throws.
[[nodiscard]] Expected<Scene> loadSceneFile(const std::string& path, uint32_t seed = 1, const SpeciesPathRules& rules = {});
/// Same in repair mode (the editor opening a broken file): species values out of range (validateSpecies)
/// are kept in the scene and listed in `speciesProblems` instead of failing; anything else still fails.
[[nodiscard]] Expected<Scene> loadSceneFile(const std::string& path, uint32_t seed, const SpeciesPathRules& rules,
                                            std::vector<LoadError>* speciesProblems);

/// The one-tree forest showing `species` with `seed`, the camera framing the tree. Pure.
[[nodiscard]] ForestDesc singleTreeForest(const SpeciesEntry& species, uint32_t seed);

}  // namespace seedwood::core
