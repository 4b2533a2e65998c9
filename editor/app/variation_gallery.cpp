#include "app/variation_gallery.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "app/script/item_registry.h"
#include "app/script/tracked_items.h"
#include "app/thumbnail_renderer.h"
#include "math/rng.h"
#include "species/validate_species.h"
#include "widgets/map_view.h"
#include "widgets/param_steps.h"
#include "widgets/ui_probe.h"

namespace seedwood::editor {
namespace {

constexpr uint64_t kGallerySeedRoot = 0x6A11E27ull;

/// The tree a gallery seed goes to and whose seed the parameter mode uses: the selected tree when it is of
/// the species, else the species' first tree; nullptr when it has none.
const core::TreeInstance* galleryTree(const App& app, uint32_t species) {
  const core::ForestDesc& f = app.document.forest;
  if (app.selection.kind == Selection::Kind::Tree && app.selection.index < f.trees.size() &&
      f.trees[app.selection.index].species == species) {
    return &f.trees[app.selection.index];
  }
  for (const core::TreeInstance& t : f.trees) {
    if (t.species == species) return &t;
  }
  return nullptr;
}

/// The cells the gallery should show now (keys of what they should hold), keeping what textures hold.
void updateCells(GalleryState& g, const core::SpeciesParams& species, uint32_t treeSeed) {
  g.cells.resize(kGalleryCells);
  if (g.mode == GalleryState::Mode::Seeds) {
    const std::vector<uint32_t> seeds = gallerySeeds(species, g.page);
    for (int i = 0; i < kGalleryCells; ++i) {
      GalleryCell& c = g.cells[static_cast<size_t>(i)];
      c.seed = seeds[static_cast<size_t>(i)];
      c.key = thumbnailKey(species, c.seed);
    }
    return;
  }
  const std::vector<widgets::SteppableParam> params = widgets::steppableParams(species);
  const auto it = std::find_if(params.begin(), params.end(), [&](const auto& p) { return p.pointer == g.parameter; });
  if (it == params.end()) g.parameter = params.empty() ? std::string() : params.front().pointer;
  const core::FieldInfo info = it != params.end() ? it->info : params.empty() ? core::FieldInfo{} : params.front().info;
  for (int i = 0; i < kGalleryCells; ++i) {
    GalleryCell& c = g.cells[static_cast<size_t>(i)];
    c.seed = treeSeed;
    c.value = widgets::stepValue(info, i, kGalleryCells);
    core::SpeciesParams stepped = species;
    (void)widgets::setParamValue(stepped, g.parameter, c.value);
    c.key = thumbnailKey(stepped, c.seed);
  }
}

/// Renders the first cells whose picture is not cached (at most rendersPerFrame); a cell shows its new picture
/// as soon as it is ready and its old one until then. Returns how many are still waiting.
int renderStale(App& app, GalleryState& g, const core::SpeciesParams& species) {
  if (!g.thumbnails) g.thumbnails = std::make_shared<ThumbnailRenderer>();
  int budget = static_cast<int>(g.rendersPerFrame), stale = 0;
  for (GalleryCell& c : g.cells) {
    core::SpeciesParams p = species;
    if (g.mode == GalleryState::Mode::Parameter) (void)widgets::setParamValue(p, g.parameter, c.value);
    if (c.shown == c.key && (c.invalid || g.thumbnails->texture(c.key) != 0)) continue;
    c.invalid = !core::validateSpecies(p).empty();
    if (c.invalid || g.thumbnails->texture(c.key) != 0) {  // not drawable (the cell says so), or cached
      c.shown = c.key;
      continue;
    }
    if (budget <= 0) {
      ++stale;
      continue;
    }
    --budget;
    std::string error;
    if (!g.thumbnails->render(p, c.seed, &error)) {
      app.messages.status = "Gallery: " + error;
      g.open = false;
      return 0;
    }
    c.shown = c.key;
  }
  return stale;
}

/// A five-pointed star centred at `c`, outer radius `r`: filled (curated) or outlined.
void drawStar(ImDrawList* dl, ImVec2 c, float r, bool filled, ImU32 color) {
  ImVec2 pts[10];
  for (int i = 0; i < 10; ++i) {
    const float a = -1.5707963f + static_cast<float>(i) * 0.62831853f;
    const float rr = i % 2 == 0 ? r : r * 0.45f;
    pts[i] = ImVec2(c.x + rr * std::cos(a), c.y + rr * std::sin(a));
  }
  if (filled) {
    for (int i = 0; i < 10; i += 2) dl->AddTriangleFilled(pts[(i + 9) % 10], pts[i], pts[i + 1], color);
    ImVec2 inner[5];
    for (int i = 0; i < 5; ++i) inner[i] = pts[2 * i + 1];
    dl->AddConvexPolyFilled(inner, 5, color);
  } else {
    dl->AddPolyline(pts, 10, color, ImDrawFlags_Closed, 1.5f);
  }
}

bool isCurated(const core::SpeciesParams& s, uint32_t seed) {
  return std::find(s.curatedSeeds.begin(), s.curatedSeeds.end(), seed) != s.curatedSeeds.end();
}

}  // namespace

std::vector<uint32_t> gallerySeeds(const core::SpeciesParams& species, uint32_t page) {
  std::vector<uint32_t> seeds(species.curatedSeeds.begin(),
                              species.curatedSeeds.begin() +
                                  static_cast<std::ptrdiff_t>(std::min<size_t>(species.curatedSeeds.size(), kGalleryCells)));
  for (uint64_t k = 0; seeds.size() < static_cast<size_t>(kGalleryCells); ++k) {
    const auto seed = static_cast<uint32_t>(1 + core::deriveSeed(kGallerySeedRoot + page, k) % 999999u);
    if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
  }
  return seeds;
}

widgets::EditResult drawVariationGallery(App& app) {
  widgets::EditResult result;
  GalleryState& g = app.view.authoring.gallery;
  if (!g.open) return result;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float font = ImGui::GetFontSize();
  {  // First use: as tall as the central area, as wide as four square cells of that height need.
    const ImGuiStyle& st = ImGui::GetStyle();
    const float height = display.y * 0.86f;
    const float label = font + st.FramePadding.y * 2.0f;
    const float cell = std::max(font * 4.0f, (height - font * 7.0f) / 4.0f - label - st.ItemSpacing.y * 2.0f);
    const float width = std::min(display.x * 0.6f, 4.0f * cell + 3.0f * st.ItemSpacing.x + 2.0f * st.WindowPadding.x + 4.0f);
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.24f, display.y * 0.07f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
  }
  if (!ImGui::Begin("Variation gallery", &g.open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return result;
  }
  core::ForestDesc& f = app.document.forest;
  const uint32_t index = app.selection.species;
  if (index >= f.species.size()) {
    ImGui::TextDisabled("No species in this forest.");
    ImGui::End();
    return result;
  }
  core::SpeciesParams& species = f.species[index].params;
  const core::TreeInstance* tree = galleryTree(app, index);
  const uint32_t treeSeed = tree ? tree->seed : 1u;

  // Header: the species, the mode, and the mode's controls.
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(widgets::speciesColor(index)), "%s", species.name.c_str());
  ImGui::SameLine();
  int mode = static_cast<int>(g.mode);
  ImGui::RadioButton("Seeds", &mode, 0);
  widgets::probeLastItem("gallery.mode.seeds");
  ImGui::SameLine();
  ImGui::RadioButton("Parameter", &mode, 1);
  widgets::probeLastItem("gallery.mode.parameter");
  registerItem("Parameter");
  g.mode = static_cast<GalleryState::Mode>(mode);
  if (g.mode == GalleryState::Mode::Seeds) {
    ImGui::SameLine();
    if (ImGui::Button("More seeds")) ++g.page;
    widgets::probeLastItem("gallery.more");
    registerItem("More seeds");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show 16 other seeds (the curated ones stay first).");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Click a tree to give its seed to %s; star it to keep it (%zu/%zu curated).",
                       tree ? "the selected tree" : "a new tree", species.curatedSeeds.size(), core::kMaxCuratedSeeds);
    ImGui::PopStyleColor();
  } else {
    const std::vector<widgets::SteppableParam> params = widgets::steppableParams(species);
    std::string current = g.parameter;
    for (const auto& p : params) {
      if (p.pointer == g.parameter) current = p.label;
    }
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##parameter", current.c_str(), ImGuiComboFlags_HeightLargest)) {
      for (const auto& p : params) {
        if (tracked::Selectable(p.label.c_str(), p.pointer == g.parameter)) g.parameter = p.pointer;
      }
      ImGui::EndCombo();
    }
    widgets::probeLastItem("gallery.parameter");
    registerItem("##parameter");
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("Seed %u, this parameter stepped across its slider range; click one to use that value.", treeSeed);
    ImGui::PopStyleColor();
  }

  updateCells(g, species, treeSeed);
  const int stale = renderStale(app, g, species);
  if (!g.open) {
    ImGui::End();
    return result;
  }

  // The grid.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float avail = ImGui::GetContentRegionAvail().x;
  const float labelH = ImGui::GetFrameHeight();
  const float byWidth = (avail - style.ItemSpacing.x * (kGalleryColumns - 1)) / kGalleryColumns;
  const float byHeight = (ImGui::GetContentRegionAvail().y - labelH * 1.2f) / (kGalleryCells / kGalleryColumns) - labelH -
                         style.ItemSpacing.y * 2.0f;
  const float cell = std::floor(std::max(font * 4.0f, std::min(byWidth, byHeight)));
  const std::optional<float> currentValue = widgets::paramValue(species, g.parameter);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (int i = 0; i < kGalleryCells; ++i) {
    GalleryCell& c = g.cells[static_cast<size_t>(i)];
    ImGui::PushID(i);
    if (i % kGalleryColumns != 0) ImGui::SameLine();
    ImGui::BeginGroup();
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 p1(p0.x + cell, p0.y + cell);
    const bool picked = ImGui::InvisibleButton("##thumb", ImVec2(cell, cell));
    widgets::probeLastItem("gallery:" + std::to_string(i));
    registerItem("##gallery" + std::to_string(i));
    const bool hovered = ImGui::IsItemHovered();
    if (const unsigned tex = c.shown != 0 && !c.invalid ? g.thumbnails->texture(c.shown) : 0u) {
      dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), p0, p1, ImVec2(0, 1), ImVec2(1, 0),
                   c.shown == c.key ? IM_COL32_WHITE : IM_COL32(255, 255, 255, 110));
    } else {
      dl->AddRectFilled(p0, p1, IM_COL32(40, 44, 48, 255), 3.0f);
    }
    if (c.invalid || c.shown != c.key) {
      const char* wait = c.invalid ? "invalid" : "...";
      const ImVec2 ts = ImGui::CalcTextSize(wait);
      dl->AddText(ImVec2(p0.x + (cell - ts.x) * 0.5f, p0.y + (cell - ts.y) * 0.5f), IM_COL32(230, 230, 230, 255), wait);
    }
    const bool current = g.mode == GalleryState::Mode::Seeds ? (tree && tree->seed == c.seed)
                                                             : (currentValue && *currentValue == c.value);
    if (current || hovered) {
      dl->AddRect(p0, p1, current ? IM_COL32(250, 205, 80, 255) : IM_COL32(200, 220, 255, 200), 3.0f, 0, current ? 3.0f : 1.5f);
    }
    if (hovered) {
      if (g.mode == GalleryState::Mode::Seeds) ImGui::SetTooltip("Seed %u: click to use it", c.seed);
      else ImGui::SetTooltip("%g: click to use this value", static_cast<double>(c.value));
    }

    // Label line: the seed (or value) and, for seeds, the star.
    char label[48];
    if (g.mode == GalleryState::Mode::Seeds) std::snprintf(label, sizeof label, "%u", c.seed);
    else std::snprintf(label, sizeof label, "%g", static_cast<double>(c.value));
    ImGui::AlignTextToFramePadding();
    ImGui::TextDisabled("%s", label);
    if (g.mode == GalleryState::Mode::Seeds) {
      ImGui::SameLine(cell - labelH + style.FramePadding.x * 0.0f);
      const ImVec2 s0 = ImGui::GetCursorScreenPos();
      const bool starClicked = ImGui::InvisibleButton("##star", ImVec2(labelH, labelH));
      widgets::probeLastItem("gallery.star:" + std::to_string(i));
      registerItem("##star" + std::to_string(i));
      const bool curated = isCurated(species, c.seed);
      const bool starHovered = ImGui::IsItemHovered();
      drawStar(dl, ImVec2(s0.x + labelH * 0.5f, s0.y + labelH * 0.5f), labelH * 0.38f, curated,
               curated ? IM_COL32(250, 205, 80, 255) : starHovered ? IM_COL32(250, 225, 150, 255) : IM_COL32(150, 150, 150, 255));
      if (starHovered) {
        ImGui::SetTooltip(curated ? "In the curated seed list: click to remove it"
                                  : "Keep this seed in the species' curated seed list (saved with the species)");
      }
      if (starClicked) {
        if (curated) {
          species.curatedSeeds.erase(std::find(species.curatedSeeds.begin(), species.curatedSeeds.end(), c.seed));
          app.messages.status = "Seed " + std::to_string(c.seed) + " removed from the curated list";
          result |= widgets::EditResult{true, true};
        } else if (species.curatedSeeds.size() >= core::kMaxCuratedSeeds) {
          app.messages.status = "The curated list is full (" + std::to_string(core::kMaxCuratedSeeds) + " seeds): unstar one first";
        } else {
          species.curatedSeeds.push_back(c.seed);
          app.messages.status = "Seed " + std::to_string(c.seed) + " kept in the curated list";
          result |= widgets::EditResult{true, true};
        }
      }
    }
    ImGui::EndGroup();
    ImGui::PopID();

    if (picked && g.mode == GalleryState::Mode::Seeds) {
      app.view.authoring.edits.push_back({AuthoringEdit::Kind::UseSeed, index, c.seed, {}, {}, {}, {}});
    } else if (picked && widgets::setParamValue(species, g.parameter, c.value)) {
      app.messages.status = "Set " + g.parameter + " to " + std::to_string(c.value);
      result |= widgets::EditResult{true, true};
    }
  }
  if (stale > 0) {  // one picture a frame on the UI thread; closing the window stops the rest
    const std::string left = "Rendering " + std::to_string(stale) + " more... (close to stop)";
    const float total = static_cast<float>(g.cells.size());
    ImGui::ProgressBar(total > 0 ? 1.0f - static_cast<float>(stale) / total : 1.0f, ImVec2(-1, 0), left.c_str());
  }
  ImGui::End();
  return result;
}

void shutdownVariationGallery(App& app) { app.view.authoring.gallery.thumbnails.reset(); }

}  // namespace seedwood::editor
