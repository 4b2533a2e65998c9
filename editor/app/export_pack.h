#pragma once
/// File > Export Seed Pack...: the document's forest as a seed pack (core/io/seed_pack.h), by default next
/// to the document file, for a game to load. The destination is chosen in the file browser and the pack
/// is written off the UI thread (app/export_job.h).
#include <string>

#include "app/document.h"
#include "app/export_job.h"

namespace seedwood::editor {

/// The pack's path for a document saved at `documentPath`: the same name with `.swpack`
/// ("forest.swpack" in the current directory for an untitled document). Pure.
[[nodiscard]] std::string seedPackPathFor(const std::string& documentPath);

/// Writes `forest` as a seed pack at `path`, atomically; stops without writing when `progress` says the
/// export was cancelled. Never throws.
[[nodiscard]] ExportResult exportSeedPack(const core::ForestDesc& forest, const std::string& path,
                                          const ExportJob::Progress& progress = {});
/// exportSeedPack(doc.forest, seedPackPathFor(doc.path)).
[[nodiscard]] ExportResult exportSeedPack(const Document& doc);

struct App;
/// The menu command: opens the file browser on seedPackPathFor(the document's path).
void exportSeedPackFromMenu(App& app);
/// Exports a copy of app's forest to `path` on a worker (app.exporting); the result goes to the status
/// line, a failure to the message modal.
void startSeedPackExport(App& app, const std::string& path);

}  // namespace seedwood::editor
