#include <algorithm>
#include <cmath>

#include "app/panels.h"
#include "app/script/tracked_items.h"

namespace seedwood::editor {
namespace {

PanelRect rect(float x, float y, float w, float h) {
  return PanelRect{ImVec2(x, y), ImVec2(std::max(w, 0.0f), std::max(h, 0.0f))};
}

/// A side column from `top` to `bottom`: the main panels (`a` above `b`, `share` of the height to `a`) and,
/// when `map` is set, the map at the bottom (docked: `mapShare` of the height; collapsed: one bar).
struct Column {
  PanelRect a, b, map;
  PanelRect splitAb, splitMap;
};

Column layoutColumn(float x, float w, float top, float bottom, bool hasA, bool hasB, float share, bool map,
                    bool collapsed, float mapShare, float bar, float gap, float font) {
  Column c;
  const float h = bottom - top;
  float rest = h;
  if (map) {
    const bool alone = !hasA && !hasB;
    float mh = collapsed ? bar : alone ? h : std::round(h * mapShare);
    // At least its toolbar (up to four rows when it wraps) and a drawing about 6 em high.
    if (!collapsed && !alone) mh = std::clamp(mh, std::min(font * 14.0f, h * 0.6f), std::max(h - font * 6.0f, h * 0.6f));
    mh = std::min(mh, h);
    c.map = rect(x, bottom - mh, w, mh);
    rest = alone ? 0.0f : h - mh - gap;
    if (!alone && !collapsed) c.splitMap = rect(x, bottom - mh - gap, w, gap);
  }
  if (hasA && hasB) {
    const float room = rest - gap;
    float ah = std::round(room * share);
    ah = std::clamp(ah, std::min(font * 4.0f, room * 0.5f), std::max(room - font * 4.0f, room * 0.5f));
    c.a = rect(x, top, w, ah);
    c.splitAb = rect(x, top + ah, w, gap);
    c.b = rect(x, top + ah + gap, w, room - ah);
  } else if (hasA) {
    c.a = rect(x, top, w, rest);
  } else if (hasB) {
    c.b = rect(x, top, w, rest);
  }
  return c;
}

}  // namespace

PanelLayout computeLayout(ImVec2 display, const PanelVisibility& visible, const PanelSizes& sizes,
                          const LayoutMetrics& m) {
  PanelLayout l;
  const float font = m.fontSize;
  const float frame = font + 2.0f * m.framePaddingY;
  const float gap = std::max(4.0f, std::round(font * 0.3f));
  l.gap = gap;
  l.menuHeight = frame;
  const float status = font + 10.0f;
  const float top = l.menuHeight, bottom = std::max(top, display.y - status);
  l.columnTop = top;
  l.columnBottom = bottom;
  l.status = rect(0, bottom, display.x, display.y - bottom);

  const bool mapTiled = visible.map && sizes.map != MapPlacement::Floating;
  const bool mapLeft = mapTiled && sizes.mapLeft, mapRight = mapTiled && !sizes.mapLeft;
  const bool leftOn = visible.outliner || visible.species || mapLeft;
  const bool rightOn = visible.inspector || mapRight;

  // Column widths: the user's (splitters) or ~21 % of the display, leaving the viewport at least 16 em.
  // At a large UI scale on a small display the columns take up to 30 % each, so their fields keep room.
  const float side = std::clamp(display.x * 0.21f, std::min(font * 17.0f, display.x * 0.3f), font * 26.0f);
  const float minSide = std::min(font * 10.0f, display.x * 0.2f);
  float left = leftOn ? (sizes.leftWidth > 0.0f ? sizes.leftWidth : side) : 0.0f;
  float right = rightOn ? (sizes.rightWidth > 0.0f ? sizes.rightWidth : side) : 0.0f;
  if (leftOn) left = std::max(left, minSide);
  if (rightOn) right = std::max(right, minSide);
  const float gaps = (leftOn ? gap : 0.0f) + (rightOn ? gap : 0.0f);
  const float room = std::max(display.x - gaps - std::min(font * 16.0f, display.x * 0.4f), 0.0f);
  if (left + right > room && left + right > 0.0f) {
    const float k = room / (left + right);
    left = std::floor(left * k);
    right = std::floor(right * k);
  }
  l.leftWidth = left;
  l.rightWidth = right;

  const float bar = frame + 2.0f * 4.0f;  // a collapsed map: one button row
  const bool collapsed = sizes.map == MapPlacement::Collapsed;
  const Column lc = layoutColumn(0.0f, left, top, bottom, visible.outliner, visible.species, sizes.outlinerShare,
                                 mapLeft, collapsed, sizes.mapShare, bar, gap, font);
  const float rx = display.x - right;
  const Column rc = layoutColumn(rx, right, top, bottom, visible.inspector, false, 1.0f, mapRight, collapsed,
                                 sizes.mapShare, bar, gap, font);
  if (leftOn) {
    l.outliner = lc.a;
    l.species = lc.b;
  }
  if (rightOn) l.inspector = rc.a;

  // The centre: the viewport above the timeline.
  const float cx = leftOn ? left + gap : 0.0f;
  const float cw = std::max((rightOn ? rx - gap : display.x) - cx, 1.0f);
  // Play, |<, speed, end, loop and a usable scrub in one row need about 40 em.
  // (timeline_panel.cpp; the controls' widths estimated generously: a spare row is better than a lost one).
  const float controls = font * (4.5f + 6.5f + 5.0f + 2.6f) + frame * 2.4f + 5.0f * m.itemSpacingX + 2.0f * m.windowPaddingX;
  l.timelineRows = cw >= font * 40.0f ? 1 : cw >= controls ? 2 : 3;
  const float oneRow = font * 2.0f + 26.0f * (font / 15.0f);
  const float timeline = !visible.timeline ? 0.0f : oneRow + static_cast<float>(l.timelineRows - 1) * (frame + m.itemSpacingY);
  l.timeline = rect(cx, bottom - timeline, cw, timeline);
  l.viewport = rect(cx, top, cw, bottom - timeline - top);

  if (visible.map) {
    if (mapTiled) {
      l.map = mapLeft ? lc.map : rc.map;
      l.mapCollapsed = collapsed;
    } else {
      // Floating: its own position, else the viewport's top-right corner below the viewport's toolbar (the
      // hint line at the bottom stays visible).
      l.mapFloating = true;
      const float mapSide = std::clamp(std::min(l.viewport.size.x, l.viewport.size.y) * 0.42f, font * 12.0f, font * 26.0f);
      ImVec2 size = sizes.floatSize.x > 0.0f ? ImVec2(sizes.floatSize.x, sizes.floatSize.y) : ImVec2(mapSide * 1.15f, mapSide);
      size.x = std::min(size.x, display.x);
      size.y = std::min(size.y, display.y - top);
      ImVec2 pos = sizes.floatPos.x >= 0.0f
                       ? ImVec2(sizes.floatPos.x, sizes.floatPos.y)
                       : ImVec2(l.viewport.pos.x + l.viewport.size.x - size.x - 8.0f, l.viewport.pos.y + frame * 2.0f + 8.0f);
      pos.x = std::clamp(pos.x, 0.0f, std::max(display.x - size.x, 0.0f));
      pos.y = std::clamp(pos.y, top, std::max(display.y - size.y, top));
      l.map = PanelRect{pos, size};
    }
  }

  l.splitters[0] = {Splitter::Kind::Left, leftOn ? rect(left, top, gap, bottom - top) : PanelRect{}};
  l.splitters[1] = {Splitter::Kind::Right, rightOn ? rect(rx - gap, top, gap, bottom - top) : PanelRect{}};
  l.splitters[2] = {Splitter::Kind::Outliner, leftOn ? lc.splitAb : PanelRect{}};
  l.splitters[3] = {Splitter::Kind::Map, mapLeft ? lc.splitMap : mapRight ? rc.splitMap : PanelRect{}};
  return l;
}

LayoutMetrics currentLayoutMetrics() {
  const ImGuiStyle& style = ImGui::GetStyle();
  return LayoutMetrics{ImGui::GetFontSize(), style.FramePadding.y, style.ItemSpacing.y, style.WindowPadding.y,
                       style.ItemSpacing.x, style.WindowPadding.x};
}

void dragSplitter(PanelSizes& sizes, const PanelLayout& l, Splitter::Kind kind, ImVec2 mouse, ImVec2 display) {
  const float half = 0.5f * l.gap;
  switch (kind) {
    case Splitter::Kind::Left: sizes.leftWidth = std::max(mouse.x - half, 1.0f); break;
    case Splitter::Kind::Right: sizes.rightWidth = std::max(display.x - mouse.x - half, 1.0f); break;
    case Splitter::Kind::Outliner: {
      // The outliner's share of the column above the map (if docked there).
      const float top = l.outliner.pos.y, bottom = l.species.max().y;
      const float room = bottom - top - l.gap;
      if (room > 0.0f) sizes.outlinerShare = std::clamp((mouse.y - half - top) / room, 0.05f, 0.95f);
      break;
    }
    case Splitter::Kind::Map: {
      const float h = l.columnBottom - l.columnTop;
      if (h > 0.0f) sizes.mapShare = std::clamp((l.columnBottom - mouse.y - half) / h, 0.1f, 0.9f);
      break;
    }
  }
}

void drawSplitters(App& app, const PanelLayout& layout) {
  static const char* const kIds[] = {"##split.left", "##split.right", "##split.outliner", "##split.map"};
  const ImGuiIO& io = ImGui::GetIO();
  for (const Splitter& s : layout.splitters) {
    if (!s.rect.shown()) continue;
    const char* id = kIds[static_cast<int>(s.kind)];
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    const bool open = beginPanel(id, s.rect.pos, s.rect.size,
                                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground);
    ImGui::PopStyleVar(3);
    if (open) {
      ImGui::InvisibleButton(id, s.rect.size);
      registerItem(id);
      const bool vertical = s.kind == Splitter::Kind::Left || s.kind == Splitter::Kind::Right;
      const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
      if (hot) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
      if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        dragSplitter(app.view.sizes, layout, s.kind, io.MousePos, io.DisplaySize);
      }
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        const PanelSizes defaults;
        PanelSizes& z = app.view.sizes;
        switch (s.kind) {
          case Splitter::Kind::Left: z.leftWidth = defaults.leftWidth; break;
          case Splitter::Kind::Right: z.rightWidth = defaults.rightWidth; break;
          case Splitter::Kind::Outliner: z.outlinerShare = defaults.outlinerShare; break;
          case Splitter::Kind::Map: z.mapShare = defaults.mapShare; break;
        }
      }
      const ImU32 color = ImGui::GetColorU32(ImGui::IsItemActive() ? ImGuiCol_SeparatorActive
                                             : hot                 ? ImGuiCol_SeparatorHovered
                                                                   : ImGuiCol_Separator);
      const ImVec2 a = s.rect.pos, b = s.rect.max();
      ImDrawList& dl = *ImGui::GetWindowDrawList();
      if (vertical) {
        const float x = std::round(0.5f * (a.x + b.x));
        dl.AddLine(ImVec2(x, a.y), ImVec2(x, b.y), color, hot ? 2.0f : 1.0f);
      } else {
        const float y = std::round(0.5f * (a.y + b.y));
        dl.AddLine(ImVec2(a.x, y), ImVec2(b.x, y), color, hot ? 2.0f : 1.0f);
      }
    }
    ImGui::End();
  }
}

