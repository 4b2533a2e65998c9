#include "app/viewport_wind.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <imgui.h>

#include "app/app.h"
#include "app/line_shapes.h"
#include "io/forest_io.h"
#include "mesh/mesh.h"
#include "view/camera.h"
#include "widgets/label_placer.h"
#include "wind/trajectory.h"
#include "wind/wind_field.h"

namespace seedwood::editor {
namespace {

constexpr float kHandlePixels = 9.0f;
constexpr float kArrowBase = 2.0f, kArrowPerForce = 2.5f;

constexpr float kArrowHead = 0.6f;  // m, the longest arrow head of the field arrows

/// Where the wind sock stands: a few metres before the first corner of the trees (the origin without trees).
glm::vec2 sockPosition(const core::ForestDesc& doc) {
  if (doc.trees.empty()) return {0.0f, 0.0f};
  glm::vec2 lo{1e30f};
  for (const core::TreeInstance& t : doc.trees) lo = glm::min(lo, glm::vec2(t.transform.position.x, t.transform.position.y));
  return lo - glm::vec2(4.0f);
}

/// The ray of screen point `px` (viewport-local) met with the horizontal plane z = `height`.
bool groundPoint(const App& app, glm::vec2 px, float height, glm::vec3& out) {
  const core::Ray ray = core::cameraRay(app.view.camera, px.x, px.y, app.view.viewportSize.x, app.view.viewportSize.y);
  if (std::fabs(ray.direction.z) < 1e-5f) return false;
  const float t = (height - ray.origin.z) / ray.direction.z;
  if (t <= 0.0f) return false;
  out = ray.origin + t * ray.direction;
  return true;
}

}  // namespace

glm::vec3 forceArrowTip(const core::WindPrimitive& w, glm::vec3 c) {
  const glm::vec2 f{w.force.x, w.force.y};
  const float len = glm::length(f);
  const glm::vec2 dir = len > 1e-6f ? f / len : glm::vec2(1.0f, 0.0f);
  return glm::vec3(glm::vec2(c) + dir * (kArrowBase + kArrowPerForce * len), c.z + kWindArrowLift);
}

glm::vec3 forceFromTip(const core::WindPrimitive& w, glm::vec3 c, glm::vec3 tip) {
  const glm::vec2 d = glm::vec2(tip) - glm::vec2(c);
  const float dist = glm::length(d);
  const float len = std::clamp((dist - kArrowBase) / kArrowPerForce, 0.0f, static_cast<float>(core::kMaxWindForce));
  const glm::vec2 dir = dist > 1e-6f ? d / dist : glm::vec2(1.0f, 0.0f);
  return {dir * len, w.force.z};
}

void appendViewportWindLines(const core::ForestDesc& doc, const ViewState& view, double time, std::vector<LineVertex>& out) {
  if (!view.showWinds) return;
  // The wind sock: a 5 m pole and a sock of three rings that streams downwind as the global wind blows
  // (its force at this time, gusts included) and hangs when it is off or calm.
  const glm::vec2 at = sockPosition(doc);
  const glm::vec3 top{at, 5.0f};
  const uint32_t pole = core::packColor(0.75f, 0.75f, 0.78f);
  const uint32_t sock = doc.globalWind.enabled ? core::packColor(1.0f, 0.45f, 0.15f) : core::packColor(0.55f, 0.5f, 0.48f);
  segment(out, {at, 0.0f}, top, pole);
  const glm::vec3 f = core::sampleGlobalWind(doc.globalWind, doc.animationMode, at, 1.0f, time).force;
  const glm::vec2 h{f.x, f.y};
  const float strength = std::clamp(glm::length(h) / 1.0f, 0.0f, 1.0f);
  const glm::vec2 dir = glm::length(h) > 1e-5f ? glm::normalize(h) : glm::vec2(1.0f, 0.0f);
  const float droop = (1.0f - strength) * 1.35f;  // rad below the horizontal: hangs when calm
  const glm::vec3 axis{dir * std::cos(droop), -std::sin(droop)};
  glm::vec3 side = glm::cross(axis, glm::vec3(0, 0, 1));
  side = glm::length(side) < 1e-3f ? glm::vec3(1, 0, 0) : glm::normalize(side);
  const glm::vec3 up = glm::normalize(glm::cross(side, axis));
  constexpr int kRing = 12;
  const float length = 2.5f, r0 = 0.35f, r1 = 0.15f;
  glm::vec3 prev[3][kRing];
  for (int k = 0; k < 3; ++k) {
    const float s = static_cast<float>(k) / 2.0f;
    const glm::vec3 c = top + axis * (length * s);
    const float r = r0 + (r1 - r0) * s;
    for (int i = 0; i < kRing; ++i) {
      const float a = 6.2831853f * static_cast<float>(i) / kRing;
      prev[k][i] = c + r * (std::cos(a) * side + std::sin(a) * up);
    }
    for (int i = 0; i < kRing; ++i) segment(out, prev[k][i], prev[k][(i + 1) % kRing], sock);
    if (k > 0) {
      for (int i = 0; i < kRing; i += 3) segment(out, prev[k - 1][i], prev[k][i], sock);
    }
  }

  if (!view.map.showField || doc.trees.empty()) return;
  // The field at tree height: one arrow per cell of a grid of at most 12 x 12 over the trees.
  glm::vec2 lo{1e30f}, hi{-1e30f};
  float height = 0;
  for (const core::TreeInstance& t : doc.trees) {
    lo = glm::min(lo, glm::vec2(t.transform.position.x, t.transform.position.y));
    hi = glm::max(hi, glm::vec2(t.transform.position.x, t.transform.position.y));
    const float trunk = t.species < doc.species.size() ? doc.species[t.species].params.trunkLength : 4.0f;
    height += t.transform.position.z + trunk * t.transform.scale;
  }
  height /= static_cast<float>(doc.trees.size());
  lo -= glm::vec2(4.0f);
  hi += glm::vec2(4.0f);
  const float cell = std::max({2.0f, (hi.x - lo.x) / 12.0f, (hi.y - lo.y) / 12.0f});
  std::vector<glm::vec2> centers(doc.winds.size());
  const core::WindField field{doc.winds, &doc.globalWind, doc.animationMode};
  core::windCenters(field, time, centers);
  std::vector<uint32_t> active(doc.winds.size());
  for (size_t i = 0; i < active.size(); ++i) active[i] = static_cast<uint32_t>(i);
  const uint32_t color = core::packColor(0.6f, 0.85f, 1.0f);
  for (float y = lo.y + 0.5f * cell; y < hi.y; y += cell) {
    for (float x = lo.x + 0.5f * cell; x < hi.x; x += cell) {
      const glm::vec3 force = core::sampleWindField(field, centers, active, {x, y}, 1.0f, time).force;
      const float len = glm::length(glm::vec2(force));
      if (len < 1e-3f) continue;
      const glm::vec3 d = glm::vec3(glm::vec2(force) / len, 0.0f) * std::min(0.45f * cell, 0.5f + 1.5f * len);
      const glm::vec3 p{x, y, height};
      arrow(out, p - 0.5f * d, p + 0.5f * d, color, kArrowHead);
    }
  }
}

bool drawViewportWind(App& app, glm::vec2 origin, glm::vec2 size) {
  ViewportWindState& st = app.view.authoring.viewportWind;
  st.labels.clear();
  st.handlesShown = false;
  if (!app.view.showWinds) {
    st.drag = ViewportWindState::Drag::None;
    return false;
  }
  core::ForestDesc& doc = app.document.forest;
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  dl.PushClipRect(ImVec2(origin.x, origin.y), ImVec2(origin.x + size.x, origin.y + size.y), true);

  // Labels: each wind's name above its disk centre, the global wind's at the sock; none overprints another.
  widgets::LabelPlacer labels;
  labels.reserve({origin.x, origin.y + size.y - 34.0f}, {origin.x + size.x * 0.75f, origin.y + size.y});  // the hint
  if (app.view.authoring.showBranchModes || app.view.authoring.showStiffness) labels.reserve({origin.x, origin.y}, {origin.x + 240.0f, origin.y + 120.0f});  // the legend
  const auto label = [&](glm::vec3 world, ImU32 color, const std::string& text) {
    glm::vec2 s;
    if (!projectToScreen(app, world, s)) return;
    if (s.x < origin.x || s.y < origin.y || s.x > origin.x + size.x || s.y > origin.y + size.y) return;
    const size_t before = labels.boxes().size();
    if (labels.place(dl, ImVec2(s.x, s.y), color, text.c_str()) && labels.boxes().size() > before) {
      const auto& b = labels.boxes().back();
      st.labels.push_back({b.min.x, b.min.y, b.max.x, b.max.y});
    }
  };
  const glm::vec2 sock = sockPosition(doc);
  char text[96];
  std::snprintf(text, sizeof text, "global wind%s", doc.globalWind.enabled ? "" : " (off)");
  label({sock, 5.4f}, IM_COL32(255, 170, 110, 235), text);
  std::vector<glm::vec2> centers(doc.winds.size());
  core::windCenters(core::WindField{doc.winds, &doc.globalWind, doc.animationMode}, app.clock.time, centers);
  for (size_t i = 0; i < doc.winds.size(); ++i) {
    const bool selected = app.selection.kind == Selection::Kind::Wind && app.selection.index == i;
    const std::string name = doc.winds[i].name.empty() ? "wind " + std::to_string(i) : doc.winds[i].name;
    label({centers[i], kWindArrowLift + 0.8f}, selected ? IM_COL32(255, 200, 80, 255) : IM_COL32(140, 200, 250, 230), name);
  }

  // Handles of the selected disk: on its ring, on the camera's left (the map floats over the viewport's lower
  // right), and at its arrow's tip.
  bool captured = false;
  const bool windSelected = app.selection.kind == Selection::Kind::Wind && app.selection.index < doc.winds.size();
  if (windSelected && doc.winds[app.selection.index].kind == core::WindKind::Disk) {
    const uint32_t i = app.selection.index;
    core::WindPrimitive& w = doc.winds[i];
    const glm::vec3 c{centers[i], kGroundLift};
    const float yaw = app.view.camera.yaw * 0.0174533f;
    const glm::vec3 left{-std::cos(yaw), std::sin(yaw), 0.0f};
    glm::vec2 radiusPx, forcePx;
    const bool shown = projectToScreen(app, c + left * w.radius, radiusPx) && projectToScreen(app, forceArrowTip(w, c), forcePx);
    if (shown) {
      st.handlesShown = true;
      st.radiusHandle = radiusPx;
      st.forceHandle = forcePx;
      const ImGuiIO& io = ImGui::GetIO();
      const glm::vec2 mouse{io.MousePos.x, io.MousePos.y};
      const bool overRadius = glm::length(mouse - radiusPx) <= kHandlePixels;
      const bool overForce = glm::length(mouse - forcePx) <= kHandlePixels;
      if (st.drag == ViewportWindState::Drag::None && ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) &&
          (overRadius || overForce)) {
        st.drag = overForce ? ViewportWindState::Drag::Force : ViewportWindState::Drag::Radius;
        st.wind = i;
      }
      if (st.drag != ViewportWindState::Drag::None && st.wind == i) {
        captured = true;
        glm::vec3 hit;
        const glm::vec2 local = mouse - origin;
        if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
          if (st.drag == ViewportWindState::Drag::Radius && groundPoint(app, local, kGroundLift, hit)) {
            w.radius = std::clamp(glm::length(glm::vec2(hit) - glm::vec2(c)), static_cast<float>(core::kMinWindRadius),
                                  static_cast<float>(core::kMaxWindRadius));
            std::snprintf(text, sizeof text, "radius %.2f m", static_cast<double>(w.radius));
            app.messages.status = text;
          } else if (st.drag == ViewportWindState::Drag::Force && groundPoint(app, local, kGroundLift + kWindArrowLift, hit)) {
            w.force = forceFromTip(w, c, hit);
            std::snprintf(text, sizeof text, "force %.2f, %.2f", static_cast<double>(w.force.x), static_cast<double>(w.force.y));
            app.messages.status = text;
          }
        } else {
          st.drag = ViewportWindState::Drag::None;
          app.pendingCommit = true;  // the whole drag is one undo step
        }
      }
      const auto handle = [&](glm::vec2 p, bool hot) {
        dl.AddCircleFilled(ImVec2(p.x, p.y), hot ? 7.0f : 5.5f, hot ? IM_COL32(255, 220, 120, 255) : IM_COL32(255, 190, 70, 230));
        dl.AddCircle(ImVec2(p.x, p.y), hot ? 7.0f : 5.5f, IM_COL32(30, 30, 30, 200), 16, 1.5f);
      };
      handle(radiusPx, overRadius || st.drag == ViewportWindState::Drag::Radius);
      handle(forcePx, overForce || st.drag == ViewportWindState::Drag::Force);
      if ((overRadius || overForce) && st.drag == ViewportWindState::Drag::None) {
        ImGui::SetTooltip(overRadius ? "Drag: the disk's radius" : "Drag: the force (direction and strength)");
      }
    }
  }
  if (!windSelected) st.drag = ViewportWindState::Drag::None;
  dl.PopClipRect();
  return captured;
}

}  // namespace seedwood::editor
