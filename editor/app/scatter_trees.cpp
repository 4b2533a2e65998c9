#include "app/scatter_trees.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "math/rng.h"

namespace seedwood::editor {
namespace {

/// Most candidates drawn per tree asked for, before giving up on a full region.
constexpr uint32_t kAttemptsPerTree = 60;

/// A uniform grid of cell size spacing / sqrt(2) over the kept points, for the nearest-neighbour test.
struct SpacingGrid {
  glm::vec2 origin;
  float cell;
  int cols, rows;
  std::vector<std::vector<glm::vec2>> cells;

  SpacingGrid(glm::vec2 lo, glm::vec2 hi, float spacing) : origin(lo), cell(spacing) {
    cols = std::clamp(static_cast<int>(std::ceil((hi.x - lo.x) / cell)) + 1, 1, 4096);
    rows = std::clamp(static_cast<int>(std::ceil((hi.y - lo.y) / cell)) + 1, 1, 4096);
    cell = std::max({cell, (hi.x - lo.x) / static_cast<float>(cols - 1 > 0 ? cols - 1 : 1),
                     (hi.y - lo.y) / static_cast<float>(rows - 1 > 0 ? rows - 1 : 1)});
    cells.resize(static_cast<size_t>(cols) * static_cast<size_t>(rows));
  }
  [[nodiscard]] glm::ivec2 at(glm::vec2 p) const {
    return {std::clamp(static_cast<int>(std::floor((p.x - origin.x) / cell)), 0, cols - 1),
            std::clamp(static_cast<int>(std::floor((p.y - origin.y) / cell)), 0, rows - 1)};
  }
  void add(glm::vec2 p) {
    const glm::ivec2 c = at(p);
    cells[static_cast<size_t>(c.y) * static_cast<size_t>(cols) + static_cast<size_t>(c.x)].push_back(p);
  }
  /// Whether some kept point is closer than `spacing` to `p` (the cell is at least the spacing wide).
  [[nodiscard]] bool near(glm::vec2 p, float spacing) const {
    const glm::ivec2 c = at(p);
    for (int y = std::max(0, c.y - 1); y <= std::min(rows - 1, c.y + 1); ++y) {
      for (int x = std::max(0, c.x - 1); x <= std::min(cols - 1, c.x + 1); ++x) {
        for (const glm::vec2 q : cells[static_cast<size_t>(y) * static_cast<size_t>(cols) + static_cast<size_t>(x)]) {
          if (glm::distance(p, q) < spacing) return true;
        }
      }
    }
    return false;
  }
};

void bounds(const ScatterRequest& r, glm::vec2& lo, glm::vec2& hi) {
  if (r.shape == ScatterRequest::Shape::Circle) {
    const float radius = glm::distance(r.a, r.b);
    lo = r.a - glm::vec2(radius);
    hi = r.a + glm::vec2(radius);
  } else {
    lo = glm::min(r.a, r.b);
    hi = glm::max(r.a, r.b);
  }
}

}  // namespace

bool insideScatterRegion(const ScatterRequest& r, glm::vec2 p) {
  if (r.shape == ScatterRequest::Shape::Circle) return glm::distance(p, r.a) <= glm::distance(r.a, r.b);
  const glm::vec2 lo = glm::min(r.a, r.b), hi = glm::max(r.a, r.b);
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
}

ScatterResult scatterTrees(const core::ForestDesc& forest, const ScatterRequest& r) {
  ScatterResult out;
  std::vector<uint32_t> species;
  for (const uint32_t s : r.species) {
    if (s < forest.species.size()) species.push_back(s);
  }
  if (species.empty() || r.count == 0 || !(r.spacing > 0.0f)) return out;
  glm::vec2 lo, hi;
  bounds(r, lo, hi);
  if (!(hi.x - lo.x < 1e5f && hi.y - lo.y < 1e5f)) return out;
  const float spacing = std::max(r.spacing, 1e-3f);
  SpacingGrid grid(lo - glm::vec2(spacing), hi + glm::vec2(spacing), spacing);
  if (r.avoidExisting) {
    for (const core::TreeInstance& t : forest.trees) {
      const glm::vec2 p(t.transform.position);
      if (p.x >= lo.x - spacing && p.x <= hi.x + spacing && p.y >= lo.y - spacing && p.y <= hi.y + spacing) grid.add(p);
    }
  }
  uint32_t freshSeed = 1;
  for (const core::TreeInstance& t : forest.trees) freshSeed = std::max(freshSeed, t.seed + 1);
  core::Rng rng(core::deriveSeed(r.seed, 0x5CA7));
  const uint32_t maxAttempts = std::min<uint64_t>(uint64_t{r.count} * kAttemptsPerTree, 10000000u);
  while (out.trees.size() < r.count && out.attempts < maxAttempts) {
    ++out.attempts;
    const glm::vec2 p{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y)};
    if (!insideScatterRegion(r, p) || grid.near(p, spacing)) continue;
    grid.add(p);
    core::TreeInstance t;
    const uint32_t pick = species[out.trees.size() % species.size()];
    t.species = pick;
    t.seed = freshSeed++;
    t.transform.position = {p.x, p.y, 0.0f};
    t.transform.yaw = rng.uniform(0.0f, 360.0f);
    out.trees.push_back(t);
  }
  return out;
}

}  // namespace seedwood::editor
