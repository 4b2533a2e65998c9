#pragma once
/// The document: the forest being edited (what is saved and undone) and the file it belongs to.
#include <optional>
#include <string>
#include <vector>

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
  /// Opened for repair: the species values that were out of range in the file (kept in `forest`, marked
  /// red in the Species panel; the trees show the defaults until they are fixed). Empty for sound files.
  std::vector<core::LoadError> repairs;
};

/// Whether `doc` has changes not yet saved.
[[nodiscard]] inline bool isDirty(const Document& doc) { return !(doc.forest == doc.saved); }

/// An edited species whose file other forest files use too (the presets share `species/oak.json`).
struct SharedSpeciesFile {
  size_t species = 0;              ///< index in the document
  std::string file;                ///< the species file, as the document resolves it
  std::vector<std::string> users;  ///< the other forest files naming it
};

/// What saving `doc` to a path would do that the user must decide first.
struct SavePlan {
  /// A species save keeps only the species: the parts of the document it would drop ("2 trees", "1 wind",
  /// "the global wind", ...). Empty for forest saves and for species documents that only edited the species.
  std::vector<std::string> dropped;
  std::vector<SharedSpeciesFile> shared;  ///< forest saves: edited species files other forests also use
};

/// How a forest save treats an edited species whose file other forests use.
enum class SharedSpeciesPolicy : uint8_t {
  Overwrite,  ///< write the shared file (every forest using it changes)
  Copy,       ///< write a copy next to the forest ("<forest>-<species>.json") and point the forest at it
};

/// How saveDocument writes.
struct SaveOptions {
  std::optional<core::DocumentKind> kind;  ///< what to write (default: the document's kind); a species
                                           ///< document saved as a Forest becomes a forest document
  bool dropExtras = false;                 ///< a species save may drop SavePlan::dropped (else it refuses)
  SharedSpeciesPolicy shared = SharedSpeciesPolicy::Overwrite;
};

/// A new untitled forest: one embedded default species, one tree, one wind. Pure.
[[nodiscard]] Document newDocument();

/// Loads a species or forest file (core::loadSceneFile). Errors name file, JSON pointer and reason. A file
/// whose only faults are species values out of range opens for repair: the values are kept and listed in
/// Document::repairs (docs/user-guide.md, "Opening a broken file"). Anything else wrong still fails.
[[nodiscard]] core::Expected<Document> openDocument(const std::string& path);

/// The species problems of `forest` as one message per line ("species 'oak': /levels/0/children must be
/// in [0, 12], got 80"), empty when every species is valid: what refuses a save. Pure.
[[nodiscard]] std::string speciesProblemsText(const core::ForestDesc& forest);

/// What a species save of `doc` would lose: everything but the first species' parameters that differs from
/// the document as opened (trees added, moved or re-seeded, winds, other species, global wind). Pure.
[[nodiscard]] std::vector<std::string> speciesSaveDrops(const Document& doc);

/// The decisions saving `doc` to `path` as `kind` needs (reads the forest files near each edited species
/// file to find the other users of shared species files).
[[nodiscard]] SavePlan planSave(const Document& doc, const std::string& path, core::DocumentKind kind);

/// Forest files other than `exclude` (paths) in and around the species file's folder (its folder, the
/// parent and the parent's subfolders, as in presets/{forests,species}) whose species list names `speciesFile`.
[[nodiscard]] std::vector<std::string> forestsUsingSpecies(const std::string& speciesFile,
                                                           const std::vector<std::string>& exclude);

/// Saves `doc` to `path` atomically, then marks it saved there. A forest writes every edited species that
/// came from its own file (writeSpecies) before the forest file (writeForest writes them as {id, path}),
/// or a copy of it next to the forest (SharedSpeciesPolicy::Copy for SavePlan::shared); species paths are
/// rebased when `path` is in another directory. A species document writes its species, and refuses when
/// that would drop trees or winds unless `options.dropExtras`; saved as a Forest it becomes a forest
/// document whose species entry points at the species file. Returns false with `*error` set, leaving
/// files and `doc` as they were where nothing was written.
[[nodiscard]] bool saveDocument(Document& doc, const std::string& path, const SaveOptions& options,
                                std::string* error);
/// saveDocument with the default options.
[[nodiscard]] inline bool saveDocument(Document& doc, const std::string& path, std::string* error) {
  return saveDocument(doc, path, SaveOptions{}, error);
}

}  // namespace seedwood::editor
