#pragma once
/// How the user looks at the document: camera, panels, display toggles, viewport gestures. Not saved
/// in the document and not undone.
#include <cstdint>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "animation/animate_tree.h"
#include "app/authoring_state.h"
#include "app/file_browser_state.h"
#include "view/camera.h"
#include "forest/forest.h"
#include "mesh/build_mesh.h"
#include "render/render_settings.h"
#include "widgets/map_view.h"

namespace seedwood::editor {

/// What a left press in the viewport does.
enum class ViewportTool : uint8_t {
  Select,  ///< click picks a tree, drag orbits (Ctrl+drag grabs a branch)
  Grab,    ///< drag grabs the branch under the cursor
};

/// A branch held with the mouse: the cursor ray meets the plane through the grab point facing the camera.
struct GrabGesture {
  bool active = false;
  core::TreeId tree;
  core::BranchIndex branch = core::kNoBranch;
  glm::vec3 anchor{0.0f};       ///< m, point grabbed (on the branch axis when pressed)
  glm::vec3 planeNormal{0.0f};  ///< unit, towards the eye when pressed
  glm::vec3 target{0.0f};       ///< m, current cursor point on the plane
};

/// Which windows are shown (View menu).
struct PanelVisibility {
  bool outliner = true;
  bool species = true;
  bool inspector = true;
  bool map = true;
  bool timeline = true;
  bool renderSettings = false;
};

/// Where the map is: docked at the bottom of a side column, floating over the viewport, or collapsed to a
/// bar in its side column.
enum class MapPlacement : uint8_t { Docked, Floating, Collapsed };

/// The sizes the user set with the splitters and the map's placement (app/layout.cpp). 0 = the default.
struct PanelSizes {
  float leftWidth = 0;           ///< px, the Outliner / Species column
  float rightWidth = 0;          ///< px, the Inspector column
  float outlinerShare = 0.40f;   ///< of the left column's height (with the Species panel below)
  float mapShare = 0.42f;        ///< of its side column's height, docked
  MapPlacement map = MapPlacement::Docked;
  bool mapLeft = false;          ///< docked or collapsed in the left column, else the right one
  glm::vec2 floatPos{-1.0f};     ///< px, floating map's top-left (< 0: top-right corner of the viewport)
  glm::vec2 floatSize{0.0f};     ///< px, floating map's size (0: the default)
};

/// The Help menu's windows.
struct HelpWindows {
  bool shortcuts = false;       ///< the keyboard shortcut sheet
  bool about = false;
  bool gettingStarted = false;
};

/// The viewport drawn as a game would draw it: culled, with geometric and animation LOD held to a
/// triangle budget (the paper's feedback loop), for the viewport's size.
struct ViewportLod {
  bool enabled = false;
  int triangleBudget = 150000;         ///< C*, triangles per frame
  bool adaptive = false;               ///< the budget follows the frame cost to hold `targetMs` (the paper's
                                       ///< feedback loop, on time instead of triangles)
  float targetMs = 40.0f;              ///< frame cost (update + mesh + viewport; on a software renderer the whole
                                       ///< frame), ms, the adaptive budget holds
  int minBudget = 40000;               ///< adaptive budget bounds: near trees keep their twigs and small leaves
  int maxBudget = 1000000;
  bool gpuPath = true;                 ///< draw with the GPU path (docs/gpu-path.md): rest meshes uploaded when
                                       ///< their LOD changes, a palette per frame; else CPU meshing every frame
};

/// How costly the viewport image is: multisampling, and the cheap mode of software renderers.
struct ViewportQuality {
  bool softwareRenderer = false;       ///< GL_RENDERER is llvmpipe / softpipe / swrast (set at start)
  int samples = 4;                     ///< MSAA samples when still
  bool cheapWhileMoving = true;        ///< software renderer: no MSAA while anything moves (camera, wind, grab),
                                       ///< and the image at `movingScale` of the viewport's size (stretched)
  float movingScale = 0.5f;            ///< software renderer, moving: pixels per viewport pixel, per side
  int samplesUsed = 4;                 ///< what the last frame used
  float scaleUsed = 1.0f;              ///< what the last frame used
  int framesSkipped = 0;               ///< viewport images not redrawn since nothing changed (GPU path), in all
};

/// The runtime settings the viewport starts with (and Defaults restores): core's, with thinned leaves never
/// drawn longer than 24 px on screen (LodSettings::maxLeafPx, docs/model.md §2.7), so the small budgets of
/// a software renderer never show near trees with a few oversized leaves; and memory bounded by what is seen
/// (ForestMemorySettings::boundByView, docs/runtime.md "Memory"), as in a game: a tree is built when the view
/// first may see it (or, two an update, when it comes within 12 m of the view: a moving camera meets trees
/// built, as the bench's walk does), and the trees out of view are reduced to their compact state. The frames are
/// the same bytes as with every tree kept.
inline core::ForestSettings viewportForestSettings() {
  core::ForestSettings s;
  s.lod.maxLeafPx = 24.0f;
  s.memory.boundByView = true;
  s.memory.aheadMargin = 12.0f;
  return s;
}

/// Everything about the view, owned by the App.
struct ViewState {
  core::Camera camera;                 ///< live camera (the document's camera is only its initial value)
  RenderSettings render;
  core::MeshDetail detail;
  ViewportLod lod;                     ///< draw with the runtime's levels of detail instead of `detail`
  ViewportQuality quality;
  core::ForestSettings physics = viewportForestSettings();  ///< runtime settings of the Forest (integrator, LOD, ...)
  PanelVisibility panels;
  PanelSizes sizes;                    ///< splitters and the map's placement
  ViewportTool tool = ViewportTool::Select;
  bool showWinds = true;               ///< wind disks and force arrows in the viewport
  bool showTrajectories = true;
  bool showSelection = true;           ///< bounding circle of the selected tree
  float uiScale = 1.0f;                ///< font scale applied by the theme
  widgets::MapView map;
  glm::vec2 viewportOrigin{0.0f};      ///< screen px of the viewport image's top-left (last frame)
  glm::vec2 viewportSize{1.0f};        ///< px, > 0
  bool viewportHovered = false;
  GrabGesture grab;
  FileDialog fileDialog;
  HelpWindows help;
  bool orbiting = false;               ///< a left drag in the viewport that is not a grab
  float dragTravel = 0;                ///< px moved since the press: a click selects, a drag orbits
  AuthoringState authoring;            ///< authoring tools (app/authoring_state.h)
};

}  // namespace seedwood::editor
