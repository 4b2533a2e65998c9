#pragma once
/// The editor's look: a dark theme with one calm accent colour, and a readable font.

namespace seedwood::editor {

/// Loads the UI font (DejaVu Sans when installed, else ImGui's default font scaled) at `scale` and sets
/// the colours and metrics. Call once after ImGui::CreateContext(), before the renderer backend builds
/// the font atlas.
void applyTheme(float scale = 1.0f);

/// The UI scale to use: `requested` (the --ui-scale flag or the setting) when > 0, else the monitor's
/// content scale (GLFW; 1 when unknown), clamped to 0.5 .. 3. Pure.
[[nodiscard]] float chooseUiScale(float requested, float monitorScale);

}  // namespace seedwood::editor
