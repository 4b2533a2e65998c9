#include "app/document.h"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/forest_io.h"
#include "io/read_text_file.h"
#include "io/seed_pack.h"
#include "io/species_io.h"
#include "platform/atomic_file.h"
#include "species/validate_species.h"

namespace seedwood::editor {
namespace {

namespace fs = std::filesystem;

fs::path directoryOf(const std::string& file) {
  const fs::path dir = fs::path(file).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

/// A path to compare files by: absolute, normalised, symlinks resolved where the file exists.
fs::path identity(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

std::string plural(size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// The directory species paths of `doc` are relative to: a forest's own folder; a species document's
/// entry holds the path it was opened with (relative to the working directory).
fs::path speciesBase(const Document& doc, const std::string& target) {
  if (doc.kind == core::DocumentKind::Species) return fs::path(".");
  return directoryOf(doc.path.empty() ? target : doc.path);
}

bool speciesEdited(const Document& doc, size_t i, const fs::path& file) {
  const core::SpeciesEntry& s = doc.forest.species[i];
  std::error_code ec;
  return i >= doc.saved.species.size() || !(doc.saved.species[i].params == s.params) || !fs::exists(file, ec);
}

/// "<forest stem>-<species stem>.json" next to the forest file `forestPath`.
fs::path copyNextTo(const std::string& forestPath, const fs::path& speciesFile) {
  std::string stem = fs::path(forestPath).stem().string();
  if (const size_t dot = stem.find('.'); dot != std::string::npos) stem.resize(dot);  // "grove.forest" -> "grove"
  return directoryOf(forestPath) / (stem + "-" + speciesFile.stem().string() + ".json");
}

}  // namespace

Document newDocument() {
  Document doc;
  core::ForestDesc& f = doc.forest;
  f.name = "untitled";
  f.species.push_back(core::SpeciesEntry{"tree", "", core::SpeciesParams{}});
  f.trees.push_back(core::TreeInstance{0, 1, core::Transform{}});
  core::WindPrimitive wind;
  wind.name = "breeze";
  wind.trajectory.keys = {{0.0f, {-20.0f, 0.0f}}, {10.0f, {20.0f, 0.0f}}};
  f.winds.push_back(wind);
  f.camera.target = {0.0f, 0.0f, 4.0f};
  f.camera.distance = 22.0f;
  doc.saved = f;
  return doc;
}

core::Expected<Document> openDocument(const std::string& path) {
  core::Expected<core::Scene> scene = core::loadSceneFile(path);
  std::vector<core::LoadError> repairs;
  if (!scene) {
    // Only species values out of range? Then open it to be repaired; else the errors of the strict load.
    core::Expected<core::Scene> lenient = core::loadSceneFile(path, 1, {}, &repairs);
    if (!lenient || repairs.empty()) return core::Expected<Document>::failure(scene.errors());
    scene = std::move(lenient);
  }
  Document doc;
  doc.repairs = std::move(repairs);
  if (!doc.repairs.empty() && scene.value().kind == core::DocumentKind::Species) {
    // Framed on the tree it shows (the defaults), not on the broken values.
    core::SpeciesEntry shown = scene.value().forest.species[0];
    shown.params = core::SpeciesParams{};
    scene.value().forest.camera = core::singleTreeForest(shown, 1).camera;
  }
  doc.kind = scene.value().kind;
  doc.forest = std::move(scene).value().forest;
  doc.path = path;
  doc.saved = doc.forest;
  return doc;
}

std::string speciesProblemsText(const core::ForestDesc& forest) {
  std::string out;
  for (const core::SpeciesEntry& s : forest.species) {
    for (const core::Problem& p : core::validateSpecies(s.params)) {
      out += "species '" + s.id + "': " + p.pointer + " " + p.message + "\n";
    }
  }
  return out;
}

std::vector<std::string> speciesSaveDrops(const Document& doc) {
  const core::ForestDesc& f = doc.forest;
  const core::ForestDesc& s = doc.saved;
  std::vector<std::string> out;
  if (f.trees.size() != s.trees.size()) {
    out.push_back(plural(f.trees.size(), "tree", "trees"));
  } else if (!(f.trees == s.trees)) {
    out.push_back("the trees' seeds and placement");
  }
  if (!(f.winds == s.winds)) out.push_back(plural(f.winds.size(), "wind", "winds"));
  if (f.species.size() > 1) out.push_back(plural(f.species.size() - 1, "other species", "other species"));
  if (!(f.globalWind == s.globalWind)) out.push_back("the global wind");
  if (f.animationMode != s.animationMode) out.push_back("the animation model");
  if (f.name != s.name) out.push_back("the forest name");
  if (!(f.camera == s.camera)) out.push_back("the stored camera");
  return out;
}

std::vector<std::string> forestsUsingSpecies(const std::string& speciesFile, const std::vector<std::string>& exclude) {
  const fs::path target = identity(speciesFile);
  const std::string name = target.filename().string();
  std::vector<fs::path> skip;
  for (const std::string& e : exclude) {
    if (!e.empty()) skip.push_back(identity(e));
  }
  std::vector<fs::path> dirs = {target.parent_path(), target.parent_path().parent_path()};
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dirs[1], ec)) {
    if (entry.is_directory(ec) && entry.path() != dirs[0]) dirs.push_back(entry.path());
  }
  std::vector<std::string> users;
  size_t examined = 0;
  for (const fs::path& dir : dirs) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() != ".json" || !entry.is_regular_file(ec) || ++examined > 2000) continue;
      const fs::path file = identity(entry.path());
      if (file == target || std::find(skip.begin(), skip.end(), file) != skip.end()) continue;
      core::Expected<std::string> text = core::readTextFile(file.string(), core::kMaxForestFileBytes);
      if (!text || text.value().find(name) == std::string::npos) continue;  // cheap test before parsing
      const nlohmann::json j = nlohmann::json::parse(text.value(), nullptr, /*allow_exceptions=*/false);
      if (!j.is_object() || j.value("format", std::string()) != core::kForestFormat) continue;
      const auto species = j.find("species");
      if (species == j.end() || !species->is_array()) continue;
      for (const nlohmann::json& s : *species) {
        if (!s.is_object() || !s.contains("path") || !s["path"].is_string()) continue;
        if (identity(file.parent_path() / s["path"].get<std::string>()) == target) {
          users.push_back(entry.path().lexically_normal().string());
          break;
        }
      }
    }
  }
  std::sort(users.begin(), users.end());
  users.erase(std::unique(users.begin(), users.end()), users.end());
  return users;
}

