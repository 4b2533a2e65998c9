#include "app/file_browser.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <future>

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: a path field being edited shows the entry the arrows chose
#include <imgui_stdlib.h>

#include "app/background_task.h"
#include "app/export_pack.h"
#include "app/script/item_registry.h"
#include "app/script/tracked_items.h"
#include "app/thumbnail_renderer.h"
#include "export/export_gltf_window.h"
#include "io/forest_io.h"
#include "math/rng.h"
#include "species/validate_species.h"

namespace seedwood::editor {

/// A preview being made on a worker thread (pure CPU work; the UI thread draws it).
struct FilePreviewJob {
  uint64_t key = 0;
  std::future<ThumbnailScene> scene;
};

/// A folder listed on a worker thread: listFolder reads every species, forest and seed pack file it lists (to tell
/// them apart and count what they hold), which a folder of many or large files makes slow. Destroying it stops
/// the listing at its next file and joins the worker.
struct FolderScan {
  FolderScan(std::string folderIn, FileFilter filterIn) : folder(std::move(folderIn)), filter(filterIn) {
    task.start([this] { read = listFolder(folder, filter, &entries, &error, [this] { return task.cancelled(); }); });
  }
  const std::string folder;
  const FileFilter filter;
  std::vector<FileEntry> entries;
  std::string error;
  bool read = false;
  BackgroundTask task;  // last: joined before the rest is destroyed
};

namespace {

namespace fs = std::filesystem;

constexpr size_t kRecentFolders = 8;
constexpr size_t kPreviewTriangles = 60000;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

uint64_t hashText(uint64_t h, const std::string& s) {
  for (const char c : s) h = core::mix64(h ^ static_cast<unsigned char>(c));
  return h;
}

/// A file's entry: what it holds, read as File > Open reads it (repairable files open, with their count).
FileEntry describeFile(const fs::path& path, const std::string& name, bool pack) {
  FileEntry f;
  f.name = name;
  f.path = path.string();
  f.pack = pack;
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  const auto time = fs::last_write_time(path, ec);
  f.previewKey = core::mix64(hashText(0xF11E5ull, f.path) ^ static_cast<uint64_t>(size) ^
                             static_cast<uint64_t>(time.time_since_epoch().count()));
  const core::Expected<Document> doc = openDocument(f.path);
  if (!doc) {
    f.kind = FileKind::Unreadable;
    f.error = core::formatErrors(doc.errors());
    return f;
  }
  const Document& d = doc.value();
  f.kind = d.kind == core::DocumentKind::Species ? FileKind::Species
           : d.kind == core::DocumentKind::Pack  ? FileKind::Pack
                                                 : FileKind::Forest;
  f.trees = d.forest.trees.size();
  f.winds = d.forest.winds.size();
  f.species = d.forest.species.size();
  f.globalWind = d.forest.globalWind.enabled;
  f.repairs = d.repairs.size();
  return f;
}

/// What the browser shows and lists for one purpose, one row per FileBrowserPurpose. Saving a species
/// document as a species file (FileDialog::asForest off) takes the `species*` columns (only Save has them).
struct PurposeRow {
  FileBrowserPurpose purpose;
  const char* title;
  const char* speciesTitle;
  const char* confirm;
  const char* hint;
  const char* speciesHint;
  FileFilter filter;
  FileFilter speciesFilter;
};
constexpr PurposeRow kPurposes[] = {
    {FileBrowserPurpose::Open, "Open###file", nullptr, "Open",
     "A species file opens as a one-tree forest; a seed pack as the forest it holds.", nullptr, FileFilter::All,
     FileFilter::All},
    {FileBrowserPurpose::Save, "Save forest as###file", "Save species as###file", "Save",
     "Species edits are written to their own species files.", "A species file holds the species only.",
     FileFilter::Forests, FileFilter::Species},
    {FileBrowserPurpose::ExportPack, "Export seed pack to###file", nullptr, "Choose",
     "The forest's seeds in one binary file, for a game to load (docs/runtime.md).", nullptr, FileFilter::SeedPacks,
     FileFilter::SeedPacks},
    {FileBrowserPurpose::ExportGltf, "Export glTF to###file", nullptr, "Choose",
     ".glb: one binary file; .gltf: JSON with the data embedded (docs/export.md).", nullptr, FileFilter::Gltf,
     FileFilter::Gltf},
};

const PurposeRow& purposeRow(FileBrowserPurpose purpose) {
  for (const PurposeRow& row : kPurposes) {
    if (row.purpose == purpose) return row;
  }
  return kPurposes[0];
}

/// Whether the browser saves the species document as a species file (the `species*` columns).
bool savingSpeciesFile(const App& app, FileBrowserPurpose purpose) {
  return purpose == FileBrowserPurpose::Save && !app.view.fileDialog.asForest &&
         app.document.kind == core::DocumentKind::Species;
}

const char* pick(bool species, const char* forest, const char* speciesText) {
  return species && speciesText != nullptr ? speciesText : forest;
}

/// The filters the browser offers for its purpose: every kind to open, the kind written to save.
std::vector<FileFilter> offeredFilters(const FileDialog& d) {
  if (d.purpose == FileBrowserPurpose::Open) {
    return {FileFilter::All, FileFilter::Species, FileFilter::Forests, FileFilter::WindSetups, FileFilter::SeedPacks};
  }
  return {d.filter, FileFilter::All};
}

std::string kindText(const FileEntry& e) {
  switch (e.kind) {
    case FileKind::Folder: return "folder";
    case FileKind::Species: return "species";
    case FileKind::Forest:
      return "forest: " + std::to_string(e.trees) + " trees, " + std::to_string(e.species) + " species, " +
             std::to_string(e.winds) + (e.winds == 1 ? " wind" : " winds");
    case FileKind::Pack: return "seed pack: " + std::to_string(e.trees) + " trees, " + std::to_string(e.species) + " species";
    case FileKind::Gltf: return "glTF";
    case FileKind::Unreadable: return "does not open";
  }
  return {};
}

/// The places column: the document's folder, the presets, the folders visited and those of recent files.
std::vector<std::string> places(const App& app) {
  std::vector<std::string> out, seen;
  auto add = [&](const fs::path& p) {
    std::error_code ec;
    if (p.empty() || !fs::is_directory(p, ec)) return;
    const std::string real = fs::weakly_canonical(p, ec).string();  // one entry per folder, however it is named
    if (std::find(seen.begin(), seen.end(), real) != seen.end()) return;
    seen.push_back(real);
    out.push_back(p.lexically_normal().string());
  };
  for (const std::string& f : app.view.fileDialog.recentFolders) add(f);
  if (!app.document.path.empty()) add(fs::path(app.document.path).parent_path());
  for (const std::string& f : app.recent.paths) add(fs::path(f).parent_path());
  add("presets/species");
  add("presets/forests");
#ifdef SEEDWOOD_PRESETS_DIR
  add(fs::path(SEEDWOOD_PRESETS_DIR) / "species");
  add(fs::path(SEEDWOOD_PRESETS_DIR) / "forests");
#endif
  add(fs::current_path());
  return out;
}

/// The entry named as the path field's file, selected (after a listing).
void selectTyped(FileDialog& d) {
  d.selected = -1;
  const std::string current = lower(fs::path(d.path).filename().string());
  for (size_t i = 0; i < d.entries.size(); ++i) {
    if (lower(d.entries[i].name) == current && d.entries[i].kind != FileKind::Folder) d.selected = static_cast<int>(i);
  }
}

void rescan(App& app) {
  FileDialog& d = app.view.fileDialog;
  d.folderError.clear();
  d.entries.clear();
  d.selected = -1;
  if (app.backgroundOpen) {  // the window: read on a worker (the last scan, if any, is stopped first)
    d.scan.reset();
    d.scan = std::make_shared<FolderScan>(d.folder, d.filter);
    return;
  }
  if (!listFolder(d.folder, d.filter, &d.entries, &d.folderError)) d.entries.clear();
  selectTyped(d);
}

/// Takes a finished background listing.
void pumpScan(FileDialog& d) {
  if (!d.scan || !d.scan->task.done()) return;
  FolderScan& scan = *d.scan;
  d.folderError = scan.error;
  d.entries = scan.read ? std::move(scan.entries) : std::vector<FileEntry>{};
  d.scan.reset();
  selectTyped(d);
}

void select(FileDialog& d, int index) {
  if (index < 0 || index >= static_cast<int>(d.entries.size())) return;
  d.selected = index;
  const FileEntry& e = d.entries[static_cast<size_t>(index)];
  if (e.kind == FileKind::Folder && d.saving) return;  // saving keeps the file name typed
  d.path = e.path;
}

/// Starts the selected entry's preview on a worker, collects a finished one. The gallery's renderer draws it.
void pumpPreview(App& app, ThumbnailRenderer& thumbs) {
  FileDialog& d = app.view.fileDialog;
  if (d.preview && d.preview->scene.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    const ThumbnailScene scene = d.preview->scene.get();
    std::string error;
    if (scene.mesh.triangleCount() > 0 && !thumbs.render(d.preview->key, scene, &error)) app.messages.status = "Preview: " + error;
    d.preview.reset();
  }
  if (d.preview || d.selected < 0) return;
  const FileEntry& e = d.entries[static_cast<size_t>(d.selected)];
  const bool drawable = e.kind == FileKind::Species || e.kind == FileKind::Forest || e.kind == FileKind::Pack;
  if (!drawable || d.previewShown == e.previewKey || thumbs.texture(e.previewKey) != 0) return;
  d.previewShown = e.previewKey;
  auto job = std::make_shared<FilePreviewJob>();
  job->key = e.previewKey;
  const int size = thumbs.size();
  job->scene = std::async(std::launch::async, [path = e.path, species = e.kind == FileKind::Species, size] {
    const core::Expected<Document> doc = openDocument(path);
    if (!doc) return ThumbnailScene{};
    const core::ForestDesc& f = doc.value().forest;
    if (species) {
      // A species opened for repair shows what its trees show: the defaults.
      const core::SpeciesParams& p = doc.value().repairs.empty() ? f.species[0].params : core::SpeciesParams{};
      return speciesThumbnail(p, f.trees.empty() ? 1u : f.trees[0].seed);
    }
    // A forest opened for repair shows what its scene runs: broken species as the default species, numbers
    // out of range at their defaults (never 900 children or a tree at 1e9 m).
    core::ForestDesc runs = core::withForestValuesInRange(f);
    for (core::SpeciesEntry& e : runs.species) {
      if (!core::validateSpecies(e.params).empty()) e.params = core::SpeciesParams{};
    }
    return forestThumbnail(runs, kPreviewTriangles, size);
  });
  d.preview = std::move(job);
}

void drawPreview(App& app, ThumbnailRenderer& thumbs, float width) {
  FileDialog& d = app.view.fileDialog;
  if (d.selected < 0) {
    ImGui::TextDisabled("No file selected.");
    return;
  }
  const FileEntry& e = d.entries[static_cast<size_t>(d.selected)];
  ImGui::TextUnformatted(e.name.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", kindText(e).c_str());
  ImGui::PopStyleColor();
  if (e.kind == FileKind::Unreadable) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(240, 110, 100, 255));
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(e.error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
    registerItem("##preview-error");
    return;
  }
  if (e.repairs > 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(240, 180, 90, 255));
    ImGui::TextWrapped("%zu value%s out of range: opens for repair", e.repairs, e.repairs == 1 ? "" : "s");
    ImGui::PopStyleColor();
  }
  if (e.kind == FileKind::Folder || e.kind == FileKind::Gltf) return;
  const float side = std::max(1.0f, std::min(width, ImGui::GetContentRegionAvail().y));
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + side, p0.y + side);
  ImGui::Dummy(ImVec2(side, side));
  registerItem("##preview");
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (const unsigned tex = thumbs.texture(e.previewKey)) {
    dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), p0, p1, ImVec2(0, 1), ImVec2(1, 0));
  } else {
    dl->AddRectFilled(p0, p1, IM_COL32(40, 44, 48, 255), 3.0f);
    const char* text = "...";
    const ImVec2 ts = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(p0.x + (side - ts.x) * 0.5f, p0.y + (side - ts.y) * 0.5f), IM_COL32(230, 230, 230, 255), text);
  }
}

