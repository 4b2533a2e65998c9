#include "widgets/label_placer.h"

namespace seedwood::widgets {

bool LabelPlacer::place(ImDrawList& dl, ImVec2 anchor, ImU32 color, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  const float gap = 6.0f;
  const ImVec2 offsets[] = {{gap, gap * 0.5f},
                            {gap, -size.y - gap * 0.5f},
                            {-size.x - gap, gap * 0.5f},
                            {-size.x - gap, -size.y - gap * 0.5f},
                            {-size.x * 0.5f, gap + 4.0f},
                            {-size.x * 0.5f, -size.y - gap - 4.0f},
                            {gap, size.y + gap},
                            {gap, -2.0f * size.y - gap}};
  for (const ImVec2 o : offsets) {
    const Box b{{anchor.x + o.x - 1.0f, anchor.y + o.y - 1.0f}, {anchor.x + o.x + size.x + 1.0f, anchor.y + o.y + size.y + 1.0f}};
    bool free = true;
    for (const Box& p : placed_) {
      if (b.min.x < p.max.x && b.max.x > p.min.x && b.min.y < p.max.y && b.max.y > p.min.y) {
        free = false;
        break;
      }
    }
    if (!free) continue;
    placed_.push_back(b);
    dl.AddText({anchor.x + o.x, anchor.y + o.y}, color, text);
    return true;
  }
  return false;
}

}  // namespace seedwood::widgets
