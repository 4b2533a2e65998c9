#pragma once
/// What the file browser (app/file_browser.h) remembers between frames: its purpose, folder, filter, the
/// folder's listing, the selection and the preview being made.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace seedwood::editor {

/// Which files the browser lists.
enum class FileFilter : uint8_t { All, Species, Forests, WindSetups, SeedPacks, Gltf };

/// What the browser was opened for.
enum class FileBrowserPurpose : uint8_t {
  Open,        ///< File > Open: a species, forest or seed pack
  Save,        ///< File > Save As (a species or forest file, FileDialog::asForest)
  ExportPack,  ///< File > Export Seed Pack: where the pack goes
  ExportGltf,  ///< File > Export glTF: where the glTF goes (handed back to its window)
};

/// What an entry of a folder is, told from its content (files) or its type (folders).
enum class FileKind : uint8_t { Folder, Species, Forest, Pack, Gltf, Unreadable };

/// One entry of a folder listing.
struct FileEntry {
  std::string name;           ///< file name ("oak.json")
  std::string path;           ///< folder / name
  FileKind kind = FileKind::Unreadable;
  bool pack = false;          ///< named *.swpack (an unreadable one is listed with the seed packs)
  size_t trees = 0, winds = 0, species = 0;  ///< what a forest, pack or species file holds
  bool globalWind = false;    ///< a forest whose global wind blows
  size_t repairs = 0;         ///< species values out of range: opens for repair (docs/user-guide.md)
  std::string error;          ///< Unreadable: why it does not open (file, JSON pointer, reason)
  uint64_t previewKey = 0;    ///< its thumbnail's key (path, size and time of the file)
};

struct FilePreviewJob;
struct FolderScan;

/// The Open / Save As / export destination browser.
struct FileDialog {
  bool requested = false;  ///< open the popup next frame
  bool open = false;       ///< the popup is shown
  FileBrowserPurpose purpose = FileBrowserPurpose::Open;
  bool saving = false;     ///< Save As or an export destination, else Open
  bool asForest = false;   ///< saving: as a forest file (a species document that gained trees or winds)
  std::string path;        ///< the path field: the file to open or write (a folder: Enter goes there)
  std::string folder;      ///< the folder listed (its path field)
  std::string folderField; ///< the folder field being edited
  FileFilter filter = FileFilter::All;
  std::vector<FileEntry> entries;  ///< `folder` under `filter`
  /// The listing being read off the UI thread (in the window: App::backgroundOpen), `entries` empty meanwhile.
  std::shared_ptr<FolderScan> scan;
  std::string folderError;         ///< non-empty: `folder` could not be read
  int selected = -1;               ///< index in `entries`, -1: none
  bool scrollToSelected = false;   ///< the keyboard moved the selection: keep it in view
  std::vector<std::string> recentFolders;  ///< folders visited, latest first (at most 8)
  std::shared_ptr<FilePreviewJob> preview;  ///< the selected entry's thumbnail being made
  uint64_t previewShown = 0;       ///< key of the last preview asked for
};

}  // namespace seedwood::editor