bool beginMapPanel(App& app, const PanelLayout& layout) {
  PanelSizes& sizes = app.view.sizes;
  if (layout.mapCollapsed) {
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
    const bool open = beginPanel("Map##collapsed", layout.map.pos, layout.map.size,
                                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
    ImGui::PopStyleVar();
    if (open && tracked::Button("Map (collapsed): show##map.expand", ImVec2(-1.0f, 0.0f))) {
      sizes.map = MapPlacement::Docked;
    }
    return false;
  }
  if (layout.mapFloating) {
    ImGui::SetNextWindowPos(layout.map.pos, ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(layout.map.size, ImGuiCond_Appearing);
    ImGui::SetNextWindowBgAlpha(0.94f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
    const bool open = ImGui::Begin("Map##floating", nullptr,
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    ImGui::PopStyleVar();
    const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
    sizes.floatPos = {p.x, p.y};
    sizes.floatSize = {s.x, s.y};
    return open;
  }
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  const bool open = beginPanel("Map", layout.map.pos, layout.map.size,
                               ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PopStyleVar();
  return open;
}

void drawMapPlacementItems(App& app) {
  PanelSizes& s = app.view.sizes;
  bool& shown = app.view.panels.map;
  const auto place = [&](MapPlacement p, bool left) {
    shown = true;
    s.map = p;
    s.mapLeft = left;
  };
  const bool docked = shown && s.map == MapPlacement::Docked;
  if (tracked::MenuItem("Dock left##map", nullptr, docked && s.mapLeft)) place(MapPlacement::Docked, true);
  if (tracked::MenuItem("Dock right##map", nullptr, docked && !s.mapLeft)) place(MapPlacement::Docked, false);
  if (tracked::MenuItem("Float over the viewport##map", nullptr, shown && s.map == MapPlacement::Floating)) {
    place(MapPlacement::Floating, s.mapLeft);
  }
  if (tracked::MenuItem("Collapse##map", nullptr, shown && s.map == MapPlacement::Collapsed)) {
    place(MapPlacement::Collapsed, s.mapLeft);
  }
  if (tracked::MenuItem("Hide##map", nullptr, !shown)) shown = false;
}

void drawMapPlacementButton(App& app) {
  if (tracked::SmallButton("Dock##map.placement")) ImGui::OpenPopup("##map.placement.menu");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Dock the map left or right, float it over the viewport, collapse or hide it");
  if (ImGui::BeginPopup("##map.placement.menu")) {
    drawMapPlacementItems(app);
    ImGui::EndPopup();
  }
}

float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

void sameLineOrWrap(float width, float spacing) {
  const float used = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
  const float gap = spacing >= 0.0f ? spacing : ImGui::GetStyle().ItemSpacing.x;
  if (used + gap + width <= ImGui::GetWindowContentRegionMax().x) ImGui::SameLine(0.0f, gap);
}

}  // namespace seedwood::editor

namespace seedwood::editor {

bool beginPanel(const char* name, ImVec2 pos, ImVec2 size, ImGuiWindowFlags extra, bool floating) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  // Docked panels stay at the back (ImGui also creates such windows behind the others); a floating one
  // (the map over the viewport) keeps normal ordering so it stays in front of them.
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 (floating ? 0 : ImGuiWindowFlags_NoBringToFrontOnFocus) | extra;
  return ImGui::Begin(name, nullptr, flags);
}

}  // namespace seedwood::editor
