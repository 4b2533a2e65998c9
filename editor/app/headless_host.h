#pragma once
/// A host for the App without a window: an OSMesa GL 3.3 core context, Dear ImGui with our OpenGL3
/// backend and no platform backend, and input given per frame. For tests and headless screenshots; the
/// App runs exactly the frame it runs in a window.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "app/app.h"
#include "app/script/script_runner.h"
#include "render/offscreen_context.h"

namespace seedwood::editor {

/// The input of one headless frame: mouse in screen pixels, buttons, wheel, modifiers, one key press.
struct HeadlessInput {
  glm::vec2 mouse{-1e7f, -1e7f};  ///< px from the top-left; far away = no mouse
  bool buttons[3] = {false, false, false};  ///< left, right, middle held this frame
  float wheel = 0;
  bool ctrl = false, shift = false;
  int key = -1;                   ///< a GLFW key code pressed this frame (letters are ASCII capitals), or -1
};

/// An App on an offscreen context. Owns both; destroys the App's GL objects before the context.
class HeadlessHost {
 public:
  HeadlessHost() = default;
  HeadlessHost(const HeadlessHost&) = delete;
  HeadlessHost& operator=(const HeadlessHost&) = delete;
  ~HeadlessHost();

  /// Creates a width x height context, the ImGui context (theme at `uiScale`) and the App on a new document.
  /// Returns false with `*error` set on failure.
  [[nodiscard]] bool create(int width, int height, std::string* error, float uiScale = 1.0f);
  /// Runs one App frame with `input`, `dt` seconds after the previous one, and draws the UI.
  void frame(const HeadlessInput& input = {}, double dt = 1.0 / 60.0);
  /// Frames that lay the UI out without advancing time (tables size their columns, the viewport gets its
  /// first image): what a `--frames 1` screenshot needs before its frame.
  void warmUp(int frames = kWarmUpFrames);
  /// The last frame, RGBA8, rows top-down.
  [[nodiscard]] std::vector<uint8_t> readRgba() const { return context_.readRgba(); }
  [[nodiscard]] int width() const { return context_.width(); }
  [[nodiscard]] int height() const { return context_.height(); }
  [[nodiscard]] App& app() { return app_; }
  /// Runs `script` in the frames that follow (nullptr: none): its input after this host's own, its
  /// screenshots from this host's framebuffer. Not owned.
  void setScript(ScriptRunner* script) { script_ = script; }

 private:
  OffscreenContext context_;
  App app_;
  bool imgui_ = false, backend_ = false, appReady_ = false;
  int lastKey_ = -1;
  ScriptRunner* script_ = nullptr;
};

}  // namespace seedwood::editor