void goUp(App& app) {
  const FileDialog& d = app.view.fileDialog;
  fs::path p = fs::absolute(fs::path(d.folder.empty() ? "." : d.folder)).lexically_normal();
  if (p.has_filename() == false) p = p.parent_path();  // "a/b/" -> "a/b"
  if (p.has_parent_path() && p.parent_path() != p) browseFolder(app, p.parent_path().string());
}

/// Up / Down, Enter, Backspace / Alt+Up, Esc. Returns whether the browser should confirm.
bool handleKeys(App& app, bool* cancel) {
  FileDialog& d = app.view.fileDialog;
  const ImGuiIO& io = ImGui::GetIO();
  const int n = static_cast<int>(d.entries.size());
  const bool up = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow));
  const bool down = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow));
  if (up && io.KeyAlt) {
    goUp(app);
    return false;
  }
  if (n > 0 && (up || down)) {
    select(d, std::clamp(d.selected < 0 ? (down ? 0 : n - 1) : d.selected + (down ? 1 : -1), 0, n - 1));
    d.scrollToSelected = true;
    if (io.WantTextInput) ImGui::ClearActiveID();  // the field being typed in would keep its own copy
    return false;
  }
  if (!io.WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Backspace))) goUp(app);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) *cancel = true;
  if (io.WantTextInput || !ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) return false;
  if (d.selected >= 0 && d.entries[static_cast<size_t>(d.selected)].kind == FileKind::Folder) {
    browseFolder(app, d.entries[static_cast<size_t>(d.selected)].path);  // Enter on a folder goes there
    return false;
  }
  return true;
}

