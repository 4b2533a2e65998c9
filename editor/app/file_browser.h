#pragma once
/// The file browser of File > Open, Save As and the export destinations: a folder's entries (folders first),
/// filtered by kind (species, forests, wind setups, seed packs, all), a folder path field, Up, the places
/// and recent folders, a preview thumbnail of the selected species or forest (made on a worker thread,
/// drawn by the gallery's ThumbnailRenderer) and, for a file that does not load, the reason. Keyboard:
/// Up / Down move the selection, Enter opens a folder or confirms, Backspace (outside a text field) or
/// Alt+Up goes to the parent folder, Esc cancels. Every button and entry is in the script registry
/// (entries by name: "oak.json", folders with a slash: "species/").
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "app/app.h"

namespace seedwood::editor {

/// Lists `folder` for `filter`: its subfolders (not hidden ones), then the files the filter keeps, each
/// sorted by name. Species and forest files are *.json told apart by their content, seed packs *.swpack,
/// glTF *.glb / *.gltf (only for FileFilter::Gltf). A file that does not load is kept, Unreadable with its
/// error, under All and the filters of its extension. A wind setup is a forest file that holds winds or a
/// global wind. Returns false with `*error` set when the folder cannot be read.
/// `stop` (optional) is asked before each file is read: true ends the listing early (returning false, no error).
[[nodiscard]] bool listFolder(const std::string& folder, FileFilter filter, std::vector<FileEntry>* entries,
                              std::string* error, const std::function<bool()>& stop = {});
/// Whether `entry` is shown under `filter`. Pure.
[[nodiscard]] bool passesFilter(const FileEntry& entry, FileFilter filter);
/// The name the browser shows for a filter ("Species", "Wind setups", ...). Pure.
[[nodiscard]] const char* filterName(FileFilter filter);

/// Opens the browser for `purpose`, in the folder of `path` with `path` in its path field (the document's
/// file, or a default name), the filter set to what the purpose reads or writes.
void openFileBrowser(App& app, FileBrowserPurpose purpose, const std::string& path);
/// Goes to `folder` (relative paths from the working directory): lists it, remembers it as recent. An
/// unreadable folder keeps the listing empty with its error shown.
void browseFolder(App& app, const std::string& folder);
/// The browser's confirm (its Open / Save / Choose button, Enter): a folder in the path field is entered;
/// a file is opened, saved to, or handed to the export it was chosen for. Returns whether it closed.
bool confirmFileBrowser(App& app);
/// Draws the browser when open (main_menu.cpp), collects a finished preview. GL context current.
void drawFileBrowser(App& app);
/// Waits for a preview being made and frees it.
void shutdownFileBrowser(App& app);

}  // namespace seedwood::editor
