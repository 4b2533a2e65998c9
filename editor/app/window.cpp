#include "app/window.h"

#include <chrono>
#include <cstdio>

#include "render/gl.h"  // before GLFW: glad must be the only GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "app/camera_controls.h"
#include "render/image_io.h"
#include "render/read_framebuffer.h"
#include "render/renderer.h"

namespace seedwood::editor {
namespace {

void reportGlfwError(const char* what) {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  std::fprintf(stderr, "seedwood: %s (GLFW error 0x%x: %s)\n", what, code, description ? description : "no details");
}

/// Everything runWindow sets up, torn down in reverse order however the loop ends.
struct WindowSession {
  bool glfwReady = false;
  GLFWwindow* window = nullptr;
  bool imguiContext = false, imguiGlfw = false, imguiOpenGl = false;
  Renderer renderer;

  ~WindowSession() {
    if (window != nullptr) glfwMakeContextCurrent(window);
    renderer.shutdown();
    if (imguiOpenGl) ImGui_ImplOpenGL3_Shutdown();
    if (imguiGlfw) ImGui_ImplGlfw_Shutdown();
    if (imguiContext) ImGui::DestroyContext();
    if (window != nullptr) glfwDestroyWindow(window);
    if (glfwReady) glfwTerminate();
  }
};

/// Applies this frame's mouse input to the camera unless ImGui is using the mouse.
void handleCameraInput(const ImGuiIO& io, core::Camera& cam) {
  if (io.WantCaptureMouse) return;
  const float dx = io.MouseDelta.x, dy = io.MouseDelta.y;
  const bool moved = (dx != 0.0f || dy != 0.0f) && dx > -1e6f && dy > -1e6f;  // -FLT_MAX when the mouse is lost
  if (moved && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    orbitCamera(cam, dx, dy);
  } else if (moved && (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle))) {
    panCamera(cam, dx, dy, io.DisplaySize.y);
  }
  if (io.MouseWheel != 0.0f) zoomCamera(cam, io.MouseWheel);
}

void drawStatsOverlay(const RenderStats& stats, double meshMs, double drawMs) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(10.0f, 10.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.4f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoInputs;
  if (ImGui::Begin("##frame stats", nullptr, flags)) {
    ImGui::Text("%.0f fps  (%.2f ms)", static_cast<double>(io.Framerate),
                io.Framerate > 0.0f ? 1000.0 / static_cast<double>(io.Framerate) : 0.0);
    ImGui::Text("%zu triangles, %zu vertices", stats.triangles, stats.vertices);
    ImGui::Text("mesh %.2f ms, render %.2f ms (CPU)", meshMs, drawMs);
  }
  ImGui::End();
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runWindow(const WindowOptions& options, FrameCallback frame) {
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
  glfwWindowHint(GLFW_SAMPLES, 4);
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
  ImGui::StyleColorsDark();
  session.imguiGlfw = ImGui_ImplGlfw_InitForOpenGL(session.window, true);
  session.imguiOpenGl = session.imguiGlfw && ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!session.imguiOpenGl) {
    std::fprintf(stderr, "seedwood: cannot initialise the ImGui GLFW/OpenGL3 backends\n");
    return kWindowExitGlFailed;
  }
  std::string error;
  if (!session.renderer.init(&error)) {
    std::fprintf(stderr, "seedwood: %s\n", error.c_str());
    return kWindowExitGlFailed;
  }

  core::Camera camera = options.camera;
  core::Mesh mesh;
  double meshMs = 0.0, drawMs = 0.0;
  for (int frameIndex = 0; !glfwWindowShouldClose(session.window); ++frameIndex) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handleCameraInput(ImGui::GetIO(), camera);

    auto start = std::chrono::steady_clock::now();
    if (frame) frame(glfwGetTime(), camera, mesh);
    meshMs = millisecondsSince(start);
    drawStatsOverlay(session.renderer.stats(), meshMs, drawMs);
    ImGui::Render();

    int width = 0, height = 0;
    glfwGetFramebufferSize(session.window, &width, &height);
    start = std::chrono::steady_clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    session.renderer.draw(mesh, camera, width, height, options.render);
    drawMs = millisecondsSince(start);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    const bool lastFrame = options.maxFrames > 0 && frameIndex + 1 >= options.maxFrames;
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