const char* title(const App& app) {
  const PurposeRow& row = purposeRow(app.view.fileDialog.purpose);
  return pick(savingSpeciesFile(app, row.purpose), row.title, row.speciesTitle);
}

const char* hint(const App& app) {
  const PurposeRow& row = purposeRow(app.view.fileDialog.purpose);
  return pick(savingSpeciesFile(app, row.purpose), row.hint, row.speciesHint);
}

void closeBrowser(App& app) {
  app.view.fileDialog.open = false;
  app.view.fileDialog.scan.reset();  // a listing still being read is stopped
  ImGui::CloseCurrentPopup();
}

}  // namespace

bool passesFilter(const FileEntry& e, FileFilter filter) {
  if (e.kind == FileKind::Folder) return true;
  if (e.kind == FileKind::Gltf) return filter == FileFilter::Gltf;
  if (filter == FileFilter::All) return true;
  if (e.kind == FileKind::Unreadable) {
    return e.pack ? filter == FileFilter::SeedPacks
                  : filter == FileFilter::Species || filter == FileFilter::Forests || filter == FileFilter::WindSetups;
  }
  switch (filter) {
    case FileFilter::Species: return e.kind == FileKind::Species;
    case FileFilter::Forests: return e.kind == FileKind::Forest;
    case FileFilter::WindSetups: return e.kind == FileKind::Forest && (e.winds > 0 || e.globalWind);
    case FileFilter::SeedPacks: return e.kind == FileKind::Pack;
    default: return false;
  }
}

