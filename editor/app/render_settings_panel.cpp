#include <imgui.h>
#include <glm/geometric.hpp>

#include "app/panels.h"

namespace seedwood::editor {

void drawRenderSettings(App& app) {
  RenderSettings& s = app.view.render;
  core::MeshDetail& d = app.view.detail;
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 22.0f, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(app.view.viewportOrigin.x + 12.0f, app.view.viewportOrigin.y + 12.0f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Render settings", &app.view.panels.renderSettings, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.0f);
    ImGui::SliderFloat("Exposure", &s.exposure, 0.1f, 4.0f, "%.2f");
    ImGui::SliderFloat("Sun intensity", &s.sunIntensity, 0.0f, 8.0f, "%.2f");
    if (ImGui::SliderFloat3("Sun direction", &s.sunDirection.x, -1.0f, 1.0f, "%.2f")) {
      if (glm::length(s.sunDirection) < 1e-3f) s.sunDirection = {0, 0, 1};
      s.sunDirection = glm::normalize(s.sunDirection);
    }
    ImGui::ColorEdit3("Sun colour", &s.sunColor.x, ImGuiColorEditFlags_Float);
    ImGui::Checkbox("Shadows", &s.shadows);
    ImGui::SameLine();
    ImGui::Checkbox("Sky", &s.drawSky);
    ImGui::SameLine();
    ImGui::Checkbox("Ground", &s.drawGround);
    ImGui::SliderFloat("Leaf translucency", &s.leafTranslucency, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Fog distance (m)", &s.fogDistance, 20.0f, 3000.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
    ImGui::Separator();
    ImGui::BeginDisabled(app.view.lod.enabled);
    ImGui::SliderInt("Radial segments", &d.radialSegments, 3, 32);
    ImGui::SliderInt("Length segments", &d.lengthSegments, 1, 16);
    ImGui::SliderFloat("Leaf density", &d.leafDensity, 0.05f, 1.0f, "%.2f");
    ImGui::EndDisabled();
    ImGui::Checkbox("Levels of detail", &app.view.lod.enabled);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("Draw as the game runtime does: culled, with levels of detail held to the triangle budget");
    }
    ImGui::BeginDisabled(!app.view.lod.enabled);
    ImGui::SliderInt("Triangle budget", &app.view.lod.triangleBudget, 10000, 2000000, "%d", ImGuiSliderFlags_Logarithmic);
    ImGui::EndDisabled();
    if (app.view.lod.enabled) {
      ImGui::Checkbox("GPU bending (rest meshes + palette)", &app.view.lod.gpuPath);
      ImGui::TextDisabled("%zu triangles, LOD factor %.2f", app.scene.triangles,
                          static_cast<double>((app.scene.gpuDrawn ? app.scene.gpuBudget : app.scene.budget).factor));
    }
    ImGui::Separator();
    ImGui::TextDisabled("Physics (editor setting, not saved)");
    core::AnimationParams& p = app.view.physics.params;
    const char* integrators[] = {"Explicit Euler (paper)", "Symplectic Euler", "Implicit Euler"};
    int integrator = static_cast<int>(p.integrator);
    if (ImGui::Combo("Integrator", &integrator, integrators, 3)) p.integrator = static_cast<core::Integrator>(integrator);
    ImGui::TextDisabled("Stiffness, mass, damping, grab strength, settle\nand blend times: Species panel > Physics");
    ImGui::PopItemWidth();
    if (ImGui::Button("Defaults")) {
      s = RenderSettings{};
      d = core::MeshDetail{};
      app.view.lod = ViewportLod{};
      app.view.physics = viewportForestSettings();
    }
  }
  ImGui::End();
}

}  // namespace seedwood::editor
