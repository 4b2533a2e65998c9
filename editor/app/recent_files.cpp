#include "app/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "platform/atomic_file.h"

namespace seedwood::editor {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxRecentBytes = 64 * 1024;  // ten paths; anything larger is not ours

bool writeList(const RecentFiles& recent, std::string* error) {
  if (recent.file.empty()) return true;
  std::error_code ec;
  const fs::path dir = fs::path(recent.file).parent_path();
  if (!dir.empty()) fs::create_directories(dir, ec);
  const nlohmann::json j = {{"recent", recent.paths}};
  std::string e;
  if (saveTextFileAtomic(recent.file, j.dump(2) + "\n", &e)) return true;
  if (error) *error = e;
  return false;
}

}  // namespace

std::string defaultRecentFilesPath() {
  fs::path dir;
  if (const char* d = std::getenv("SEEDWOOD_STATE_DIR"); d != nullptr && *d != '\0') {
    dir = d;
  } else if (const char* x = std::getenv("XDG_STATE_HOME"); x != nullptr && *x != '\0') {
    dir = fs::path(x) / "seedwood";
  } else if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') {
    dir = fs::path(h) / ".local" / "state" / "seedwood";
  } else {
    std::error_code ec;
    dir = fs::temp_directory_path(ec) / "seedwood-state";
  }
  return (dir / "recent.json").string();
}

RecentFiles loadRecentFiles(const std::string& file) {
  RecentFiles r;
  r.file = file;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) > kMaxRecentBytes || ec) return r;
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (!j.is_object() || !j.contains("recent") || !j["recent"].is_array()) return r;
  for (const nlohmann::json& p : j["recent"]) {
    if (!p.is_string()) continue;
    const std::string s = p.get<std::string>();
    if (s.empty() || std::find(r.paths.begin(), r.paths.end(), s) != r.paths.end()) continue;
    r.paths.push_back(s);
    if (r.paths.size() == kMaxRecentFiles) break;
  }
  return r;
}

bool noteRecentFile(RecentFiles& recent, const std::string& path, std::string* error) {
  if (path.empty()) return true;
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  const std::string p = (ec ? fs::path(path) : absolute).lexically_normal().string();
  recent.paths.erase(std::remove(recent.paths.begin(), recent.paths.end(), p), recent.paths.end());
  recent.paths.insert(recent.paths.begin(), p);
  if (recent.paths.size() > kMaxRecentFiles) recent.paths.resize(kMaxRecentFiles);
  return writeList(recent, error);
}

void forgetRecentFile(RecentFiles& recent, const std::string& path) {
  const auto end = std::remove(recent.paths.begin(), recent.paths.end(), path);
  if (end == recent.paths.end()) return;
  recent.paths.erase(end, recent.paths.end());
  (void)writeList(recent, nullptr);
}

void clearRecentFiles(RecentFiles& recent) {
  recent.paths.clear();
  (void)writeList(recent, nullptr);
}

}  // namespace seedwood::editor