const char* filterName(FileFilter filter) {
  switch (filter) {
    case FileFilter::All: return "All";
    case FileFilter::Species: return "Species";
    case FileFilter::Forests: return "Forests";
    case FileFilter::WindSetups: return "Wind setups";
    case FileFilter::SeedPacks: return "Seed packs";
    case FileFilter::Gltf: return "glTF";
  }
  return "";
}

bool listFolder(const std::string& folder, FileFilter filter, std::vector<FileEntry>* entries, std::string* error,
                const std::function<bool()>& stop) {
  entries->clear();
  const fs::path dir = folder.empty() ? fs::path(".") : fs::path(folder);
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) {
    *error = dir.string() + ": cannot read the folder: " + ec.message();
    return false;
  }
  std::vector<FileEntry> folders, files;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code typeError;
    // Folders and glTF files are told by their type and extension alone (nothing read).
    const auto named = [&](FileKind kind) {
      FileEntry f;
      f.name = name;
      f.path = (dir / name).string();
      f.kind = kind;
      return f;
    };
    if (it->is_directory(typeError)) {
      folders.push_back(named(FileKind::Folder));
      continue;
    }
    const std::string ext = lower(it->path().extension().string());
    if (ext == ".glb" || ext == ".gltf") {
      if (filter == FileFilter::Gltf) files.push_back(named(FileKind::Gltf));
      continue;
    }
    if ((ext != ".json" && ext != ".swpack") || filter == FileFilter::Gltf) continue;
    if (stop && stop()) return false;
    FileEntry f = describeFile(dir / name, name, ext == ".swpack");
    if (passesFilter(f, filter)) files.push_back(std::move(f));
  }
  if (ec) {
    *error = dir.string() + ": cannot read the folder: " + ec.message();
    return false;
  }
  const auto byName = [](const FileEntry& a, const FileEntry& b) { return lower(a.name) < lower(b.name); };
  std::sort(folders.begin(), folders.end(), byName);
  std::sort(files.begin(), files.end(), byName);
  *entries = std::move(folders);
  entries->insert(entries->end(), std::make_move_iterator(files.begin()), std::make_move_iterator(files.end()));
  return true;
}

