#include "app/window.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "render/gl.h"  // before GLFW: glad must be the only GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "app/app.h"
#include "app/recent_files.h"
#include "app/script/script_runner.h"
#include "app/theme.h"
#include "render/image_io.h"
#include "render/read_framebuffer.h"

namespace seedwood::editor {
namespace {

void reportGlfwError(const char* what) {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  std::fprintf(stderr, "seedwood: %s (GLFW error 0x%x: %s)\n", what, code, description ? description : "no details");
}

/// Everything runWindow sets up, torn down in reverse order however the loop ends.
struct WindowSession {
  App* app = nullptr;
  bool glfwReady = false;
  GLFWwindow* window = nullptr;
  bool imguiContext = false, imguiGlfw = false, imguiOpenGl = false;

  ~WindowSession() {
    if (window != nullptr) glfwMakeContextCurrent(window);
    if (app != nullptr) shutdownApp(*app);
    if (imguiOpenGl) ImGui_ImplOpenGL3_Shutdown();
    if (imguiGlfw) ImGui_ImplGlfw_Shutdown();
    if (imguiContext) ImGui::DestroyContext();
    if (window != nullptr) glfwDestroyWindow(window);
    if (glfwReady) glfwTerminate();
  }
};

}  // namespace

int runWindow(const WindowOptions& options, App& app, const std::string& file) {
  WindowSession session;
  if (glfwInit() != GLFW_TRUE) {
    reportGlfwError("no display: glfwInit failed");
    return kWindowExitNoDisplay;
  }
  session.glfwReady = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  session.window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (session.window == nullptr) {
    reportGlfwError("no display: cannot create a GL 3.3 core window");
    return kWindowExitNoDisplay;
  }
  glfwMakeContextCurrent(session.window);
  glfwSwapInterval(options.vsync ? 1 : 0);
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) == 0 || !GLAD_GL_VERSION_3_3) {
    std::fprintf(stderr, "seedwood: cannot load OpenGL 3.3 functions in the window\n");
    return kWindowExitGlFailed;
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  session.imguiContext = true;
  ImGui::GetIO().IniFilename = nullptr;  // layout lives in ViewState, not in a stray imgui.ini
  float monitorX = 1.0f, monitorY = 1.0f;
  glfwGetWindowContentScale(session.window, &monitorX, &monitorY);  // HiDPI monitors: 1.5, 2, ...
  app.view.uiScale = chooseUiScale(options.uiScale, std::max(monitorX, monitorY));
  applyTheme(app.view.uiScale);
  session.imguiGlfw = ImGui_ImplGlfw_InitForOpenGL(session.window, true);
  session.imguiOpenGl = session.imguiGlfw && ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!session.imguiOpenGl) {
    std::fprintf(stderr, "seedwood: cannot initialise the ImGui GLFW/OpenGL3 backends\n");
    return kWindowExitGlFailed;
  }

  session.app = &app;
  std::string error;
  if (!initApp(app, &error)) {
    std::fprintf(stderr, "seedwood: %s\n", error.c_str());
    return kWindowExitGlFailed;
  }
  // A large forest opens in the background with a progress bar; scripts start on the loaded document.
  app.backgroundOpen = options.script == nullptr;
  app.autosave.enabled = true;
  if (options.script == nullptr) findRecoveries(app.autosave);
  // Recent files persist in the user's state folder; scripts (tests) only where SEEDWOOD_STATE_DIR points.
  if (options.script == nullptr || std::getenv("SEEDWOOD_STATE_DIR") != nullptr) {
    app.recent = loadRecentFiles(defaultRecentFilesPath());
  }  // offered in a modal (message_modal.cpp)
  if (!file.empty()) startOpen(app, file);  // a failure shows in the modal, over a new document

  double last = glfwGetTime();
  std::string shownTitle = options.title;
  for (int frameIndex = 0; !app.quit; ++frameIndex) {
    glfwPollEvents();
    if (glfwWindowShouldClose(session.window)) {  // the close button asks like File > Quit
      glfwSetWindowShouldClose(session.window, GLFW_FALSE);
      requestLeave(app, {EditAction::Kind::Quit, 0, 0, {}});
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (options.script != nullptr) options.script->injectInput(ImGui::GetIO());
    ImGui::NewFrame();
    const double now = glfwGetTime();
    // The first frames lay the UI out without advancing time (kWarmUpFrames); --frames
    // counts the frames after them, so a `--frames 1` screenshot is complete.
    const bool warmUp = frameIndex < kWarmUpFrames && options.maxFrames > 0;
    runAppFrame(app, warmUp ? 0.0 : now - last);
    last = now;
    if (const std::string title = windowTitle(app); title != shownTitle) {
      glfwSetWindowTitle(session.window, title.c_str());
      shownTitle = title;
    }
    ImGui::Render();

    int width = 0, height = 0;
    glfwGetFramebufferSize(session.window, &width, &height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(0.10f, 0.11f, 0.13f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (options.script != nullptr) {
      if (const std::string& shot = options.script->screenshotRequest(); !shot.empty()) {
        const std::vector<uint8_t> rgba = readFramebufferRgba(0, width, height);
        options.script->screenshotWritten(writePng(shot, width, height, rgba, &error), error);
      }
      options.script->afterFrame(app);
    }
    const bool lastFrame = (options.maxFrames > 0 && frameIndex + 1 >= options.maxFrames + kWarmUpFrames) ||
                           (options.script != nullptr && options.script->done());
    if (lastFrame && !options.screenshotPath.empty()) {
      const std::vector<uint8_t> rgba = readFramebufferRgba(0, width, height);
      if (!writePng(options.screenshotPath, width, height, rgba, &error)) {
        std::fprintf(stderr, "seedwood: screenshot failed: %s\n", error.c_str());
        return kWindowExitScreenshotFailed;
      }
    }
    glfwSwapBuffers(session.window);
    if (lastFrame) break;
  }
  return kWindowExitOk;
}

}  // namespace seedwood::editor
