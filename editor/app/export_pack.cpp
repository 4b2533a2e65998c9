#include "app/export_pack.h"

#include <filesystem>

#include "app/app.h"
#include "io/seed_pack.h"
#include "platform/atomic_file.h"

namespace seedwood::editor {

std::string seedPackPathFor(const std::string& documentPath) {
  if (documentPath.empty()) return "forest.swpack";
  std::filesystem::path p(documentPath);
  p.replace_extension(".swpack");
  return p.string();
}

ExportResult exportSeedPack(const Document& doc) {
  ExportResult r;
  try {
    r.path = seedPackPathFor(doc.path);
    const std::vector<std::byte> pack = core::writePack(doc.forest);
    std::string error;
    if (!saveTextFileAtomic(r.path, std::string_view(reinterpret_cast<const char*>(pack.data()), pack.size()), &error)) {
      r.message = "Export failed: " + r.path + ": " + error;
      return r;
    }
    r.ok = true;
    r.message = "Exported " + r.path + ": " + std::to_string(pack.size()) + " bytes (" + std::to_string(doc.forest.trees.size()) +
                " trees, " + std::to_string(doc.forest.species.size()) + " species)";
  } catch (const std::exception& e) {
    r.message = std::string("Export failed: ") + e.what();
  }
  return r;
}

void exportSeedPackFromMenu(App& app) {
  const ExportResult r = exportSeedPack(app.document);
  app.messages.status = r.message;
  if (!r.ok) {
    app.messages.modalTitle = "Export failed";
    app.messages.modalText = r.message;
  }
}

}  // namespace seedwood::editor