void openFileBrowser(App& app, FileBrowserPurpose purpose, const std::string& path) {
  FileDialog& d = app.view.fileDialog;
  d.requested = true;
  d.purpose = purpose;
  d.saving = purpose != FileBrowserPurpose::Open;
  if (purpose != FileBrowserPurpose::Save) d.asForest = false;
  d.path = path;
  const PurposeRow& row = purposeRow(purpose);
  d.filter = savingSpeciesFile(app, purpose) ? row.speciesFilter : row.filter;
  const fs::path parent = fs::path(path).parent_path();
  browseFolder(app, parent.empty() ? std::string(".") : parent.string());
}

void browseFolder(App& app, const std::string& folder) {
  FileDialog& d = app.view.fileDialog;
  d.folder = fs::path(folder.empty() ? "." : folder).lexically_normal().string();
  if (d.folder.size() > 1 && d.folder.back() == '/') d.folder.pop_back();
  d.folderField = d.folder;
  rescan(app);
  if (d.folderError.empty()) {
    auto& r = d.recentFolders;
    r.erase(std::remove(r.begin(), r.end(), d.folder), r.end());
    r.insert(r.begin(), d.folder);
    if (r.size() > kRecentFolders) r.resize(kRecentFolders);
  }
  if (d.saving && !d.path.empty()) {  // the name typed follows into the new folder
    d.path = (fs::path(d.folder) / fs::path(d.path).filename()).string();
  }
}

