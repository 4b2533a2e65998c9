#include "app/headless_host.h"

#include "render/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes only: the headless host maps keys like the GLFW backend
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>


#include "app/theme.h"
#include "render/image_io.h"

namespace seedwood::editor {

HeadlessHost::~HeadlessHost() {
  if (appReady_) shutdownApp(app_);
  if (backend_) ImGui_ImplOpenGL3_Shutdown();
  if (imgui_) ImGui::DestroyContext();
  context_.destroy();
}

bool HeadlessHost::create(int width, int height, std::string* error, float uiScale) {
  // Single-sampled like a GLFW window's default framebuffer; the viewport has its own multisampled target.
  if (!context_.create(width, height, error, 0)) return false;
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imgui_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.BackendPlatformName = "seedwood_headless";
  const int keys[][2] = {{ImGuiKey_Tab, GLFW_KEY_TAB},         {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},
                         {ImGuiKey_RightArrow, GLFW_KEY_RIGHT}, {ImGuiKey_UpArrow, GLFW_KEY_UP},
                         {ImGuiKey_DownArrow, GLFW_KEY_DOWN},   {ImGuiKey_Delete, GLFW_KEY_DELETE},
                         {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE}, {ImGuiKey_Space, GLFW_KEY_SPACE},
                         {ImGuiKey_Enter, GLFW_KEY_ENTER},      {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
                         {ImGuiKey_Home, GLFW_KEY_HOME},        {ImGuiKey_End, GLFW_KEY_END},
                         {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},   {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN},
                         {ImGuiKey_Insert, GLFW_KEY_INSERT},    {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER},
                         {ImGuiKey_A, GLFW_KEY_A}, {ImGuiKey_C, GLFW_KEY_C}, {ImGuiKey_V, GLFW_KEY_V},
                         {ImGuiKey_X, GLFW_KEY_X}, {ImGuiKey_Y, GLFW_KEY_Y}, {ImGuiKey_Z, GLFW_KEY_Z}};
  for (const auto& k : keys) io.KeyMap[k[0]] = k[1];
  applyTheme(uiScale);
  backend_ = ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!backend_) {
    if (error) *error = "HeadlessHost: ImGui OpenGL3 backend failed to initialise";
    return false;
  }
  appReady_ = true;
  app_.view.uiScale = uiScale;
  return initApp(app_, error);
}

void HeadlessHost::warmUp(int frames) {
  for (int i = 0; i < frames; ++i) frame({}, 0.0);
}

void HeadlessHost::frame(const HeadlessInput& input, double dt) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(context_.width()), static_cast<float>(context_.height()));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = static_cast<float>(dt > 0.0 ? dt : 1e-4);
  io.MousePos = ImVec2(input.mouse.x, input.mouse.y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = input.buttons[b];
  io.MouseWheel = input.wheel;
  io.KeyCtrl = input.ctrl;
  io.KeyShift = input.shift;
  if (lastKey_ >= 0) io.KeysDown[lastKey_] = false;
  if (input.key >= 0 && input.key < 512) io.KeysDown[input.key] = true;
  lastKey_ = input.key;
  if (script_ != nullptr) script_->injectInput(io);

  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  runAppFrame(app_, dt);
  ImGui::Render();

  context_.bindFramebuffer();
  glViewport(0, 0, context_.width(), context_.height());
  glClearColor(0.10f, 0.11f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glFinish();
  if (script_ != nullptr) {
    if (const std::string& shot = script_->screenshotRequest(); !shot.empty()) {
      std::string error;
      const bool ok = writePng(shot, context_.width(), context_.height(), readRgba(), &error);
      script_->screenshotWritten(ok, error);
    }
    script_->afterFrame(app_);
  }
}

}  // namespace seedwood::editor
