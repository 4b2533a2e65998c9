#pragma once
#include <functional>
#include <string>

#include "forest/camera.h"
#include "mesh/mesh.h"
#include "render/render_settings.h"

namespace seedwood::editor {

/// Called once per frame, between ImGui::NewFrame() and rendering (so it may draw ImGui panels), to fill
/// `outMesh` for this frame: clear() it and rebuild (capacity is kept between frames). `cam` is the live
/// camera, already moved by this frame's mouse input. Must not throw.
using FrameCallback = std::function<void(double timeSeconds, core::Camera& cam, core::Mesh& outMesh)>;

/// How runWindow opens its window and when it stops.
struct WindowOptions {
  std::string title = "Seedwood";
  int width = 1280;                ///< window size in screen pixels
  int height = 720;
  int maxFrames = 0;               ///< > 0: close after this many frames (tests); 0 runs until closed
  std::string screenshotPath;      ///< non-empty with maxFrames > 0: the last frame is saved there as PNG
  bool vsync = true;
  core::Camera camera;             ///< initial camera
  RenderSettings render;           ///< lighting of the scene
};

/// runWindow's return values.
inline constexpr int kWindowExitOk = 0;
inline constexpr int kWindowExitNoDisplay = 3;         ///< glfwInit or window creation failed: fall back to headless
inline constexpr int kWindowExitGlFailed = 4;          ///< GL loader or renderer initialisation failed
inline constexpr int kWindowExitScreenshotFailed = 5;  ///< frames ran, the screenshot could not be written

/// Opens a GLFW window (GL 3.3 core, forward-compatible) with Dear ImGui and runs the frame loop: input
/// (left-drag orbits, right/middle-drag pans, wheel zooms, unless ImGui wants the mouse), `frame`, Renderer,
/// stats overlay. Blocks until the window closes or maxFrames ran; returns a kWindowExit* code, with the
/// reason on stderr for failures.
int runWindow(const WindowOptions& options, FrameCallback frame);

}  // namespace seedwood::editor
