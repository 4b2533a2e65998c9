#include "widgets/map_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "widgets/label_placer.h"
#include "wind/wind_field.h"

#include "view/camera.h"
#include "wind/trajectory.h"

namespace seedwood::widgets {
namespace {

constexpr float kPickPixels = 7.0f;
constexpr ImU32 kBackground = IM_COL32(24, 27, 31, 255);
constexpr ImU32 kGridMinor = IM_COL32(255, 255, 255, 12);
constexpr ImU32 kGridAxis = IM_COL32(255, 255, 255, 38);
constexpr ImU32 kWindColor = IM_COL32(96, 178, 230, 255);
constexpr ImU32 kSelected = IM_COL32(255, 214, 102, 255);

/// World (m) ↔ screen (px) mapping of one draw.
struct MapFrame {
  ImVec2 origin, size;
  glm::vec2 center;
  float ppm;
  [[nodiscard]] ImVec2 toScreen(glm::vec2 w) const {
    return {origin.x + size.x * 0.5f + (w.x - center.x) * ppm, origin.y + size.y * 0.5f - (w.y - center.y) * ppm};
  }
  [[nodiscard]] glm::vec2 toWorld(ImVec2 s) const {
    return {center.x + (s.x - origin.x - size.x * 0.5f) / ppm, center.y - (s.y - origin.y - size.y * 0.5f) / ppm};
  }
};

ImU32 withAlpha(ImU32 c, int alpha) { return (c & ~IM_COL32_A_MASK) | (static_cast<ImU32>(alpha) << IM_COL32_A_SHIFT); }

float distance(ImVec2 a, ImVec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Crown radius drawn for tree `i`, m: the caller's measure, else a fraction of its trunk length (a cue).
float crownRadius(const core::ForestDesc& f, std::span<const float> crowns, size_t i) {
  if (i < crowns.size()) return crowns[i];
  const core::TreeInstance& t = f.trees[i];
  const float trunk = t.species < f.species.size() ? f.species[t.species].params.trunkLength : 4.0f;
  return std::max(0.5f, 0.4f * trunk * t.transform.scale);
}

glm::vec2 windCenter(const core::WindPrimitive& w, double time) { return core::trajectoryCenter(w.trajectory, time); }

void fit(MapView& view, const core::ForestDesc& f, ImVec2 size) {
  glm::vec2 lo{-10.0f}, hi{10.0f};
  for (const core::TreeInstance& t : f.trees) {
    // A position outside the file range (a forest opened for repair, 1e9 m) would zoom everything away.
    if (!(glm::all(glm::lessThanEqual(glm::abs(glm::vec2(t.transform.position)), glm::vec2(1e5f))))) continue;
    lo = glm::min(lo, glm::vec2(t.transform.position));
    hi = glm::max(hi, glm::vec2(t.transform.position));
  }
  for (const core::WindPrimitive& w : f.winds) {
    for (const core::TrajectoryKey& k : w.trajectory.keys) {
      lo = glm::min(lo, k.center - glm::vec2(w.radius));
      hi = glm::max(hi, k.center + glm::vec2(w.radius));
    }
  }
  view.center = 0.5f * (lo + hi);
  const glm::vec2 extent = (hi - lo) + glm::vec2(8.0f);
  view.pixelsPerMetre = std::max(0.05f, std::min(size.x / extent.x, size.y / extent.y));
  view.fitted = true;
}

void drawGrid(ImDrawList& dl, const MapFrame& m) {
  float step = 1.0f;
  for (const float s : {1.0f, 2.0f, 5.0f, 10.0f, 20.0f, 50.0f, 100.0f, 200.0f, 500.0f}) {
    step = s;
    if (s * m.ppm >= 36.0f) break;
  }
  const glm::vec2 lo = m.toWorld({m.origin.x, m.origin.y + m.size.y});
  const glm::vec2 hi = m.toWorld({m.origin.x + m.size.x, m.origin.y});
  for (float x = std::floor(lo.x / step) * step; x <= hi.x; x += step) {
    const ImVec2 a = m.toScreen({x, lo.y});
    dl.AddLine({a.x, m.origin.y}, {a.x, m.origin.y + m.size.y}, std::abs(x) < 1e-3f ? kGridAxis : kGridMinor);
  }
  for (float y = std::floor(lo.y / step) * step; y <= hi.y; y += step) {
    const ImVec2 a = m.toScreen({lo.x, y});
    dl.AddLine({m.origin.x, a.y}, {m.origin.x + m.size.x, a.y}, std::abs(y) < 1e-3f ? kGridAxis : kGridMinor);
  }
  // Scale bar, bottom left.
  const ImVec2 p{m.origin.x + 12.0f, m.origin.y + m.size.y - 14.0f};
  dl.AddLine(p, {p.x + step * m.ppm, p.y}, IM_COL32(220, 220, 220, 160), 2.0f);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", static_cast<double>(step));
  dl.AddText({p.x + step * m.ppm + 6.0f, p.y - ImGui::GetFontSize() * 0.5f}, IM_COL32(220, 220, 220, 160), label);
}

void drawArrow(ImDrawList& dl, ImVec2 from, ImVec2 to, ImU32 color, float thickness) {
  dl.AddLine(from, to, color, thickness);
  const float len = distance(from, to);
  if (len < 2.0f) return;
  const ImVec2 d{(to.x - from.x) / len, (to.y - from.y) / len};
  const float h = std::min(10.0f, len * 0.4f);
  dl.AddTriangleFilled(to, {to.x - d.x * h - d.y * h * 0.5f, to.y - d.y * h + d.x * h * 0.5f},
                       {to.x - d.x * h + d.y * h * 0.5f, to.y - d.y * h - d.x * h * 0.5f}, color);
}

/// Tip of the force arrow of a disk wind at screen centre `c` (the Force handle).
ImVec2 forceTip(const core::WindPrimitive& w, ImVec2 c) {
  if (w.kind == core::WindKind::Disk) return {c.x + w.force.x * kForcePixels, c.y - w.force.y * kForcePixels};
  return {c.x + std::abs(w.force.x) * kForcePixels, c.y};  // whirlwind / blast: the strength, to the right
}

void drawWind(ImDrawList& dl, LabelPlacer& labels, const MapFrame& m, const core::WindPrimitive& w, double time,
              bool selected) {
  const core::Trajectory& path = w.trajectory;
  const ImU32 line = selected ? kSelected : withAlpha(kWindColor, 150);
  if (path.keys.size() >= 2 && path.speed > 0.0f) {
    const double first = path.keys.front().time, last = path.keys.back().time;
    constexpr int kSamples = 96;
    ImVec2 prev = m.toScreen(path.keys.front().center);
    for (int i = 1; i <= kSamples; ++i) {
      const double local = first + (last - first) * i / kSamples;
      const ImVec2 p = m.toScreen(core::trajectoryCenter(path, first + (local - first) / path.speed));
      dl.AddLine(prev, p, withAlpha(line, selected ? 200 : 90), selected ? 2.0f : 1.5f);
      prev = p;
    }
  }
  for (size_t k = 0; k < path.keys.size(); ++k) {
    const ImVec2 p = m.toScreen(path.keys[k].center);
    const float r = selected ? 4.5f : 3.0f;
    dl.AddRectFilled({p.x - r, p.y - r}, {p.x + r, p.y + r}, selected ? kSelected : withAlpha(kWindColor, 140), 1.0f);
  }
  const ImVec2 c = m.toScreen(windCenter(w, time));
  const float radius = w.radius * m.ppm;
  dl.AddCircleFilled(c, radius, withAlpha(kWindColor, selected ? 40 : 26), 64);
  dl.AddCircle(c, radius, selected ? kSelected : withAlpha(kWindColor, 200), 64, selected ? 2.0f : 1.5f);
  const ImU32 arrow = selected ? kSelected : kWindColor;
  if (w.kind == core::WindKind::Disk) {
    const ImVec2 tip = forceTip(w, c);
    if (distance(c, tip) > 1.0f) drawArrow(dl, c, tip, arrow, 2.5f);
  } else {
    const float sign = w.force.x < 0.0f ? -1.0f : 1.0f;
    for (int i = 0; i < 4; ++i) {
      const float a = static_cast<float>(i) * 1.5708f + 0.4f;
      const ImVec2 p{c.x + std::cos(a) * radius * 0.55f, c.y - std::sin(a) * radius * 0.55f};
      ImVec2 d = w.kind == core::WindKind::Blast ? ImVec2{std::cos(a), -std::sin(a)}
                                                  : ImVec2{-std::sin(a) * sign, -std::cos(a) * sign};
      const float l = std::min(16.0f, radius * 0.3f);
      drawArrow(dl, p, {p.x + d.x * l, p.y + d.y * l}, arrow, 2.0f);
    }
  }
  dl.AddCircleFilled(c, 4.0f, arrow);
  if (selected) {
    // Handles: the radius ring's grip (right of the disk) and the force tip.
    const ImVec2 grip{c.x + radius, c.y};
    dl.AddCircleFilled(grip, 5.0f, kSelected);
    dl.AddCircle(forceTip(w, c), 6.0f, kSelected, 16, 2.0f);
  }
  labels.place(dl, c, withAlpha(arrow, 220), w.name.c_str());
  if (selected) {
    for (size_t k = 0; k < path.keys.size(); ++k) {
      char label[16];
      std::snprintf(label, sizeof label, "%gs", static_cast<double>(path.keys[k].time));
      labels.place(dl, m.toScreen(path.keys[k].center), withAlpha(kSelected, 200), label);
    }
  }
}

/// The map-wide wind as a compass arrow in the top-right corner (grey when off).
void drawGlobalWind(ImDrawList& dl, LabelPlacer& labels, const MapFrame& m, const core::GlobalWind& g) {
  const float r = 22.0f;
  const ImVec2 c{m.origin.x + m.size.x - r - 10.0f, m.origin.y + r + 10.0f};
  const ImU32 color = g.enabled ? kWindColor : IM_COL32(120, 128, 138, 255);
  dl.AddCircleFilled(c, r, IM_COL32(0, 0, 0, 90), 32);
  dl.AddCircle(c, r, withAlpha(color, 160), 32, 1.5f);
  const glm::vec2 f{g.force.x, g.force.y};
  const float len = glm::length(f);
  if (len > 1e-4f) {
    const glm::vec2 d = f / len * (r * std::min(1.0f, 0.35f + 0.25f * len));
    drawArrow(dl, {c.x - d.x * 0.6f, c.y + d.y * 0.6f}, {c.x + d.x, c.y - d.y}, color, 2.5f);
  }
  const char* text = g.enabled ? "global" : "global (off)";
  const ImVec2 ts = ImGui::CalcTextSize(text);
  dl.AddText({c.x - ts.x * 0.5f, c.y + r + 2.0f}, withAlpha(color, 220), text);
  labels.reserve({c.x - std::max(r, ts.x * 0.5f), c.y - r}, {c.x + std::max(r, ts.x * 0.5f), c.y + r + ts.y + 2.0f});
}

/// The wind field at `time` sampled on a grid of the visible map: one arrow per cell, length ∝ force.
void drawWindField(ImDrawList& dl, const MapFrame& m, const core::ForestDesc& f, double time) {
  std::vector<glm::vec2> centers(f.winds.size());
  const core::WindField field{f.winds, &f.globalWind, f.animationMode};
  core::windCenters(field, time, centers);
  std::vector<uint32_t> active(f.winds.size());
  for (size_t i = 0; i < active.size(); ++i) active[i] = static_cast<uint32_t>(i);
  constexpr float kCellPixels = 34.0f;
  const int cols = std::max(1, static_cast<int>(m.size.x / kCellPixels));
  const int rows = std::max(1, static_cast<int>(m.size.y / kCellPixels));
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const ImVec2 s{m.origin.x + (static_cast<float>(x) + 0.5f) * m.size.x / static_cast<float>(cols),
                     m.origin.y + (static_cast<float>(y) + 0.5f) * m.size.y / static_cast<float>(rows)};
      const glm::vec3 force = core::sampleWindField(field, centers, active, m.toWorld(s), 1.0f, time).force;
      const glm::vec2 d{force.x, force.y};
      const float len = glm::length(d);
      if (len < 1e-3f) continue;
      const float px = std::min(kCellPixels * 0.45f, 4.0f + len * 6.0f);
      const glm::vec2 u = d / len * px;
      drawArrow(dl, {s.x - u.x, s.y + u.y}, {s.x + u.x, s.y - u.y}, IM_COL32(150, 210, 245, 150), 1.2f);
    }
  }
}

void drawCamera(ImDrawList& dl, const MapFrame& m, const core::Camera& cam) {
  const glm::vec3 eye3 = core::cameraEye(cam);
  const ImVec2 eye = m.toScreen({eye3.x, eye3.y});
  const ImVec2 target = m.toScreen({cam.target.x, cam.target.y});
  const float yaw = cam.yaw * 0.0174533f, half = cam.fovY * 0.0087266f * 1.4f;
  const float l = 26.0f;
  const ImVec2 a{eye.x + std::sin(yaw - half) * l, eye.y - std::cos(yaw - half) * l};
  const ImVec2 b{eye.x + std::sin(yaw + half) * l, eye.y - std::cos(yaw + half) * l};
  dl.AddTriangleFilled(eye, a, b, IM_COL32(255, 255, 255, 40));
  dl.AddTriangle(eye, a, b, IM_COL32(255, 255, 255, 120));
  dl.AddCircle(target, 3.0f, IM_COL32(255, 255, 255, 120));
}

bool windSelected(const MapItem& s) {
  return s.kind == MapItem::Kind::Wind || s.kind == MapItem::Kind::Key || s.kind == MapItem::Kind::Radius ||
         s.kind == MapItem::Kind::Force;
}

/// The item under `mouse`: the selected wind's handles and keys first, then trees, wind centres, wind disks.
MapItem hitTest(const core::ForestDesc& f, std::span<const float> crowns, const MapFrame& m, double time,
                const MapItem& selected, ImVec2 mouse) {
  if (windSelected(selected) && selected.index < f.winds.size()) {
    const core::WindPrimitive& w = f.winds[selected.index];
    const auto& keys = w.trajectory.keys;
    for (size_t k = 0; k < keys.size(); ++k) {
      if (distance(m.toScreen(keys[k].center), mouse) <= kPickPixels)
        return {MapItem::Kind::Key, selected.index, static_cast<uint32_t>(k)};
    }
    const ImVec2 c = m.toScreen(windCenter(w, time));
    if (distance(forceTip(w, c), mouse) <= kPickPixels && distance(c, mouse) > kPickPixels) {
      return {MapItem::Kind::Force, selected.index, 0};
    }
    if (std::abs(distance(c, mouse) - w.radius * m.ppm) <= kPickPixels * 0.8f) {
      return {MapItem::Kind::Radius, selected.index, 0};
    }
  }
  float best = 1e30f;
  MapItem hit;
  for (size_t i = 0; i < f.trees.size(); ++i) {
    const float d = distance(m.toScreen(glm::vec2(f.trees[i].transform.position)), mouse);
    const float reach = std::max(kPickPixels, crownRadius(f, crowns, i) * m.ppm * 0.5f);
    if (d <= reach && d < best) {
      best = d;
      hit = {MapItem::Kind::Tree, static_cast<uint32_t>(i), 0};
    }
  }
  if (hit.kind != MapItem::Kind::None) return hit;
  for (size_t i = 0; i < f.winds.size(); ++i) {
    const float d = distance(m.toScreen(windCenter(f.winds[i], time)), mouse);
    if (d <= std::max(kPickPixels * 1.5f, f.winds[i].radius * m.ppm) && d < best) {
      best = d;
      hit = {MapItem::Kind::Wind, static_cast<uint32_t>(i), 0};
    }
  }
  return hit;
}

/// Whether `it` names something that exists in `f`.
bool isValid(const core::ForestDesc& f, const MapItem& it) {
  switch (it.kind) {
    case MapItem::Kind::Tree: return it.index < f.trees.size();
    case MapItem::Kind::Wind:
    case MapItem::Kind::Radius:
    case MapItem::Kind::Force: return it.index < f.winds.size();
    case MapItem::Kind::Key: return it.index < f.winds.size() && it.key < f.winds[it.index].trajectory.keys.size();
    case MapItem::Kind::None: break;
  }
  return true;
}

/// World position of a draggable item.
glm::vec2 itemPosition(const core::ForestDesc& f, const MapItem& it, double time) {
  switch (it.kind) {
    case MapItem::Kind::Tree: return glm::vec2(f.trees[it.index].transform.position);
    case MapItem::Kind::Wind: return windCenter(f.winds[it.index], time);
    case MapItem::Kind::Key: return f.winds[it.index].trajectory.keys[it.key].center;
    case MapItem::Kind::Radius:
    case MapItem::Kind::Force:
    case MapItem::Kind::None: break;
  }
  return glm::vec2(0.0f);
}

bool inMulti(const MapView& view, uint32_t tree) {
  return std::binary_search(view.trees.begin(), view.trees.end(), tree);
}

/// Moves a dragged item to `to` (m); a wind is moved by translating its whole trajectory, a tree of the
/// multi-selection moves the whole selection, the handles set the radius or the force.
void moveItem(core::ForestDesc& f, MapView& view, const MapFrame& m, double time, glm::vec2 to, glm::vec2 cursor) {
  const MapItem& it = view.drag;
  switch (it.kind) {
    case MapItem::Kind::Tree: {
      const glm::vec2 delta = to - view.dragLast;
      if (inMulti(view, it.index) && view.trees.size() > 1) {
        for (const uint32_t i : view.trees) {
          if (i >= f.trees.size()) continue;
          f.trees[i].transform.position.x += delta.x;
          f.trees[i].transform.position.y += delta.y;
        }
      } else {
        f.trees[it.index].transform.position.x = to.x;
        f.trees[it.index].transform.position.y = to.y;
      }
      break;
    }
    case MapItem::Kind::Wind: {
      core::Trajectory& path = f.winds[it.index].trajectory;
      if (path.keys.empty()) path.keys.push_back(core::TrajectoryKey{0.0f, glm::vec2(0.0f)});
      const glm::vec2 delta = to - view.dragLast;
      for (core::TrajectoryKey& k : path.keys) k.center += delta;
      break;
    }
    case MapItem::Kind::Key: f.winds[it.index].trajectory.keys[it.key].center = to; break;
    case MapItem::Kind::Radius: {
      core::WindPrimitive& w = f.winds[it.index];
      w.radius = std::clamp(glm::distance(cursor, windCenter(w, time)), 0.5f, 1000.0f);
      break;
    }
    case MapItem::Kind::Force: {
      core::WindPrimitive& w = f.winds[it.index];
      const glm::vec2 d = (cursor - windCenter(w, time)) * m.ppm / kForcePixels;  // force units
      const auto clampForce = [](float v) { return std::clamp(v, -50.0f, 50.0f); };
      if (w.kind == core::WindKind::Disk) {
        w.force.x = clampForce(d.x);
        w.force.y = clampForce(d.y);
      } else {
        w.force.x = (w.force.x < 0.0f ? -1.0f : 1.0f) * clampForce(std::max(0.0f, d.x));
      }
      break;
    }
    case MapItem::Kind::None: break;
  }
  view.dragLast = to;
}

/// The path segment of wind `w` under `mouse` (between keys k and k+1, at fraction s), if any.
bool pathSegmentAt(const core::WindPrimitive& w, const MapFrame& m, ImVec2 mouse, uint32_t& k, float& s,
                   glm::vec2& point) {
  const auto& keys = w.trajectory.keys;
  float best = kPickPixels;
  bool found = false;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    const ImVec2 a = m.toScreen(keys[i].center), b = m.toScreen(keys[i + 1].center);
    const ImVec2 ab{b.x - a.x, b.y - a.y};
    const float len2 = ab.x * ab.x + ab.y * ab.y;
    if (len2 < 1.0f) continue;
    const float t = std::clamp(((mouse.x - a.x) * ab.x + (mouse.y - a.y) * ab.y) / len2, 0.0f, 1.0f);
    const ImVec2 p{a.x + ab.x * t, a.y + ab.y * t};
    const float d = distance(p, mouse);
    if (d < best && t > 0.05f && t < 0.95f) {
      best = d;
      found = true;
      k = static_cast<uint32_t>(i);
      s = t;
      point = glm::mix(keys[i].center, keys[i + 1].center, t);
    }
  }
  return found;
}

