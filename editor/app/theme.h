#pragma once
/// The editor's look: a dark theme with one calm accent colour, and a readable font.

namespace seedwood::editor {

/// Loads the UI font (DejaVu Sans when installed, else ImGui's default font scaled) at `scale` and sets
/// the colours and metrics. Call once after ImGui::CreateContext(), before the renderer backend builds
/// the font atlas.
void applyTheme(float scale = 1.0f);

}  // namespace seedwood::editor
