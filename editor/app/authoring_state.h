#pragma once
/// View state of the authoring tools (species locks, gallery, map tools, overlays, plots): not saved in
/// the document and not undone. One member of ViewState.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "app/authoring_edit.h"
#include "app/plots_window.h"
#include "app/viewport_wind.h"
#include "app/walk_mode.h"
#include "widgets/species_panel.h"

namespace seedwood::editor {

class ThumbnailRenderer;

/// One picture of the variation gallery: the tree it shows and the one its texture holds.
struct GalleryCell {
  uint32_t seed = 0;     ///< the tree's seed
  float value = 0;       ///< parameter mode: the stepped parameter's value
  uint64_t key = 0;      ///< thumbnailKey of what the cell should show
  uint64_t shown = 0;    ///< thumbnailKey of what its texture holds (0: nothing yet)
  bool invalid = false;  ///< the stepped species does not validate (e.g. too many branches): nothing drawn
};

/// The variation gallery (app/variation_gallery.h): a grid of the selected species, with different seeds
/// or with one parameter stepped across its soft range.
struct GalleryState {
  enum class Mode : uint8_t { Seeds, Parameter };
  bool open = false;
  Mode mode = Mode::Seeds;
  uint32_t page = 0;                         ///< which fresh seeds are shown ("More seeds")
  std::string parameter = "/trunk/length";   ///< parameter mode: pointer of the stepped number
  std::vector<GalleryCell> cells;
  uint32_t rendersPerFrame = 1;              ///< thumbnails drawn per frame at most: the UI never stalls
  std::shared_ptr<ThumbnailRenderer> thumbnails;  ///< created on first use (GL objects)
};

struct PresetJob;

/// One shipped preset in the preset browser.
struct PresetItem {
  std::string path;
  bool forest = false;   ///< a forest file, else a species file
  std::string name;      ///< its display name
  std::string detail;    ///< "12 trees, 6 species" or "108 B seed"
  std::string error;     ///< non-empty: it did not load (shown instead of a picture)
  uint64_t key = 0;      ///< its thumbnail's key
  bool queued = false;   ///< its thumbnail is being made or was
};

/// The preset browser (app/preset_browser.h): the shipped species and forests with thumbnails.
struct PresetBrowserState {
  bool open = false;
  bool scanned = false;              ///< the preset folders were read
  std::vector<PresetItem> items;     ///< species first, then forests, by path
  std::shared_ptr<PresetJob> job;    ///< the thumbnail being made on a worker thread
};

/// Everything the authoring panels and tools remember between frames.
struct AuthoringState {
  widgets::SpeciesPanelState speciesPanel;  ///< locks and the randomize counter of the Species panel
  std::vector<AuthoringEdit> edits;         ///< queued this frame, applied after the panels (applyAuthoringEdits)
  ScatterRequest scatter;                   ///< the Scatter tools' settings (region and species set per use)
  uint32_t scatterCount = 0;                ///< scatters so far: each draws from the next scatter seed
  GalleryState gallery;                     ///< the variation gallery window
  PresetBrowserState presets;               ///< the preset browser window
  bool showBranchModes = false;             ///< the branch-mode overlay (app/branch_mode_overlay.h)
  std::array<int, 4> branchModeCounts{};    ///< what the overlay counted last frame: physical, blending, procedural, fixed
  bool showStiffness = false;               ///< the stiffness overlay (app/stiffness_overlay.h); one overlay at a time
  std::array<float, 2> stiffnessRange{};    ///< what it showed last frame: softest and stiffest k, N·m/rad
  PlotsState plots;                         ///< the Plots window (app/plots_window.h)
  WalkState walk;                           ///< walk mode: the first-person player (app/walk_mode.h)
  ViewportWindState viewportWind;           ///< the viewport's wind labels and disk handles (app/viewport_wind.h)
};

}  // namespace seedwood::editor
