#include "app/preset_browser.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>

#include <imgui.h>

#include "app/script/item_registry.h"
#include "app/thumbnail_renderer.h"
#include "io/forest_io.h"
#include "io/species_binary.h"
#include "io/species_io.h"
#include "math/rng.h"
#include "widgets/ui_probe.h"

namespace seedwood::editor {

/// A thumbnail being made on a worker thread.
struct PresetJob {
  size_t item = 0;
  std::future<ThumbnailScene> scene;
};

namespace {

constexpr int kColumns = 4;
constexpr size_t kForestTriangles = 60000;

uint64_t pathKey(const std::string& path) {
  uint64_t h = 0x9E5E7ull;
  for (const char c : path) h = core::mix64(h ^ static_cast<unsigned char>(c));
  return h;
}

/// Reads every preset once: names and sizes now, thumbnails later.
void scan(PresetBrowserState& b) {
  b.items.clear();
  for (const std::string& path : presetFiles("species")) {
    PresetItem item{path, false, std::filesystem::path(path).stem().string(), {}, {}, pathKey(path), false};
    const core::Expected<core::SpeciesParams> s = core::loadSpeciesFile(path);
    if (s) {
      item.name = s.value().name;
      item.detail = std::to_string(core::encodeSpeciesBinary(s.value()).size()) + " B seed";
    } else {
      item.error = core::formatErrors(s.errors());
    }
    b.items.push_back(std::move(item));
  }
  for (const std::string& path : presetFiles("forests")) {
    PresetItem item{path, true, std::filesystem::path(path).stem().string(), {}, {}, pathKey(path), false};
    const core::Expected<core::ForestDesc> f = core::loadForestFile(path);
    if (f) {
      item.name = f.value().name;
      item.detail = std::to_string(f.value().trees.size()) + " trees, " + std::to_string(f.value().species.size()) + " species";
    } else {
      item.error = core::formatErrors(f.errors());
    }
    b.items.push_back(std::move(item));
  }
  b.scanned = true;
}

/// Collects a finished thumbnail and starts the next one.
void pumpThumbnails(App& app, PresetBrowserState& b, ThumbnailRenderer& thumbs) {
  if (b.job && b.job->scene.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    const ThumbnailScene scene = b.job->scene.get();
    std::string error;
    if (!thumbs.render(b.items[b.job->item].key, scene, &error)) app.messages.status = "Presets: " + error;
    b.job.reset();
  }
  if (b.job) return;
  for (size_t i = 0; i < b.items.size(); ++i) {
    PresetItem& item = b.items[i];
    if (!item.error.empty() || item.queued) continue;
    item.queued = true;
    auto job = std::make_shared<PresetJob>();
    job->item = i;
    const std::string path = item.path;
    const bool forest = item.forest;
    const int size = thumbs.size();
    job->scene = std::async(std::launch::async, [path, forest, size] {
      if (!forest) {
        const core::Expected<core::SpeciesParams> s = core::loadSpeciesFile(path);
        return s ? speciesThumbnail(s.value(), 1) : ThumbnailScene{};
      }
      const core::Expected<core::ForestDesc> f = core::loadForestFile(path);
      return f ? forestThumbnail(f.value(), kForestTriangles, size) : ThumbnailScene{};
    });
    b.job = std::move(job);
    return;
  }
}

void drawItem(App& app, PresetItem& item, size_t index, float cell, float column, ThumbnailRenderer& thumbs) {
  ImGui::PushID(static_cast<int>(index));
  ImGui::BeginGroup();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + cell, p0.y + cell);
  ImGui::Dummy(ImVec2(cell, cell));
  widgets::probeLastItem("preset:" + std::to_string(index));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  if (const unsigned tex = thumbs.texture(item.key)) {
    dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), p0, p1, ImVec2(0, 1), ImVec2(1, 0));
  } else {
    dl->AddRectFilled(p0, p1, IM_COL32(40, 44, 48, 255), 3.0f);
    const char* text = item.error.empty() ? "..." : "cannot load";
    const ImVec2 ts = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(p0.x + (cell - ts.x) * 0.5f, p0.y + (cell - ts.y) * 0.5f), IM_COL32(230, 230, 230, 255), text);
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s", item.error.empty() ? item.path.c_str() : item.error.c_str());
  }
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + column);
  ImGui::TextUnformatted(item.name.c_str());
  ImGui::TextDisabled("%s", item.error.empty() ? item.detail.c_str() : "does not load");
  ImGui::PopTextWrapPos();
  const bool ok = item.error.empty();
  if (!ok) ImGui::BeginDisabled();
  if (!item.forest) {
    const std::string id = "New species##" + std::to_string(index);
    if (ImGui::SmallButton(id.c_str())) {
      AuthoringEdit e;
      e.kind = AuthoringEdit::Kind::SpeciesFromFile;
      e.path = item.path;
      app.view.authoring.edits.push_back(e);
    }
    widgets::probeLastItem("preset.new:" + std::to_string(index));
    registerItem(id);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Add an embedded copy of this species to the forest (one undo step).");
    ImGui::SameLine();
  }
  const std::string open = "Open##" + std::to_string(index);
  if (ImGui::SmallButton(open.c_str())) requestLeave(app, {EditAction::Kind::Open, 0, 0, item.path});
  widgets::probeLastItem("preset.open:" + std::to_string(index));
  registerItem(open);
  if (!ok) ImGui::EndDisabled();
  ImGui::EndGroup();
  ImGui::PopID();
}

}  // namespace

