#pragma once
/// The document: the forest being edited (what is saved and undone) and the file it belongs to.
#include <string>

#include "forest/forest_desc.h"
#include "io/load_result.h"
#include "io/load_scene.h"

namespace seedwood::editor {

/// What the user edits. `forest` is the only part undo snapshots; `saved` tells whether it is dirty.
struct Document {
  core::ForestDesc forest;                          ///< the edited forest (species, trees, winds, camera)
  std::string path;                                 ///< file it was opened from or saved to; "" = untitled
  core::DocumentKind kind = core::DocumentKind::Forest;  ///< a species file saves as a species file
  core::ForestDesc saved;                           ///< `forest` as last opened or saved
};

/// Whether `doc` has changes not yet saved.
[[nodiscard]] inline bool isDirty(const Document& doc) { return !(doc.forest == doc.saved); }

/// A new untitled forest: one embedded default species, one tree, one wind. Pure.
[[nodiscard]] Document newDocument();

/// Loads a species or forest file (core::loadSceneFile). Errors name file, JSON pointer and reason.
[[nodiscard]] core::Expected<Document> openDocument(const std::string& path);

/// Saves `doc` to `path` atomically, then marks it saved there. A forest writes every edited species that
/// came from its own file (writeSpecies) before the forest file (writeForest writes them as {id, path});
/// species paths are rebased when `path` is in another directory. A species document writes its species.
/// Returns false with `*error` set, leaving files and `doc` as they were where nothing was written.
[[nodiscard]] bool saveDocument(Document& doc, const std::string& path, std::string* error);

}  // namespace seedwood::editor