void setMulti(MapView& view, std::vector<uint32_t> trees) {
  std::sort(trees.begin(), trees.end());
  trees.erase(std::unique(trees.begin(), trees.end()), trees.end());
  view.trees = std::move(trees);
}

}  // namespace

glm::vec2 mapToScreen(const MapView& view, glm::vec2 w) {
  const MapFrame m{ImVec2(view.canvasOrigin.x, view.canvasOrigin.y), ImVec2(view.canvasSize.x, view.canvasSize.y),
                   view.center, view.pixelsPerMetre};
  const ImVec2 p = m.toScreen(w);
  return {p.x, p.y};
}

glm::vec2 mapToWorld(const MapView& view, glm::vec2 s) {
  const MapFrame m{ImVec2(view.canvasOrigin.x, view.canvasOrigin.y), ImVec2(view.canvasSize.x, view.canvasSize.y),
                   view.center, view.pixelsPerMetre};
  return m.toWorld(ImVec2(s.x, s.y));
}

ImU32 speciesColor(size_t index) {
  // Warm and green tones only: blue belongs to the wind, gold to the selection.
  constexpr ImU32 kPalette[] = {IM_COL32(126, 196, 96, 255),  IM_COL32(232, 150, 84, 255),
                                IM_COL32(222, 112, 128, 255), IM_COL32(176, 136, 224, 255),
                                IM_COL32(196, 214, 96, 255),  IM_COL32(120, 206, 176, 255),
                                IM_COL32(214, 186, 140, 255), IM_COL32(236, 120, 196, 255)};
  return kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
}