std::vector<std::string> presetFiles(const std::string& sub) {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs = {fs::path("presets") / sub};
#ifdef SEEDWOOD_PRESETS_DIR
  dirs.push_back(fs::path(SEEDWOOD_PRESETS_DIR) / sub);
#endif
  std::vector<std::string> out;
  for (const fs::path& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".json") out.push_back(entry.path().lexically_normal().string());
    }
    if (!out.empty()) break;  // the first folder that has them
  }
  std::sort(out.begin(), out.end());
  return out;
}

void drawPresetBrowser(App& app) {
  PresetBrowserState& b = app.view.authoring.presets;
  if (!b.open) return;
  if (!b.scanned) scan(b);
  GalleryState& g = app.view.authoring.gallery;
  if (!g.thumbnails) g.thumbnails = std::make_shared<ThumbnailRenderer>();
  ThumbnailRenderer& thumbs = *g.thumbnails;
  for (size_t i = 0; i < b.items.size(); ++i) {  // a picture the gallery's cache let go is made again
    PresetItem& item = b.items[i];
    if (item.queued && !(b.job && b.job->item == i) && thumbs.texture(item.key) == 0) item.queued = false;
  }
  pumpThumbnails(app, b, thumbs);

  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float font = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.7f, font * 46.0f), display.y * 0.84f), ImGuiCond_Appearing);
  if (!ImGui::Begin("Presets", &b.open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  // Cells as large as the window allows with every preset visible: width for four columns, height for the rows.
  const ImGuiStyle& style = ImGui::GetStyle();
  int rows = 0;
  for (const bool forests : {false, true}) {
    const auto n = std::count_if(b.items.begin(), b.items.end(), [&](const PresetItem& p) { return p.forest == forests; });
    rows += static_cast<int>((n + kColumns - 1) / kColumns);
  }
  const float below = 3.0f * ImGui::GetFrameHeightWithSpacing();  // name, detail, buttons
  const float headers = 2.0f * (ImGui::GetTextLineHeightWithSpacing() + style.ItemSpacing.y * 2.0f);
  const float byWidth = (ImGui::GetContentRegionAvail().x - style.ItemSpacing.x * (kColumns - 1) - style.ScrollbarSize) / kColumns;
  const float byHeight = rows > 0 ? (ImGui::GetContentRegionAvail().y - headers) / static_cast<float>(rows) - below : byWidth;
  const float cell = std::floor(std::max(font * 4.0f, std::min(byWidth, byHeight)));
  const float buttons = ImGui::CalcTextSize("New species").x + ImGui::CalcTextSize("Open").x + 4.0f * style.FramePadding.x +
                        style.ItemSpacing.x;
  const float column = std::max(cell, std::min(buttons, byWidth));  // every column as wide: the grid stays straight
  for (const bool forests : {false, true}) {
    ImGui::TextDisabled(forests ? "Forests" : "Species");
    ImGui::Separator();
    int count = 0;
    for (size_t i = 0; i < b.items.size(); ++i) {
      if (b.items[i].forest != forests) continue;
      if (const int col = count++ % kColumns; col != 0) {
        ImGui::SameLine(style.WindowPadding.x + static_cast<float>(col) * (column + style.ItemSpacing.x));
      }
      drawItem(app, b.items[i], i, cell, column, thumbs);
    }
    if (count == 0) ImGui::TextDisabled("No %s presets found.", forests ? "forest" : "species");
  }
  ImGui::End();
}

void shutdownPresetBrowser(App& app) {
  PresetBrowserState& b = app.view.authoring.presets;
  if (b.job && b.job->scene.valid()) b.job->scene.wait();
  b.job.reset();
}

}  // namespace seedwood::editor
