#pragma once
/// Autosave and crash recovery: unsaved work is written atomically to a recovery file every
/// `intervalSeconds` of unsaved changes; a clean exit, a save or leaving the document removes it, so a
/// recovery file found at the next start means the editor did not exit cleanly, and it is offered back.
#include <string>
#include <string_view>
#include <vector>

#include "app/document.h"
#include "platform/process_identity.h"
#include "io/load_result.h"

namespace seedwood::editor {

/// A document written by autosave, as read back.
struct Recovery {
  std::string file;          ///< the recovery file
  std::string documentPath;  ///< the document's own file ("" = untitled)
  Document document;         ///< the document as autosaved: `forest` is the unsaved state, `saved` the file's
  double savedAt = 0;        ///< s since the epoch, when autosave wrote it
  ProcessIdentity owner;     ///< the editor that wrote it (pid 0: a file written before owners were recorded)
};

/// Where recovery files go: $SEEDWOOD_RECOVERY_DIR, else $XDG_STATE_HOME/seedwood/recovery, else
/// ~/.local/state/seedwood/recovery, else the temporary folder's seedwood-recovery.
[[nodiscard]] std::string defaultRecoveryDirectory();
/// The recovery file of the document at `documentPath` in `directory`: NAME-HASH[-pPID].recovery.json, the hash
/// of the absolute path keeping two documents of one name apart ("untitled" for a new document), the
/// owner's pid (when given) two editors on the same document. Pure.
[[nodiscard]] std::string recoveryFileFor(const std::string& directory, const std::string& documentPath,
                                          int64_t ownerPid = 0);
/// Writes `doc` to `file` atomically (its path, kind, species files, the forest with every species
/// embedded, out-of-range values included, and its `owner`). Returns false with `*error` set.
[[nodiscard]] bool writeRecovery(const std::string& file, const Document& doc, std::string* error,
                                 const ProcessIdentity& owner = currentProcess());
/// Reads a recovery file back. The document's `saved` state is its own file as it is on disk now (or empty
/// when it has none), so the restored document is dirty until saved. Errors name the file.
[[nodiscard]] core::Expected<Recovery> readRecovery(const std::string& file);
/// The same from the file's text (`file` labels errors); with `readSavedState` false it reads no other
/// file (the document's own file is left out of `saved`). Never throws: tools/fuzz runs it on any bytes.
[[nodiscard]] core::Expected<Recovery> parseRecovery(std::string_view text, const std::string& file, bool readSavedState);
/// The recovery files in `directory`, newest first (none when it does not exist).
[[nodiscard]] std::vector<std::string> listRecoveryFiles(const std::string& directory);

/// The editor's autosave: what it wrote last and when the unsaved changes began.
struct Autosave {
  bool enabled = false;          ///< the window and `seedwood edit --autosave` turn it on
  double intervalSeconds = 30;   ///< of unsaved changes between two writes (a setting)
  std::string directory;         ///< "" = defaultRecoveryDirectory()
  std::string file;              ///< the recovery file written for the current document ("" = none)
  core::ForestDesc written;      ///< what it holds
  double dirtySince = -1;        ///< s (steady clock) the unsaved changes since the last write began; -1 = clean
  size_t writes = 0;             ///< recovery files written so far
  std::string lastError;         ///< why the last write failed ("" = it did not)
  std::vector<Recovery> offered; ///< found at start: restore / discard (message_modal.cpp)
};

/// One frame of autosave for `doc` at `now` (s, steady clock): writes the recovery file once the document
/// has been dirty for the interval and differs from what was last written; removes it once clean.
void autosaveTick(Autosave& a, const Document& doc, double now);
/// Removes the current recovery file (clean exit, the document was left or saved).
void dropRecovery(Autosave& a);
/// Fills `a.offered` with the recovery files left by an editor that did not exit cleanly (unreadable ones are
/// skipped). A file whose owner still runs (another editor, open at the same time) is live, not left: it is
/// not offered; once that editor died (killed, crashed, or its pid now names another process) it is.
/// Returns how many.
size_t findRecoveries(Autosave& a);

}  // namespace seedwood::editor
