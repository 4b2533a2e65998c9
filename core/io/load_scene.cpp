#include "io/load_scene.h"

#include <algorithm>
#include <filesystem>

#include "io/forest_io.h"
#include "io/json_reader.h"
#include "io/read_text_file.h"
#include "io/seed_pack.h"
#include "io/species_io.h"
#include "skeleton/generate_skeleton.h"
#include "view/frame_tree.h"

namespace seedwood::core {
namespace {

std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace

ForestDesc singleTreeForest(const SpeciesEntry& species, uint32_t seed) {
  ForestDesc f;
  f.name = species.params.name;
  f.species.push_back(species);
  TreeInstance t;
  t.seed = seed;
  f.trees.push_back(t);

  Camera angles;
  angles.pitch = 8.0f;
  angles.yaw = 25.0f;
  f.camera = frameTree(generateSkeleton(species.params, seed), angles);
  return f;
}

Expected<Scene> loadSceneFile(const std::string& path, uint32_t seed, const SpeciesPathRules& rules) {
  return loadSceneFile(path, seed, rules, nullptr);
}

Expected<Scene> loadSceneFile(const std::string& path, uint32_t seed, const SpeciesPathRules& rules,
                              std::vector<LoadError>* speciesProblems) {
  // Read and parse once (a forest's limits, the larger), then read the document its label names.
  Expected<std::string> text = readTextFile(path, kMaxForestFileBytes);
  if (!text) return Expected<Scene>::failure(text.errors());
  if (const std::string& t = text.value(); isSeedPack(std::span(reinterpret_cast<const std::byte*>(t.data()), t.size()))) {
    Expected<ForestDesc> pack = loadPack(std::span(reinterpret_cast<const std::byte*>(t.data()), t.size()), path);
    if (!pack) return Expected<Scene>::failure(pack.errors());
    // The tools may build every tree at full detail (render without a budget, simulate, export, the editor with LOD
    // off): a pack is held to the limit of forest files there. A game's runtime reads any pack (loadPack).
    if (const std::string over = forestBytesProblem(estimateOpenedForestBytes(pack.value())); !over.empty()) {
      return Expected<Scene>::failure({LoadError{path, "/trees", over + "; the editor and the command-line tools may "
                                                 "build every tree at full detail (a game's runtime bounded by the view, "
                                                 "ForestSettings::memory, reads any pack with loadPack)"}});
    }
    return Scene{std::move(pack).value(), DocumentKind::Pack};
  }
  Expected<Json> doc = parseJsonText(text.value(), path, JsonLimits{.maxValues = kMaxForestJsonValues});
  if (!doc) return Expected<Scene>::failure(doc.errors());
  const Json& top = doc.value();
  try {
    const Json* format = JsonReader::find(top, "format");
    if (format && format->is_string() && format->get_ref<const std::string&>() == kSpeciesFormat) {
      if (text.value().size() > kMaxSpeciesFileBytes) {
        return Expected<Scene>::failure({LoadError{path, "", "species file is " + std::to_string(text.value().size()) +
                                                                 " bytes, more than the " + std::to_string(kMaxSpeciesFileBytes) + " allowed"}});
      }
      JsonReader reader(path);
      reader.keepSpeciesProblems(speciesProblems);
      SpeciesParams params;
      if (!readSpeciesJson(reader, top, "", true, params)) {
        Expected<Scene> out = Expected<Scene>::failure(reader.errors());
        out.warnings = reader.takeWarnings();
        return out;
      }
      SpeciesEntry entry{stem(path), path, std::move(params)};
      Expected<Scene> out(Scene{singleTreeForest(entry, seed), DocumentKind::Species});
      out.warnings = reader.takeWarnings();
      return out;
    }
    // Anything else is read as a forest, whose loader reports a wrong or missing format precisely.
    const std::string baseDir = std::filesystem::path(path).parent_path().string();
    Expected<ForestDesc> forest = readForestJson(top, path, fileSpeciesResolver(baseDir, rules), speciesProblems);
    if (!forest) {
      Expected<Scene> out = Expected<Scene>::failure(forest.errors());
      out.warnings = forest.warnings;
      return out;
    }
    Expected<Scene> out(Scene{std::move(forest).value(), DocumentKind::Forest});
    out.warnings = forest.warnings;
    return out;
  } catch (const std::exception& e) {  // allocation failures only
    return Expected<Scene>::failure({LoadError{path, "", std::string("cannot read: ") + e.what()}});
  }
}

}  // namespace seedwood::core
