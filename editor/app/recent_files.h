#pragma once
/// File > Open Recent: the documents opened or saved last, newest first, kept in a small JSON file in the
/// user's state directory ($XDG_STATE_HOME/seedwood/recent.json, else ~/.local/state/seedwood/recent.json;
/// SEEDWOOD_STATE_DIR overrides the folder). Written atomically after every change; a missing or damaged
/// file is an empty list, never an error at start.
#include <cstddef>
#include <string>
#include <vector>

namespace seedwood::editor {

inline constexpr size_t kMaxRecentFiles = 10;

struct RecentFiles {
  std::vector<std::string> paths;  ///< absolute, newest first, no duplicates, at most kMaxRecentFiles
  std::string file;                ///< where the list is kept; "" = not persisted (headless runs, tests)
};

/// The default place of the list (see above).
[[nodiscard]] std::string defaultRecentFilesPath();
/// Reads the list from `file` (empty when missing or damaged) and remembers `file` for later writes.
[[nodiscard]] RecentFiles loadRecentFiles(const std::string& file);
/// Puts `path` (made absolute) first, drops older duplicates and the oldest beyond kMaxRecentFiles, then
/// writes the list when it is persisted. False with `*error` when the write failed (the list still changed).
bool noteRecentFile(RecentFiles& recent, const std::string& path, std::string* error = nullptr);
/// Removes `path` (an entry that no longer opens) and writes the list.
void forgetRecentFile(RecentFiles& recent, const std::string& path);
/// Empties the list and writes it.
void clearRecentFiles(RecentFiles& recent);

}  // namespace seedwood::editor
