#pragma once
/// The editor application: a plain struct of single-purpose members and the free functions that run one
/// frame of it. The frame is a fixed sequence (runAppFrame): panels edit values in place → queued
/// structural edits are applied → history commits once per finished gesture → the scene cache updates
/// what changed → the viewport is rendered. Hosts (app/window.h with GLFW, app/headless_host.h with
/// OSMesa) own the GL context and ImGui backends and call runAppFrame between NewFrame and Render.
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "app/autosave.h"
#include "app/clock.h"
#include "app/document.h"
#include "app/edit_action.h"
#include "app/export_job.h"
#include "app/history.h"
#include "app/open_job.h"
#include "app/recent_files.h"
#include "app/scene_cache.h"
#include "app/selection.h"
#include "app/view_state.h"
#include "app/viewport_target.h"
#include "parallel/thread_pool.h"
#include "render/renderer.h"

namespace seedwood::editor {

/// What the user decided so far about one save (see SavePlan).
struct SaveRequest {
  std::optional<core::DocumentKind> kind;        ///< write as (default: the document's kind)
  bool dropExtras = false;                       ///< a species save may drop the trees and winds it cannot hold
  std::optional<SharedSpeciesPolicy> shared;     ///< how shared species files are treated (unset: ask)
};

/// A save waiting for the user's answer: a species document that gained trees or winds, or a forest that
/// edited species files other forests use.
struct SavePrompt {
  std::string path;        ///< where the save goes
  SaveRequest request;     ///< decided so far
  SavePlan plan;           ///< what is asked about
  bool aboutDrops = false; ///< the question is SavePlan::dropped (else SavePlan::shared)
};

/// The answers of the save prompt (message_modal.cpp's buttons, scripts and tests).
enum class SaveAnswer : uint8_t {
  SaveAsForest,     ///< choose a forest file: the species document becomes a forest document
  DropExtras,       ///< save the species file only, dropping what it cannot hold
  OverwriteShared,  ///< write the shared species files
  CopyShared,       ///< save the edited shared species as copies next to the forest
  Cancel,
};

/// The answers of the "unsaved changes" question asked before New / Open / Quit.
enum class LeaveAnswer : uint8_t {
  SaveFirst,  ///< save (asking what the save needs), then resume the New / Open / Quit
  Discard,    ///< leave without saving
  Cancel,     ///< stay
};

/// Messages to the user: a modal (failed open/save) and a transient status line.
struct Messages {
  std::string modalTitle;  ///< non-empty: the modal is open
  std::string modalText;
  std::string status;      ///< shown in the status bar until kStatusSeconds after it was last changed
  std::string statusSeen;  ///< `status` when its age started
  double statusAge = 0;    ///< s the status has been shown (frame time)
  std::optional<EditAction> confirmDiscard;  ///< New / Open / Quit waiting for "discard unsaved changes?"
  std::optional<SavePrompt> savePrompt;      ///< a save waiting for an answer
  std::optional<EditAction> afterSave;       ///< "Save first": the New / Open / Quit to resume once saved
};

/// How long a status message stays in the status bar (s).
inline constexpr double kStatusSeconds = 8.0;

/// Wall-clock cost of the frames, for the status bar and `seedwood edit --bench-json`.
struct FrameStats {
  double frameMs = 0;      ///< wall time from the previous runAppFrame start to this one's
  double shownMs = 0;      ///< smoothed frameMs, as the status bar shows it
  double updateMs = 0;     ///< the forest's update: animation, culling, LOD selection
  double meshMs = 0;       ///< building this frame's mesh
  double viewportMs = 0;   ///< the viewport image: upload + GL (finished when `finishGl`)
  bool finishGl = false;   ///< glFinish after the viewport so viewportMs holds its GL work (benchmarks)
  double lastStart = -1;   ///< s, steady clock at the last frame's start
};

/// Frames the UI needs before it is complete (hosts run them before a `--frames N` count): ImGui sizes
/// tables and auto-fitting windows from the frame before, and the viewport's image is drawn after the panel
/// that shows it.
inline constexpr int kWarmUpFrames = 2;

/// Threads the editor's forest runs on: the machine's, at most 8 (the rest for the renderer and the system).
[[nodiscard]] unsigned editorThreads();

/// The editor. Members are independent; functions below take the App and do one thing each.
struct App {
  Document document;
  History history;
  Selection selection;
  ViewState view;
  Clock clock;
  SceneCache scene;
  /// The threads the scene's Forest and GPU path run on (useJobSystem each frame: an adopted scene gets them too).
  std::unique_ptr<core::ThreadPool> jobs = std::make_unique<core::ThreadPool>(editorThreads());
  Renderer renderer;
  ViewportTarget viewport;
  EditQueue actions;   ///< structural edits of this frame, applied after the panels
  Messages messages;
  FrameStats stats;
  bool quit = false;   ///< File > Quit was chosen; the host closes
  bool pendingCommit = false;  ///< some panel finished a gesture this frame
  uint32_t drawnGpuEpoch = 0;  ///< scene.gpuEpoch the renderer's rest meshes belong to
  bool backgroundOpen = false;     ///< File > Open reads and builds off the UI thread (the window sets it)
  Autosave autosave;               ///< recovery files of unsaved work (app/autosave.h)
  RecentFiles recent;              ///< File > Open Recent (app/recent_files.h); the window persists it
  std::unique_ptr<OpenJob> opening;  ///< a document being opened in the background
  std::unique_ptr<ExportJob> exporting;  ///< an export running in the background (app/export_job.h)
  /// Quit was chosen while an export ran: the editor quits once it is written (or cancelled), not before.
  bool quitAfterExport = false;
  /// Numbers of the document out of their file ranges (core::forestValueProblems, a file opened for repair),
  /// this frame: marked red in the Inspector, refusing the save; `runnable` is what the scene runs meanwhile.
  std::vector<core::LoadError> forestProblems;
  core::ForestDesc runnable;
  /// The document as last accepted by the memory limit of forest files (core::kMaxForestBytes, what opening one
  /// checks) and its estimate: an edit taking the forest over the limit, or further over, goes back to it.
  struct WithinMemoryLimit {
    core::ForestDesc forest;
    double bytes = 0;
  };
  std::optional<WithinMemoryLimit> withinMemoryLimit;
  /// What the viewport texture shows (GPU path): when this frame's would be the same, it is not redrawn.
  struct ViewportImageKey {
    core::Camera camera;
    int width = 0, height = 0, samples = 0;
    RenderSettings render;
    std::vector<LineVertex> lines;
    std::vector<uint32_t> trees;  ///< (tree, rest version) pairs
    std::vector<core::PaletteEntry> palette;
    uint32_t epoch = 0;
    bool valid = false;
  } shownImage;
};

/// Initialises `app` on a new document and creates its GL objects. Needs a current GL 3.3 context and an
/// ImGui context. Returns false with `*error` set when the renderer cannot be created.
[[nodiscard]] bool initApp(App& app, std::string* error);
/// The interactive defaults of the editor command: levels of detail on, the budget adapting to hold the
/// frame-time target (40 ms on a software renderer, 16 ms otherwise), the shadow map at 1024 on software.
void useInteractiveDefaults(App& app);
/// Frees GL objects; the context must be current.
void shutdownApp(App& app);

/// Runs one frame: UI, actions, history, scene, viewport rendering. Between ImGui::NewFrame() and
/// ImGui::Render(); `realDt` is the wall time since the last frame (s).
void runAppFrame(App& app, double realDt);

/// Queues `action` (New, Open or Quit), first asking to discard unsaved changes when the document is dirty.
void requestLeave(App& app, EditAction action);
/// Replaces the document with `path`; on failure keeps the current one and opens the error modal.
bool openInApp(App& app, const std::string& path);
/// Opens `path` as openInApp does, off the UI thread when `app.backgroundOpen`: the frames go on with a
/// progress bar and Cancel (the current document stays until the new one is built). Replaces a pending one.
void startOpen(App& app, const std::string& path);
/// Restores the offered recovery `i` (app.autosave.offered) as the document (dirty until saved), or removes
/// its file. No-op for an index out of range.
void restoreRecovery(App& app, size_t i);
void discardRecovery(App& app, size_t i);
/// The window title: "Seedwood - NAME" with " *" while there are unsaved changes. Pure.
[[nodiscard]] std::string windowTitle(const App& app);
/// Takes the result of a finished background open (runAppFrame calls it at the start of every frame):
/// adopts the document, or shows why it failed, or says it was cancelled. Returns whether one finished.
bool finishOpen(App& app);
/// Saves to `path` ("" = the document's path; untitled: opens the Save As dialog). When the save needs a
/// decision (planSave) it opens the save prompt and returns false; answerSavePrompt continues it. On
/// failure opens the error modal. After a successful save, a pending Messages::afterSave is queued.
bool saveFromApp(App& app, const std::string& path, const SaveRequest& request = {});
/// Answers the open "unsaved changes" question (no-op when none is open).
void answerLeavePrompt(App& app, LeaveAnswer answer);
/// Answers the open save prompt (no-op when none is open).
void answerSavePrompt(App& app, SaveAnswer answer);
/// Records one undo step if the document changed since the last one (the frame does this itself).
void commitEdit(App& app);
/// Undo / redo the last step.
void undoEdit(App& app);
void redoEdit(App& app);

/// Picks the branch under viewport pixel `px` (origin top-left of the viewport image) and grabs it.
/// False if nothing is under the cursor.
bool beginGrab(App& app, glm::vec2 px);
/// Moves the held branch's target to where the cursor ray meets the grab plane.
void dragGrab(App& app, glm::vec2 px);
/// Screen pixel (window coordinates) of the world point `p` as seen in the viewport, or false when it is
/// behind the camera. Pure.
[[nodiscard]] bool projectToScreen(const App& app, glm::vec3 p, glm::vec2& out);
/// Lets go: the tree settles and returns to procedural animation, freeing its physical records.
void endGrab(App& app);

}  // namespace seedwood::editor
