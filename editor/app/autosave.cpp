#include "app/autosave.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <system_error>

#include "app/script/document_json.h"
#include "io/json_reader.h"
#include "io/read_text_file.h"
#include "io/forest_io.h"
#include "platform/atomic_file.h"

namespace seedwood::editor {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSuffix = ".recovery.json";

const char* kindName(core::DocumentKind k) {
  switch (k) {
    case core::DocumentKind::Species: return "species";
    case core::DocumentKind::Pack: return "pack";
    case core::DocumentKind::Forest: break;
  }
  return "forest";
}

core::DocumentKind kindFrom(const std::string& s) {
  if (s == "species") return core::DocumentKind::Species;
  if (s == "pack") return core::DocumentKind::Pack;
  return core::DocumentKind::Forest;
}

double secondsSinceEpoch() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string defaultRecoveryDirectory() {
  if (const char* d = std::getenv("SEEDWOOD_RECOVERY_DIR"); d != nullptr && *d != '\0') return d;
  if (const char* d = std::getenv("XDG_STATE_HOME"); d != nullptr && *d != '\0') {
    return (fs::path(d) / "seedwood" / "recovery").string();
  }
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') {
    return (fs::path(h) / ".local" / "state" / "seedwood" / "recovery").string();
  }
  std::error_code ec;
  return (fs::temp_directory_path(ec) / "seedwood-recovery").string();
}

std::string recoveryFileFor(const std::string& directory, const std::string& documentPath, int64_t ownerPid) {
  std::string name = "untitled";
  std::string key = "untitled";
  if (!documentPath.empty()) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(documentPath, ec);
    key = ec ? documentPath : absolute.lexically_normal().string();
    name = fs::path(documentPath).stem().string();
  }
  // FNV-1a, 64 bits: stable across runs (std::hash need not be).
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  const std::string owner = ownerPid != 0 ? "-p" + std::to_string(ownerPid) : std::string();
  return (fs::path(directory) / (name + "-" + hex + owner + kSuffix)).string();
}

bool writeRecovery(const std::string& file, const Document& doc, std::string* error, const ProcessIdentity& owner) {
  core::Json j;
  j["seedwoodRecovery"] = 1;
  j["owner"] = {{"pid", owner.pid}, {"start", owner.startTime}, {"host", owner.host}};
  j["path"] = doc.path;
  j["kind"] = kindName(doc.kind);
  j["savedAt"] = secondsSinceEpoch();
  core::Json paths = core::Json::array();
  for (const core::SpeciesEntry& s : doc.forest.species) paths.push_back(s.path);
  j["speciesPaths"] = paths;
  j["document"] = documentJson(doc.forest);
  std::error_code ec;
  fs::create_directories(fs::path(file).parent_path(), ec);
  if (ec) {
    if (error) *error = fs::path(file).parent_path().string() + ": " + ec.message();
    return false;
  }
  return saveTextFileAtomic(file, j.dump(1) + "\n", error);
}

