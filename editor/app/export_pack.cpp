#include "app/export_pack.h"

#include <filesystem>

#include "app/app.h"
#include "app/file_browser.h"
#include "io/seed_pack.h"
#include "platform/atomic_file.h"

namespace seedwood::editor {

std::string seedPackPathFor(const std::string& documentPath) {
  if (documentPath.empty()) return "forest.swpack";
  std::filesystem::path p(documentPath);
  p.replace_extension(".swpack");
  return p.string();
}

ExportResult exportSeedPack(const core::ForestDesc& forest, const std::string& path, const ExportJob::Progress& progress) {
  ExportResult r;
  r.path = path;
  try {
    if (progress && !progress(0.0f)) {
      r.cancelled = true;
      r.message = "Export cancelled";
      return r;
    }
    const std::vector<std::byte> pack = core::writePack(forest);
    if (progress && !progress(0.9f)) {  // the bytes are made; nothing is written yet
      r.cancelled = true;
      r.message = "Export cancelled";
      return r;
    }
    std::string error;
    if (!saveTextFileAtomic(r.path, std::string_view(reinterpret_cast<const char*>(pack.data()), pack.size()), &error)) {
      r.message = "Export failed: " + r.path + ": " + error;
      return r;
    }
    if (progress) (void)progress(1.0f);
    r.ok = true;
    r.message = "Exported " + r.path + ": " + std::to_string(pack.size()) + " bytes (" + std::to_string(forest.trees.size()) +
                " trees, " + std::to_string(forest.species.size()) + " species)";
  } catch (const std::exception& e) {
    r.message = std::string("Export failed: ") + e.what();
  }
  return r;
}

ExportResult exportSeedPack(const Document& doc) { return exportSeedPack(doc.forest, seedPackPathFor(doc.path)); }

void exportSeedPackFromMenu(App& app) {
  openFileBrowser(app, FileBrowserPurpose::ExportPack, seedPackPathFor(app.document.path));
}

void startSeedPackExport(App& app, const std::string& path) {
  // The worker exports a copy of the forest, so editing goes on while it runs.
  (void)startExport(app, std::make_unique<ExportJob>("seed pack", path, [forest = app.document.forest, path](const ExportJob::Progress& p) {
    return exportSeedPack(forest, path, p);
  }));
}

}  // namespace seedwood::editor