bool confirmFileBrowser(App& app) {
  FileDialog& d = app.view.fileDialog;
  if (d.path.empty()) return false;
  fs::path p(d.path);
  if (p.is_relative() && !fs::exists(p) && d.folder != "." && !d.folder.empty() && p.parent_path().empty()) {
    p = fs::path(d.folder) / p;  // a bare name typed: in the folder shown
  }
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    browseFolder(app, p.string());
    return false;
  }
  const std::string path = p.string();
  switch (d.purpose) {
    case FileBrowserPurpose::Open: {
      std::error_code exists;
      if (!fs::exists(p, exists)) {
        app.messages.status = "No such file: " + path;
        return false;
      }
      requestLeave(app, EditAction{EditAction::Kind::Open, 0, 0, path});
      break;
    }
    case FileBrowserPurpose::Save:
      app.actions.push_back(EditAction{d.asForest ? EditAction::Kind::SaveAsForest : EditAction::Kind::SaveAs, 0, 0, path});
      break;
    case FileBrowserPurpose::ExportPack: startSeedPackExport(app, path); break;
    case FileBrowserPurpose::ExportGltf: setExportGltfPath(path); break;
  }
  d.open = false;
  return true;
}

void drawFileBrowser(App& app) {
  FileDialog& d = app.view.fileDialog;
  const char* name = title(app);
  if (d.requested) {
    ImGui::OpenPopup(name);
    d.requested = false;
    d.open = true;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float font = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.9f, font * 52.0f), std::min(display.y * 0.85f, font * 34.0f)),
                           ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    if (d.open && !ImGui::IsPopupOpen(name)) d.open = false;
    return;
  }
  pumpScan(d);
  GalleryState& g = app.view.authoring.gallery;
  if (!g.thumbnails) g.thumbnails = std::make_shared<ThumbnailRenderer>();
  ThumbnailRenderer& thumbs = *g.thumbnails;

  bool cancel = false;
  bool confirm = handleKeys(app, &cancel);
  ImGui::TextDisabled("%s", hint(app));

  // The folder: Up, its path field (Enter goes there).
  if (tracked::Button("Up##browser")) goUp(app);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The parent folder (Backspace, Alt+Up)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::InputText("##folder", &d.folderField, ImGuiInputTextFlags_EnterReturnsTrue)) browseFolder(app, d.folderField);
  registerItem("##folder");

  // The filter.
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("Show");
  for (const FileFilter f : offeredFilters(d)) {
    ImGui::SameLine();
    const std::string label = std::string(filterName(f)) + "##filter";
    if (tracked::Selectable(label.c_str(), d.filter == f, ImGuiSelectableFlags_DontClosePopups, ImVec2(ImGui::CalcTextSize(filterName(f)).x, 0.0f)) &&
        d.filter != f) {
      d.filter = f;
      rescan(app);
    }
  }

  // Places | entries | preview.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float bottom = ImGui::GetFrameHeightWithSpacing() * 2.0f + style.ItemSpacing.y;
  const float height = std::max(font * 6.0f, ImGui::GetContentRegionAvail().y - bottom);
  const float avail = ImGui::GetContentRegionAvail().x;
  const float placesWidth = std::floor(avail * 0.24f);
  const float previewWidth = std::floor(avail * 0.30f);
  ImGui::BeginChild("##places", ImVec2(placesWidth, height), true);
  ImGui::TextDisabled("Places");
  for (const std::string& place : places(app)) {
    const fs::path pp = fs::absolute(fs::path(place)).lexically_normal();  // "presets/forests": the last two names
    const std::string shown = pp.parent_path().filename().empty() ? pp.string()
                                                                   : (pp.parent_path().filename() / pp.filename()).string();
    const std::string label = shown + "##place:" + place;
    if (tracked::Selectable(label.c_str(), place == d.folder, ImGuiSelectableFlags_DontClosePopups)) browseFolder(app, place);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", place.c_str());
  }
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("##entries", ImVec2(avail - placesWidth - previewWidth - 2.0f * style.ItemSpacing.x, height), true);
  if (!d.folderError.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(240, 110, 100, 255));
    ImGui::TextWrapped("%s", d.folderError.c_str());
    ImGui::PopStyleColor();
    registerItem("##folder-error");
  } else if (d.scan) {
    ImGui::TextDisabled("Reading the folder...");
  } else if (d.entries.empty()) {
    ImGui::TextDisabled("No %s files here.", d.filter == FileFilter::All ? "Seedwood" : filterName(d.filter));
  }
  int enter = -1;
  for (size_t i = 0; i < d.entries.size(); ++i) {
    const FileEntry& e = d.entries[i];
    const bool folder = e.kind == FileKind::Folder, bad = e.kind == FileKind::Unreadable;
    const std::string label = (folder ? e.name + "/" : e.name) + "##" + e.name;
    if (bad) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(240, 110, 100, 255));
    else if (folder) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(140, 190, 240, 255));
    else if (e.repairs > 0) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(240, 180, 90, 255));
    const bool colored = bad || folder || e.repairs > 0;
    const bool chosen = static_cast<int>(i) == d.selected;
    if (tracked::Selectable(label.c_str(), chosen, ImGuiSelectableFlags_AllowDoubleClick | ImGuiSelectableFlags_DontClosePopups)) {
      select(d, static_cast<int>(i));
      if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) enter = static_cast<int>(i);
    }
    if (colored) ImGui::PopStyleColor();
    if (chosen && d.scrollToSelected) {
      ImGui::SetScrollHereY(0.5f);
      d.scrollToSelected = false;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", bad ? e.error.c_str() : kindText(e).c_str());
    if (!folder) {  // the kind, right-aligned, never over the name
      const char* kind = bad ? "does not open" : e.kind == FileKind::Forest ? "forest" : e.kind == FileKind::Pack ? "seed pack"
                                                                                                              : kindText(e).c_str();
      const float nameEnd = ImGui::GetItemRectMin().x - ImGui::GetWindowPos().x + ImGui::CalcTextSize(e.name.c_str()).x;
      const float right = ImGui::GetContentRegionMax().x - ImGui::CalcTextSize(kind).x;
      ImGui::SameLine(std::max(right, nameEnd + style.ItemSpacing.x * 2.0f));
      ImGui::TextDisabled("%s", kind);
    }
  }
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("##previewpane", ImVec2(previewWidth, height), true);
  pumpPreview(app, thumbs);
  drawPreview(app, thumbs, previewWidth - 2.0f * style.WindowPadding.x);
  ImGui::EndChild();

  // The file: its path field, confirm, cancel.
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  if (ImGui::InputText("##path", &d.path, ImGuiInputTextFlags_EnterReturnsTrue)) confirm = true;
  registerItem("##path");
  confirm = tracked::Button(purposeRow(d.purpose).confirm, ImVec2(font * 6.0f, 0.0f)) || confirm;
  ImGui::SameLine();
  if (tracked::Button("Cancel", ImVec2(font * 6.0f, 0.0f))) cancel = true;
  if (d.selected >= 0 && d.purpose != FileBrowserPurpose::Open && d.entries[static_cast<size_t>(d.selected)].kind != FileKind::Folder &&
      d.entries[static_cast<size_t>(d.selected)].path == d.path) {
    ImGui::SameLine();
    ImGui::TextDisabled("replaces the file");
  }
  if (enter >= 0 && d.entries[static_cast<size_t>(enter)].kind == FileKind::Folder) {
    browseFolder(app, d.entries[static_cast<size_t>(enter)].path);  // a double-click on a folder goes there
  } else if (enter >= 0) {
    confirm = true;
  }

  if (cancel) {
    app.messages.afterSave.reset();  // "Save first" then cancel: the Quit or Open does not happen either
    closeBrowser(app);
  } else if (confirm && confirmFileBrowser(app)) {
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void shutdownFileBrowser(App& app) {
  FileDialog& d = app.view.fileDialog;
  d.scan.reset();
  if (d.preview && d.preview->scene.valid()) d.preview->scene.wait();
  d.preview.reset();
}

}  // namespace seedwood::editor