core::Expected<Recovery> parseRecovery(std::string_view text, const std::string& file, bool readSavedState) {
  const auto fail = [&](const std::string& what) {
    return core::Expected<Recovery>::failure({core::LoadError{file, "", what}});
  };
  // The same limits as every loader (depth, keys, values: core/io/json_reader.h), then only typed reads:
  // a damaged recovery file is refused, never a crash at the next start.
  core::Expected<core::Json> parsed = core::parseJsonText(text, file);
  if (!parsed) return fail("not a Seedwood recovery file (" + parsed.errors()[0].message + ")");
  const core::Json& j = parsed.value();
  const auto number = [&](const char* key) -> const core::Json* {
    const core::Json* v = core::JsonReader::find(j, key);
    return v != nullptr && v->is_number() ? v : nullptr;
  };
  const auto string = [&](const char* key, std::string fallback) {
    const core::Json* v = core::JsonReader::find(j, key);
    return v != nullptr && v->is_string() ? v->get<std::string>() : fallback;
  };
  const core::Json* version = number("seedwoodRecovery");
  const core::Json* document = j.is_object() ? core::JsonReader::find(j, "document") : nullptr;
  if (version == nullptr || version->get<double>() != 1 || document == nullptr) return fail("not a Seedwood recovery file");
  Recovery r;
  r.file = file;
  r.documentPath = string("path", "");
  r.savedAt = number("savedAt") != nullptr ? number("savedAt")->get<double>() : 0.0;
  if (const core::Json* o = core::JsonReader::find(j, "owner"); o != nullptr && o->is_object()) {
    const core::Json* pid = core::JsonReader::find(*o, "pid");
    const core::Json* start = core::JsonReader::find(*o, "start");
    const core::Json* host = core::JsonReader::find(*o, "host");
    if (pid != nullptr && pid->is_number_integer()) r.owner.pid = pid->get<int64_t>();
    if (start != nullptr && start->is_number_unsigned()) r.owner.startTime = start->get<uint64_t>();
    if (host != nullptr && host->is_string()) r.owner.host = host->get<std::string>();
  }
  Document& doc = r.document;
  doc.path = r.documentPath;
  doc.kind = kindFrom(string("kind", "forest"));
  // The saved state is the document's file as it is now: the restored work is dirty until saved.
  if (readSavedState && !doc.path.empty()) {
    std::error_code ec;
    if (fs::exists(doc.path, ec)) {
      if (auto onDisk = openDocument(doc.path)) {
        doc.saved = onDisk.value().forest;
        doc.forest = doc.saved;
      }
    }
  }
  std::string error;
  core::ForestDesc forest = doc.forest;
  try {
    if (!applyDocumentJson(*document, forest, &error)) return fail(error);
  } catch (const std::exception& e) {  // nlohmann type errors: a document of the wrong shape
    return fail(std::string("damaged document: ") + e.what());
  }
  const core::Json* paths = core::JsonReader::find(j, "speciesPaths");
  for (size_t i = 0; paths != nullptr && paths->is_array() && i < forest.species.size() && i < paths->size(); ++i) {
    if ((*paths)[i].is_string()) forest.species[i].path = (*paths)[i].get<std::string>();
  }
  doc.forest = std::move(forest);
  return core::Expected<Recovery>(std::move(r));
}

core::Expected<Recovery> readRecovery(const std::string& file) {
  // A recovery file holds a forest with its species embedded: at most twice a forest file's limit.
  core::Expected<std::string> text = core::readTextFile(file, 2 * core::kMaxForestFileBytes);
  if (!text) return core::Expected<Recovery>::failure(text.errors());
  return parseRecovery(text.value(), file, true);
}

std::vector<std::string> listRecoveryFiles(const std::string& directory) {
  std::vector<std::pair<fs::file_time_type, std::string>> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(directory, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file(ec) || name.size() <= std::string(kSuffix).size() ||
        name.compare(name.size() - std::string(kSuffix).size(), std::string::npos, kSuffix) != 0) {
      continue;
    }
    found.emplace_back(e.last_write_time(ec), e.path().string());
  }
  std::sort(found.begin(), found.end(), std::greater<>());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

void dropRecovery(Autosave& a) {
  if (!a.file.empty()) {
    std::error_code ec;
    fs::remove(a.file, ec);
  }
  a.file.clear();
  a.written = {};
  a.dirtySince = -1;
}

void autosaveTick(Autosave& a, const Document& doc, double now) {
  if (!a.enabled) return;
  if (!isDirty(doc)) {
    if (!a.file.empty()) dropRecovery(a);  // saved (or undone back to the saved state): nothing to recover
    a.dirtySince = -1;
    return;
  }
  if (a.dirtySince < 0) a.dirtySince = now;
  if (now - a.dirtySince < a.intervalSeconds) return;
  a.dirtySince = now;  // the next write after another interval of changes
  // This editor's own file (its pid in the name): a restored one of a dead editor is replaced by it.
  static const ProcessIdentity self = currentProcess();
  const std::string file = recoveryFileFor(a.directory.empty() ? defaultRecoveryDirectory() : a.directory, doc.path, self.pid);
  if (file == a.file && doc.forest == a.written) return;
  if (!a.file.empty() && file != a.file) dropRecovery(a);
  std::string error;
  if (!writeRecovery(file, doc, &error, self)) {
    a.lastError = error;
    return;
  }
  a.lastError.clear();
  a.file = file;
  a.written = doc.forest;
  ++a.writes;
}

size_t findRecoveries(Autosave& a) {
  a.offered.clear();
  for (const std::string& f : listRecoveryFiles(a.directory.empty() ? defaultRecoveryDirectory() : a.directory)) {
    auto r = readRecovery(f);
    if (!r) continue;
    const ProcessIdentity& owner = r.value().owner;
    if (owner.pid != 0 && owner.pid != currentProcess().pid && processAlive(owner)) continue;  // another editor's live file
    a.offered.push_back(std::move(r).value());
  }
  return a.offered.size();
}

}  // namespace seedwood::editor
