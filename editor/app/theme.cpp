#include "app/theme.h"

#include <algorithm>
#include <filesystem>

#include <imgui.h>

namespace seedwood::editor {
namespace {

constexpr const char* kFontCandidates[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
};

ImVec4 rgb(int r, int g, int b, float a = 1.0f) { return ImVec4(r / 255.0f, g / 255.0f, b / 255.0f, a); }

}  // namespace

float chooseUiScale(float requested, float monitorScale) {
  const float scale = requested > 0.0f ? requested : monitorScale > 0.0f ? monitorScale : 1.0f;
  return std::clamp(scale, 0.5f, 3.0f);
}

void applyTheme(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  bool loaded = false;
  for (const char* path : kFontCandidates) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    ImFontConfig config;
    config.OversampleH = 2;
    config.OversampleV = 2;
    loaded = io.Fonts->AddFontFromFileTTF(path, 15.0f * scale, &config) != nullptr;
    if (loaded) break;
  }
  if (!loaded) {
    ImFontConfig config;
    config.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&config);
  }

  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  style.WindowPadding = ImVec2(10, 8);
  style.FramePadding = ImVec2(7, 4);
  style.ItemSpacing = ImVec2(8, 6);
  style.ItemInnerSpacing = ImVec2(6, 4);
  style.IndentSpacing = 14;
  style.ScrollbarSize = 12;
  style.GrabMinSize = 9;
  style.WindowBorderSize = 1;
  style.FrameBorderSize = 0;
  style.PopupBorderSize = 1;
  style.WindowRounding = 0;  // tiled panels: square corners
  style.ChildRounding = 4;
  style.FrameRounding = 4;
  style.PopupRounding = 4;
  style.ScrollbarRounding = 6;
  style.GrabRounding = 3;
  style.TabRounding = 4;
  style.WindowTitleAlign = ImVec2(0.0f, 0.5f);
  style.WindowMenuButtonPosition = ImGuiDir_None;
  style.ScaleAllSizes(scale);

  // Slate greys with a calm teal accent.
  const ImVec4 bg = rgb(30, 33, 38), panel = rgb(36, 40, 46), frame = rgb(48, 53, 61), frameHover = rgb(58, 64, 74);
  const ImVec4 accent = rgb(64, 160, 150), accentHover = rgb(84, 184, 172), accentActive = rgb(48, 136, 128);
  const ImVec4 text = rgb(222, 226, 230), textDim = rgb(128, 136, 146), border = rgb(20, 22, 25);
  ImVec4* c = style.Colors;
  c[ImGuiCol_Text] = text;
  c[ImGuiCol_TextDisabled] = textDim;
  c[ImGuiCol_WindowBg] = panel;
  c[ImGuiCol_ChildBg] = bg;
  c[ImGuiCol_PopupBg] = rgb(40, 44, 51, 0.98f);
  c[ImGuiCol_Border] = border;
  c[ImGuiCol_BorderShadow] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_FrameBg] = frame;
  c[ImGuiCol_FrameBgHovered] = frameHover;
  c[ImGuiCol_FrameBgActive] = rgb(66, 74, 86);
  c[ImGuiCol_TitleBg] = bg;
  c[ImGuiCol_TitleBgActive] = rgb(28, 31, 36);
  c[ImGuiCol_TitleBgCollapsed] = bg;
  c[ImGuiCol_MenuBarBg] = rgb(26, 29, 33);
  c[ImGuiCol_ScrollbarBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_ScrollbarGrab] = frame;
  c[ImGuiCol_ScrollbarGrabHovered] = frameHover;
  c[ImGuiCol_ScrollbarGrabActive] = accentActive;
  c[ImGuiCol_CheckMark] = accentHover;
  c[ImGuiCol_SliderGrab] = accent;
  c[ImGuiCol_SliderGrabActive] = accentHover;
  c[ImGuiCol_Button] = frame;
  c[ImGuiCol_ButtonHovered] = frameHover;
  c[ImGuiCol_ButtonActive] = accentActive;
  c[ImGuiCol_Header] = rgb(52, 58, 66);
  c[ImGuiCol_HeaderHovered] = rgb(60, 68, 78);
  c[ImGuiCol_HeaderActive] = accentActive;
  c[ImGuiCol_Separator] = rgb(52, 57, 65);
  c[ImGuiCol_SeparatorHovered] = accent;
  c[ImGuiCol_SeparatorActive] = accentHover;
  c[ImGuiCol_ResizeGrip] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_ResizeGripHovered] = accent;
  c[ImGuiCol_ResizeGripActive] = accentHover;
  c[ImGuiCol_Tab] = bg;
  c[ImGuiCol_TabHovered] = frameHover;
  c[ImGuiCol_TabActive] = panel;
  c[ImGuiCol_TabUnfocused] = bg;
  c[ImGuiCol_TabUnfocusedActive] = panel;
  c[ImGuiCol_PlotLines] = accent;
  c[ImGuiCol_PlotHistogram] = accent;
  c[ImGuiCol_TableHeaderBg] = rgb(42, 47, 54);
  c[ImGuiCol_TableBorderStrong] = border;
  c[ImGuiCol_TableBorderLight] = rgb(46, 51, 58);
  c[ImGuiCol_TableRowBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_TableRowBgAlt] = rgb(255, 255, 255, 0.025f);
  c[ImGuiCol_TextSelectedBg] = rgb(64, 160, 150, 0.35f);
  c[ImGuiCol_NavHighlight] = accent;
  c[ImGuiCol_ModalWindowDimBg] = rgb(0, 0, 0, 0.55f);
}

}  // namespace seedwood::editor
