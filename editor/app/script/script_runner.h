#pragma once
/// Runs an editor script (app/script/script.h) in a host's frame loop, the same way in the headless host
/// and in the GLFW window:
///
///   platform NewFrame → runner.injectInput(io) → ImGui::NewFrame → runAppFrame → render
///   → (runner.screenshotRequest(): the host writes its framebuffer, then screenshotWritten) → runner.afterFrame(app)
///
/// Input steps drive ImGui's io as a user would (mouse on a registered item's centre, buttons, keys,
/// text); the others act on the App between frames. The first failing step stops the script.
#include <string>
#include <vector>

#include <imgui.h>

#include "app/app.h"
#include "app/script/script.h"

namespace seedwood::editor {

/// Frames a click or drag waits for its widget to appear (a menu opening, a modal) before failing.
inline constexpr int kScriptWidgetWaitFrames = 30;

/// The editor's own state as JSON, addressed by "/editor/..." pointers in `expect` steps: path, kind,
/// dirty, selection, grab, physicalRecords, trees, triangles, undoSteps, status, modal, prompt, problems,
/// time, playing, tool, lod, repairs, browser, browserPath, browserEntries, exporting, exportProgress.
[[nodiscard]] core::Json editorStateJson(const App& app);

/// A screen point (window px, whole pixels) over a branch of depth 2 (else 1) of tree `tree` (any tree when
/// negative), nearest the viewport's centre, as the picker sees it this frame. False if none is visible.
bool branchScreenPoint(const App& app, int tree, glm::vec2& out);

class ScriptRunner {
 public:
  /// A runner of `steps`; `name` (the script file) labels messages.
  ScriptRunner(std::vector<ScriptStep> steps, std::string name);

  /// This frame's input: call after the platform backend's NewFrame and before ImGui::NewFrame.
  void injectInput(ImGuiIO& io);
  /// After the frame was drawn (and any requested screenshot written): the App-side steps and advancing.
  void afterFrame(App& app);
  /// The PNG path the host must write the frame it just rendered to, or "" (before afterFrame).
  [[nodiscard]] const std::string& screenshotRequest() const;
  /// Tells the runner whether the requested screenshot was written.
  void screenshotWritten(bool ok, const std::string& error);

  /// Every step ran (the App was asked to quit) or one failed.
  [[nodiscard]] bool done() const { return finished_ || failed_; }
  [[nodiscard]] bool failed() const { return failed_; }
  /// "SCRIPT: step N {step}: what was expected, what happened" when failed().
  [[nodiscard]] const std::string& error() const { return error_; }
  /// Index of the step running (steps.size() when finished).
  [[nodiscard]] size_t stepIndex() const { return index_; }

 private:
  void next();
  void fail(const std::string& what);
  /// Runs a step that acts on the App; returns whether the next step may run in the same frame.
  bool runAppStep(App& app, const ScriptStep& s);
  /// Resolves a scene target ("branch:N", "branch") of the current click / drag; false if it is not one.
  bool resolveSceneTarget(const App& app, const ScriptStep& s);

  std::vector<ScriptStep> steps_;
  std::string name_;
  size_t index_ = 0;
  int phase_ = 0;        ///< frames the current step has run
  int waited_ = 0;       ///< frames a click / drag has waited for its widget
  bool found_ = false;   ///< the current click / drag found its widget this frame
  bool hovered_ = false;   ///< the current click / drag has put the mouse on its target
  bool injected_ = false;  ///< a frame has started since the current step became current
  glm::vec2 start_{0.0f};
  bool mouseSet_ = false;
  glm::vec2 mouse_{0.0f};
  bool buttons_[3] = {false, false, false};
  KeyChord held_;        ///< modifiers held this frame
  int keyDown_ = -1;     ///< key held this frame (released next frame)
  int keyUp_ = -1;       ///< key to release this frame
  bool shotDone_ = false;
  std::string shotError_;
  bool finished_ = false, failed_ = false;
  std::string error_;
};

}  // namespace seedwood::editor
