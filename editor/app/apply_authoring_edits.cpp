#include "app/apply_authoring_edits.h"

#include <algorithm>
#include <filesystem>

#include "io/species_io.h"
#include "math/rng.h"

namespace seedwood::editor {
namespace {

/// An id not yet used by a species of `f`: `base`, else `base-2`, `base-3`, ...
std::string uniqueId(const core::ForestDesc& f, const std::string& base) {
  const auto used = [&](const std::string& id) {
    return std::any_of(f.species.begin(), f.species.end(), [&](const core::SpeciesEntry& s) { return s.id == id; });
  };
  if (!used(base)) return base;
  for (size_t n = 2;; ++n) {
    const std::string id = base + "-" + std::to_string(n);
    if (!used(id)) return id;
  }
}

void addSpecies(App& app, core::SpeciesEntry entry) {
  core::ForestDesc& f = app.document.forest;
  entry.id = uniqueId(f, entry.id.empty() ? std::string("species") : entry.id);
  entry.path.clear();  // embedded until saved to a file of its own
  f.species.push_back(std::move(entry));
  const auto i = static_cast<uint32_t>(f.species.size() - 1);
  app.selection = {Selection::Kind::Species, i, i};
}

bool removeSpecies(App& app, uint32_t index) {
  core::ForestDesc& f = app.document.forest;
  if (index >= f.species.size()) return false;
  const std::string why = speciesInUse(f, index);
  if (!why.empty()) {
    app.messages.status = "Cannot delete species '" + f.species[index].id + "': " + why;
    return false;
  }
  if (app.view.grab.active) endGrab(app);
  f.species.erase(f.species.begin() + index);
  for (core::TreeInstance& t : f.trees) {
    if (t.species > index) --t.species;
  }
  app.selection = {Selection::Kind::None, 0, index > 0 ? index - 1 : 0};
  app.messages.status = "Deleted the species";
  return true;
}

uint32_t freshSeed(const core::ForestDesc& f) {
  uint32_t seed = 1;
  for (const core::TreeInstance& t : f.trees) seed = std::max(seed, t.seed + 1);
  return seed;
}

void placeTree(App& app, uint32_t species, uint32_t seed, glm::vec2 at) {
  core::ForestDesc& f = app.document.forest;
  core::TreeInstance t;
  t.species = species;
  t.seed = seed;
  t.transform.position = {at.x, at.y, 0.0f};
  t.transform.yaw = static_cast<float>(core::mix64(seed) % 360u);
  f.trees.push_back(t);
  app.selection = {Selection::Kind::Tree, static_cast<uint32_t>(f.trees.size() - 1), species};
}

/// Applies one edit; returns whether the document changed.
bool apply(App& app, const AuthoringEdit& e) {
  core::ForestDesc& f = app.document.forest;
  switch (e.kind) {
    case AuthoringEdit::Kind::NewSpecies: {
      core::SpeciesEntry entry;
      entry.id = "species";
      addSpecies(app, entry);
      app.messages.status = "New species from the defaults";
      return true;
    }
    case AuthoringEdit::Kind::SpeciesFromFile: {
      core::Expected<core::SpeciesParams> s = core::loadSpeciesFile(e.path);
      if (!s) {
        app.messages.modalTitle = "Could not load " + e.path;
        app.messages.modalText = core::formatErrors(s.errors());
        return false;
      }
      core::SpeciesEntry entry;
      std::string id = std::filesystem::path(e.path).stem().string();
      entry.id = id.empty() ? std::string("species") : id;
      entry.params = std::move(s).value();
      addSpecies(app, std::move(entry));
      app.messages.status = "New species from " + e.path;
      return true;
    }
    case AuthoringEdit::Kind::RemoveSpecies: return removeSpecies(app, e.index);
    case AuthoringEdit::Kind::UseSeed: {
      if (e.index >= f.species.size()) return false;
      if (app.selection.kind == Selection::Kind::Tree && app.selection.index < f.trees.size() &&
          f.trees[app.selection.index].species == e.index) {
        core::TreeInstance& t = f.trees[app.selection.index];
        if (t.seed == e.seed) return false;
        t.seed = e.seed;
      } else {
        const glm::vec2 at{app.view.camera.target.x, app.view.camera.target.y};
        placeTree(app, e.index, e.seed, at);
      }
      app.messages.status = "Seed " + std::to_string(e.seed);
      return true;
    }
    case AuthoringEdit::Kind::PlaceTree:
      if (e.index >= f.species.size()) return false;
      placeTree(app, e.index, e.seed != 0 ? e.seed : freshSeed(f), e.at);
      return true;
    case AuthoringEdit::Kind::DeleteTrees: {
      std::vector<uint32_t> doomed = e.trees;
      std::sort(doomed.begin(), doomed.end());
      doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
      bool changed = false;
      if (app.view.grab.active) endGrab(app);
      for (auto it = doomed.rbegin(); it != doomed.rend(); ++it) {
        if (*it >= f.trees.size()) continue;
        f.trees.erase(f.trees.begin() + *it);
        changed = true;
      }
      app.selection = {Selection::Kind::None, 0, app.selection.species};
      app.view.map.trees.clear();
      return changed;
    }
    case AuthoringEdit::Kind::SetSpecies: {
      if (e.index >= f.species.size()) return false;
      bool changed = false;
      for (const uint32_t i : e.trees) {
        if (i < f.trees.size() && f.trees[i].species != e.index) {
          f.trees[i].species = e.index;
          changed = true;
        }
      }
      return changed;
    }
    case AuthoringEdit::Kind::Scatter: {
      const ScatterResult r = scatterTrees(f, e.scatter);
      f.trees.insert(f.trees.end(), r.trees.begin(), r.trees.end());
      app.messages.status = "Scattered " + std::to_string(r.trees.size()) + " trees";
      if (r.trees.size() < e.scatter.count) app.messages.status += " (the region is full at this spacing)";
      return !r.trees.empty();
    }
  }
  return false;
}

}  // namespace

std::string speciesInUse(const core::ForestDesc& forest, uint32_t index) {
  std::vector<size_t> users;
  for (size_t i = 0; i < forest.trees.size(); ++i) {
    if (forest.trees[i].species == index) users.push_back(i);
  }
  if (users.empty()) return "";
  std::string out = std::to_string(users.size()) + (users.size() == 1 ? " tree uses it:" : " trees use it:");
  for (size_t k = 0; k < users.size() && k < 6; ++k) out += (k == 0 ? " #" : ", #") + std::to_string(users[k]);
  if (users.size() > 6) out += ", ...";
  return out + "; delete them or change their species first";
}

void applyAuthoringEdits(App& app) {
  std::vector<AuthoringEdit> queued;
  queued.swap(app.view.authoring.edits);
  for (const AuthoringEdit& e : queued) {
    if (apply(app, e)) app.pendingCommit = true;
  }
}

}  // namespace seedwood::editor