uint32_t insertTrajectoryKey(core::Trajectory& path, uint32_t k, float s, glm::vec2 point) {
  if (k + 1 >= path.keys.size()) {
    const float t = path.keys.empty() ? 0.0f : path.keys.back().time + 5.0f;
    path.keys.push_back({t, point});
    return static_cast<uint32_t>(path.keys.size() - 1);
  }
  const float t0 = path.keys[k].time, t1 = path.keys[k + 1].time;
  const float t = t0 + (t1 - t0) * std::clamp(s, 0.01f, 0.99f);
  if (!(t > t0 && t < t1)) return k;  // keys too close in time to fit another between them
  path.keys.insert(path.keys.begin() + k + 1, core::TrajectoryKey{t, point});
  return k + 1;
}

MapResult drawMapView(core::ForestDesc& forest, MapView& view, double time, MapItem& selected, ImVec2 size,
                      std::span<const float> crowns, const core::Camera* camera) {
  MapResult result;
  size.x = std::max(size.x, 32.0f);
  size.y = std::max(size.y, 32.0f);
  if (!view.fitted) fit(view, forest, size);
  if (!isValid(forest, view.drag)) view.drag = {};  // removed (or undone away) while dragged
  if (!isValid(forest, selected)) selected = {};
  std::erase_if(view.trees, [&](uint32_t i) { return i >= forest.trees.size(); });
  if (selected.kind == MapItem::Kind::Tree && !inMulti(view, selected.index)) setMulti(view, {selected.index});
  if (selected.kind != MapItem::Kind::Tree && view.trees.size() == 1) view.trees.clear();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  view.canvasOrigin = {origin.x, origin.y};
  view.canvasSize = {size.x, size.y};
  ImGui::InvisibleButton("##map", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  const ImGuiIO& io = ImGui::GetIO();
  MapFrame m{origin, size, view.center, view.pixelsPerMetre};

  // Navigation.
  if (hovered && io.MouseWheel != 0.0f) {
    const glm::vec2 before = m.toWorld(io.MousePos);
    view.pixelsPerMetre = std::clamp(view.pixelsPerMetre * std::pow(1.15f, io.MouseWheel), 0.05f, 400.0f);
    m.ppm = view.pixelsPerMetre;
    view.center += before - m.toWorld(io.MousePos);
    m.center = view.center;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) view.pressPos = {io.MousePos.x, io.MousePos.y};
  if (active && (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle))) {
    view.center += glm::vec2(-io.MouseDelta.x, io.MouseDelta.y) / view.pixelsPerMetre;
    m.center = view.center;
  }
  // A right click (no pan) on a key of the selected wind deletes the key.
  if (hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Right) &&
      glm::distance(view.pressPos, glm::vec2(io.MousePos.x, io.MousePos.y)) < 3.0f) {
    const MapItem hit = hitTest(forest, crowns, m, time, selected, io.MousePos);
    if (hit.kind == MapItem::Kind::Key) {
      auto& keys = forest.winds[hit.index].trajectory.keys;
      keys.erase(keys.begin() + hit.key);
      selected = {MapItem::Kind::Wind, hit.index, 0};
      result.selectionChanged = true;
      result.edit |= EditResult{true, true};
    }
  }

  const glm::vec2 cursor = m.toWorld(io.MousePos);
  const bool pressed = ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  switch (view.tool) {
    case MapTool::Place:
      if (pressed) result.placeAt = cursor;
      break;
    case MapTool::ScatterRect:
    case MapTool::ScatterCircle:
      if (pressed) {
        view.boxing = true;
        view.boxStart = view.boxEnd = cursor;
      }
      if (view.boxing) {
        view.boxEnd = cursor;
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
          view.boxing = false;
          if (glm::distance(view.boxStart, view.boxEnd) * m.ppm > 3.0f) {
            result.region = MapRegion{view.tool == MapTool::ScatterCircle, view.boxStart, view.boxEnd};
          }
        }
      }
      break;
    case MapTool::Path:
      if (pressed && windSelected(selected) && selected.index < forest.winds.size()) {
        core::Trajectory& path = forest.winds[selected.index].trajectory;
        if (!view.pathStarted) {
          path.keys = {core::TrajectoryKey{0.0f, cursor}};
          view.pathStarted = true;
        } else {
          const core::TrajectoryKey& last = path.keys.back();
          const float dt = std::max(0.5f, glm::distance(last.center, cursor) * kPathSecondsPerMetre);
          path.keys.push_back({last.time + dt, cursor});
        }
        result.edit |= EditResult{true, true};
      }
      break;
    case MapTool::Select: {
      if (pressed) {
        const MapItem hit = hitTest(forest, crowns, m, time, selected, io.MousePos);
        const bool additive = io.KeyShift || io.KeyCtrl;
        uint32_t k = 0;
        float s = 0;
        glm::vec2 point{0.0f};
        if (hit.kind == MapItem::Kind::None && windSelected(selected) && selected.index < forest.winds.size() &&
            pathSegmentAt(forest.winds[selected.index], m, io.MousePos, k, s, point)) {
          // A click on the selected wind's path inserts a key there.
          const uint32_t key = insertTrajectoryKey(forest.winds[selected.index].trajectory, k, s, point);
          selected = {MapItem::Kind::Key, selected.index, key};
          result.selectionChanged = true;
          result.edit |= EditResult{true, true};
          break;
        }
        if (hit.kind == MapItem::Kind::Tree && additive) {
          std::vector<uint32_t> trees = view.trees;
          if (inMulti(view, hit.index)) {
            std::erase(trees, hit.index);
          } else {
            trees.push_back(hit.index);
          }
          setMulti(view, trees);
          selected = view.trees.empty() ? MapItem{} : MapItem{MapItem::Kind::Tree, view.trees.back(), 0};
          if (inMulti(view, hit.index)) selected = hit;
          result.selectionChanged = true;
        } else if (hit.kind == MapItem::Kind::Tree && inMulti(view, hit.index)) {
          if (!(hit == selected)) result.selectionChanged = true;
          selected = hit;  // keep the multi-selection: a drag moves all of it
        } else if (hit.kind == MapItem::Kind::None) {
          view.boxing = true;  // box select; a click without a drag clears the selection on release
          view.boxStart = view.boxEnd = cursor;
        } else {
          if (!(hit == selected)) result.selectionChanged = true;
          selected = hit;
          if (hit.kind == MapItem::Kind::Tree) setMulti(view, {hit.index}); else view.trees.clear();
        }
        if (hit.kind != MapItem::Kind::None && !(hit.kind == MapItem::Kind::Tree && additive)) {
          view.drag = hit;
          view.dragMoved = false;
          view.dragLast = itemPosition(forest, hit, time);
          view.dragOffset = view.dragLast - cursor;
        }
      }
      if (view.boxing) {
        view.boxEnd = cursor;
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
          view.boxing = false;
          const bool additive = io.KeyShift || io.KeyCtrl;
          std::vector<uint32_t> trees = additive ? view.trees : std::vector<uint32_t>{};
          if (glm::distance(view.boxStart, view.boxEnd) * m.ppm > 3.0f) {
            const glm::vec2 lo = glm::min(view.boxStart, view.boxEnd), hi = glm::max(view.boxStart, view.boxEnd);
            for (size_t i = 0; i < forest.trees.size(); ++i) {
              const glm::vec2 p(forest.trees[i].transform.position);
              if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) trees.push_back(static_cast<uint32_t>(i));
            }
          }
          setMulti(view, trees);
          const MapItem next = view.trees.empty() ? MapItem{} : MapItem{MapItem::Kind::Tree, view.trees.front(), 0};
          if (!(next == selected)) result.selectionChanged = true;
          selected = next;
        }
      }
      if (active && view.drag.kind != MapItem::Kind::None && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
          (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        moveItem(forest, view, m, time, cursor + view.dragOffset, cursor);
        view.dragMoved = true;
        result.edit.changed = true;
      }
      break;
    }
  }
  if (view.tool != MapTool::Path) view.pathStarted = false;
  if (view.drag.kind != MapItem::Kind::None && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    result.edit.committed |= view.dragMoved;
    view.drag = {};
    view.dragMoved = false;
  }

  // Drawing, clipped to the canvas.
  ImDrawList& dl = *ImGui::GetWindowDrawList();
  LabelPlacer labels;
  dl.PushClipRect(origin, {origin.x + size.x, origin.y + size.y}, true);
  dl.AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, kBackground);
  drawGrid(dl, m);
  if (view.showField) drawWindField(dl, m, forest, time);
  drawGlobalWind(dl, labels, m, forest.globalWind);
  for (size_t i = 0; i < forest.trees.size(); ++i) {
    const core::TreeInstance& t = forest.trees[i];
    const ImVec2 p = m.toScreen(glm::vec2(t.transform.position));
    const ImU32 c = speciesColor(t.species);
    const float crown = crownRadius(forest, crowns, i) * m.ppm;
    dl.AddCircleFilled(p, crown, withAlpha(c, 46), 32);
    dl.AddCircle(p, crown, withAlpha(c, 110), 32, 1.0f);
    dl.AddCircleFilled(p, 3.5f, c);
    if ((selected.kind == MapItem::Kind::Tree && selected.index == i) || inMulti(view, static_cast<uint32_t>(i))) {
      dl.AddCircle(p, std::max(crown, 6.0f) + 3.0f, kSelected, 32, 2.0f);
    }
  }
  for (size_t i = 0; i < forest.winds.size(); ++i) {
    drawWind(dl, labels, m, forest.winds[i], time, windSelected(selected) && selected.index == i);
  }
  if (view.boxing) {
    const ImVec2 a = m.toScreen(view.boxStart), b = m.toScreen(view.boxEnd);
    if (view.tool == MapTool::ScatterCircle) {
      dl.AddCircle(a, distance(a, b), kSelected, 64, 1.5f);
      dl.AddCircleFilled(a, distance(a, b), withAlpha(kSelected, 30), 64);
    } else {
      dl.AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)), kSelected,
                 0.0f, 0, 1.5f);
      dl.AddRectFilled(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)),
                       withAlpha(kSelected, 30));
    }
  }
  if (camera != nullptr) drawCamera(dl, m, *camera);
  dl.PopClipRect();

  // Hover help.
  if (hovered && view.drag.kind == MapItem::Kind::None && !view.boxing) {
    const MapItem under = hitTest(forest, crowns, m, time, selected, io.MousePos);
    if (view.tool == MapTool::Place) {
      ImGui::SetTooltip("(%.1f, %.1f) m\nclick to place a tree", static_cast<double>(cursor.x), static_cast<double>(cursor.y));
    } else if (view.tool == MapTool::ScatterRect || view.tool == MapTool::ScatterCircle) {
      ImGui::SetTooltip("drag a %s to scatter trees in", view.tool == MapTool::ScatterRect ? "rectangle" : "circle");
    } else if (view.tool == MapTool::Path) {
      ImGui::SetTooltip(windSelected(selected) ? "click points: the selected wind's new path" : "select a wind first");
    } else if (under.kind == MapItem::Kind::Tree) {
      const core::TreeInstance& t = forest.trees[under.index];
      ImGui::SetTooltip("tree %u: %s, seed %u\ndrag to move, Shift/Ctrl+click to add to the selection", under.index,
                        t.species < forest.species.size() ? forest.species[t.species].id.c_str() : "?", t.seed);
    } else if (under.kind == MapItem::Kind::Wind) {
      ImGui::SetTooltip("wind '%s'\ndrag to move its whole trajectory", forest.winds[under.index].name.c_str());
    } else if (under.kind == MapItem::Kind::Key) {
      ImGui::SetTooltip("key %u at t = %g s\ndrag to move, right-click to delete", under.key,
                        static_cast<double>(forest.winds[under.index].trajectory.keys[under.key].time));
    } else if (under.kind == MapItem::Kind::Radius) {
      ImGui::SetTooltip("radius %.1f m\ndrag to resize", static_cast<double>(forest.winds[under.index].radius));
    } else if (under.kind == MapItem::Kind::Force) {
      const glm::vec3 f = forest.winds[under.index].force;
      ImGui::SetTooltip("force (%.2f, %.2f)\ndrag to set direction and strength", static_cast<double>(f.x),
                        static_cast<double>(f.y));
    } else {
      ImGui::SetTooltip("(%.1f, %.1f) m%s", static_cast<double>(cursor.x), static_cast<double>(cursor.y),
                        windSelected(selected) ? "\nclick the path to insert a key" : "\ndrag to box-select");
    }
  }
  return result;
}

}  // namespace seedwood::widgets
