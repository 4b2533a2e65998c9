#pragma once
/// File > Export Seed Pack: the document's forest as a seed pack (core/io/seed_pack.h) next to the
/// document file, for a game to load.
#include <string>

#include "app/document.h"

namespace seedwood::editor {

/// What an export did: the file written (or attempted) and a status line naming its size.
struct ExportResult {
  bool ok = false;
  std::string path;
  std::string message;
};

/// The pack's path for a document saved at `documentPath`: the same name with `.swpack`
/// ("forest.swpack" in the current directory for an untitled document). Pure.
[[nodiscard]] std::string seedPackPathFor(const std::string& documentPath);

/// Writes `doc.forest` as a seed pack at seedPackPathFor(doc.path), atomically. Never throws.
[[nodiscard]] ExportResult exportSeedPack(const Document& doc);

struct App;
/// The menu command: exports app's document, puts the result (with the size) in the status line,
/// and opens the message modal if it failed.
void exportSeedPackFromMenu(App& app);

}  // namespace seedwood::editor