SavePlan planSave(const Document& doc, const std::string& path, core::DocumentKind kind) {
  SavePlan plan;
  if (kind == core::DocumentKind::Species) {
    plan.dropped = speciesSaveDrops(doc);
    return plan;
  }
  const fs::path base = speciesBase(doc, path);
  for (size_t i = 0; i < doc.forest.species.size(); ++i) {
    const core::SpeciesEntry& s = doc.forest.species[i];
    if (s.path.empty()) continue;
    const fs::path file = (base / s.path).lexically_normal();
    if (!speciesEdited(doc, i, file)) continue;
    std::vector<std::string> users = forestsUsingSpecies(file.string(), {doc.path, path});
    if (!users.empty()) plan.shared.push_back({i, file.string(), std::move(users)});
  }
  return plan;
}

bool saveDocument(Document& doc, const std::string& path, const SaveOptions& options, std::string* error) {
  if (path.empty()) {
    if (error) *error = "no file name";
    return false;
  }
  // A file the loader would refuse is never written: species values out of range are fixed first
  // (docs/user-guide.md, "Opening a broken file"); the autosave keeps such work meanwhile.
  if (const std::string problems = speciesProblemsText(doc.forest); !problems.empty()) {
    if (error) *error = "values out of range (marked red in the Species panel); fix them to save:\n" + problems;
    return false;
  }
  if (const std::vector<core::LoadError> problems = core::forestValueProblems(doc.forest); !problems.empty()) {
    std::string list;
    for (const core::LoadError& p : problems) list += p.pointer + ": " + p.message + "\n";
    if (error) *error = "values out of range (marked red in the Inspector); fix them to save:\n" + list;
    return false;
  }
  const core::DocumentKind kind = options.kind.value_or(doc.kind);
  if (kind == core::DocumentKind::Pack && path.ends_with(".swpack")) {  // a seed pack saves as a seed pack, whole
    const std::vector<std::byte> pack = core::writePack(doc.forest);
    if (!saveTextFileAtomic(path, std::string_view(reinterpret_cast<const char*>(pack.data()), pack.size()), error)) return false;
    doc.path = path;
    doc.saved = doc.forest;
    return true;
  }
  if (kind == core::DocumentKind::Species) {
    if (doc.forest.species.empty()) {
      if (error) *error = "the document has no species to save";
      return false;
    }
    const std::vector<std::string> dropped = speciesSaveDrops(doc);
    if (!dropped.empty() && !options.dropExtras) {
      std::string list;
      for (const std::string& d : dropped) list += (list.empty() ? "" : ", ") + d;
      if (error) *error = "a species file keeps only the species: saving it would drop " + list +
                          ". Save as a forest file to keep them.";
      return false;
    }
    if (!saveTextFileAtomic(path, core::writeSpecies(doc.forest.species[0].params), error)) return false;
    doc.forest.species[0].path = path;
    // What the file holds now is the document: a species document is the one tree of its species.
    if (!dropped.empty()) {
      doc.forest = core::singleTreeForest(doc.forest.species[0], doc.saved.trees.empty() ? 1 : doc.saved.trees[0].seed);
      doc.forest.camera = doc.saved.camera;
    }
    doc.kind = core::DocumentKind::Species;
    doc.path = path;
    doc.saved = doc.forest;
    return true;
  }

  if (const std::string over = core::forestBytesProblem(core::estimateOpenedForestBytes(doc.forest)); !over.empty()) {
    if (error) *error = over + " (opening the file would refuse it)";
    return false;
  }
  for (size_t i = 0; i < doc.forest.species.size(); ++i) {
    const std::string& id = doc.forest.species[i].id;
    bool duplicate = false;
    for (size_t j = 0; j < i; ++j) duplicate |= doc.forest.species[j].id == id;
    if (id.empty() || duplicate) {
      if (error) *error = "species " + std::to_string(i) + ": the id \"" + id + "\" is " +
                          (id.empty() ? "empty" : "used twice") + "; trees refer to species by id";
      return false;
    }
  }
  const SavePlan plan = options.shared == SharedSpeciesPolicy::Copy ? planSave(doc, path, kind) : SavePlan{};
  core::ForestDesc out = doc.forest;
  const fs::path base = speciesBase(doc, path), newDir = directoryOf(path);
  const fs::path forestFile = identity(path);
  // First every species file's destination, so nothing is written when one of them is the forest file itself.
  std::vector<fs::path> files(out.species.size());
  for (size_t i = 0; i < out.species.size(); ++i) {
    if (out.species[i].path.empty()) continue;
    files[i] = (base / out.species[i].path).lexically_normal();
    for (const SharedSpeciesFile& s : plan.shared) {
      if (s.species == i) files[i] = copyNextTo(path, files[i]);
    }
    if (identity(files[i]) == forestFile) {
      if (error) *error = path + " is the species file of '" + out.species[i].id + "': choose another name for the forest";
      return false;
    }
  }
  for (size_t i = 0; i < out.species.size(); ++i) {
    core::SpeciesEntry& s = out.species[i];
    if (s.path.empty()) continue;
    std::error_code ec;
    const bool copied = files[i] != (base / s.path).lexically_normal();
    const bool edited = copied || speciesEdited(doc, i, files[i]);
    if (edited && !saveTextFileAtomic(files[i].string(), core::writeSpecies(s.params), error)) return false;
    const std::string rebased = fs::absolute(files[i]).lexically_normal().lexically_relative(
                                    fs::absolute(newDir).lexically_normal()).generic_string();
    if (!rebased.empty()) s.path = rebased;
  }
  if (!saveTextFileAtomic(path, core::writeForest(out), error)) return false;
  doc.forest = out;
  doc.path = path;
  doc.kind = core::DocumentKind::Forest;
  doc.saved = out;
  return true;
}

}  // namespace seedwood::editor
