#pragma once
/// The GLFW host of the editor: a window with a GL 3.3 core context and Dear ImGui (GLFW platform backend,
/// our own build of the OpenGL3 renderer backend) running App frames.
#include <string>

namespace seedwood::editor {

struct App;
class ScriptRunner;

/// How runWindow opens its window and when it stops.
struct WindowOptions {
  std::string title = "Seedwood";
  int width = 1600;                ///< window size in screen pixels
  int height = 900;
  int maxFrames = 0;               ///< > 0: close after this many frames (tests, screenshots); 0 runs until closed
  std::string screenshotPath;      ///< non-empty with maxFrames > 0: the last frame is saved there as PNG
  bool vsync = true;
  float uiScale = 0.0f;            ///< font and metrics scale of the theme; 0: the monitor's content scale
  ScriptRunner* script = nullptr;  ///< a script to run (its input after GLFW's, its screenshots from the window)
};

/// runWindow's return values.
inline constexpr int kWindowExitOk = 0;
inline constexpr int kWindowExitNoDisplay = 3;         ///< glfwInit or window creation failed: fall back to headless
inline constexpr int kWindowExitGlFailed = 4;          ///< GL loader, renderer or document initialisation failed
inline constexpr int kWindowExitScreenshotFailed = 5;  ///< frames ran, the screenshot could not be written

/// Opens the window, initialises `app` on `file` ("" = new document; a file that fails to open leaves a
/// new document and its errors in the message modal) and runs App frames until the window closes,
/// File > Quit, or maxFrames. Returns a kWindowExit* code, with the reason on stderr for failures.
/// `app` is shut down (GL objects freed) before returning.
int runWindow(const WindowOptions& options, App& app, const std::string& file);

}  // namespace seedwood::editor
