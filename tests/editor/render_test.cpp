// Render tests through OSMesa: the same renderer the editor uses, offscreen. They check that an image
// holds a tree (silhouette coverage, leaf and bark colours) and that it matches a stored reference.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "forest/forest.h"
#include "io/load_scene.h"
#include "render/image_io.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"

namespace seedwood::editor {
namespace {

constexpr int kSize = 256;

struct Rendered {
  std::vector<uint8_t> withTree, background;
};

core::Mesh restMesh(const core::ForestDesc& forest) {
  core::Mesh mesh;
  core::Forest(forest).appendMesh(core::MeshDetail{}, mesh);  // no update yet: every tree at rest
  return mesh;
}

/// Renders the preset species with and without its tree (shadows off, so only the silhouette differs).
Rendered renderPreset(const std::string& name) {
  const auto scene = core::loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/species/" + name + ".json");
  EXPECT_TRUE(scene.ok()) << core::formatErrors(scene.errors());
  if (!scene) return {};
  OffscreenContext ctx;
  std::string error;
  EXPECT_TRUE(ctx.create(kSize, kSize, &error)) << error;
  Renderer renderer;
  EXPECT_TRUE(renderer.init(&error)) << error;
  RenderSettings settings;
  settings.shadows = false;
  Rendered out;
  renderer.draw(restMesh(scene.value().forest), scene.value().forest.camera, kSize, kSize, settings);
  out.withTree = ctx.readRgba();
  renderer.draw(core::Mesh{}, scene.value().forest.camera, kSize, kSize, settings);
  out.background = ctx.readRgba();
  renderer.shutdown();
  return out;
}

struct Census {
  double coverage = 0;      // fraction of pixels the tree changed
  double leafShare = 0;     // of those, green-dominant
  double barkShare = 0;     // of those, not green (brown or grey bark)
};

Census census(const Rendered& r) {
  Census c;
  size_t tree = 0, leaf = 0, bark = 0;
  for (size_t i = 0; i + 3 < r.withTree.size(); i += 4) {
    int diff = 0;
    for (int k = 0; k < 3; ++k) diff += std::abs(int(r.withTree[i + k]) - int(r.background[i + k]));
    if (diff < 24) continue;
    ++tree;
    if (diff < 90) continue;  // anti-aliased edges mix with the ground: classify solid pixels only
    const int red = r.withTree[i], green = r.withTree[i + 1], blue = r.withTree[i + 2];
    if (green * 4 > red * 5 + 24 && green * 4 > blue * 5 + 24) ++leaf;  // saturated green
    else ++bark;
  }
  const double n = static_cast<double>(kSize * kSize);
  c.coverage = static_cast<double>(tree) / n;
  const size_t solid = leaf + bark;
  c.leafShare = solid ? static_cast<double>(leaf) / static_cast<double>(solid) : 0;
  c.barkShare = solid ? static_cast<double>(bark) / static_cast<double>(solid) : 0;
  return c;
}

}  // namespace

TEST(Render, OakImageHoldsATreeWithLeavesAndBark) {
  const Census c = census(renderPreset("oak"));
  EXPECT_GT(c.coverage, 0.05) << "the framed tree should fill a good part of the image";
  EXPECT_LT(c.coverage, 0.8);
  EXPECT_GT(c.leafShare, 0.4) << "an oak in leaf is mostly green";
  EXPECT_GT(c.barkShare, 0.01) << "the trunk shows";
}

TEST(Render, WinterTreeIsBareBark) {
  const Census c = census(renderPreset("winter"));
  EXPECT_GT(c.coverage, 0.02);
  EXPECT_LT(c.leafShare, 0.05) << "a dead tree has no leaves";
  EXPECT_GT(c.barkShare, 0.9);
}

TEST(Render, EmptySceneIsSkyAndGroundOnly) {
  const Rendered r = renderPreset("bush");
  ASSERT_EQ(r.background.size(), size_t(kSize * kSize * 4));
  // Top row is sky (blue-ish), bottom row is ground (green-ish).
  const uint8_t* top = &r.background[(kSize / 2) * 4];
  const uint8_t* bottom = &r.background[((kSize - 1) * kSize + kSize / 2) * 4];
  EXPECT_GT(top[2], top[0]);
  EXPECT_GT(bottom[1], bottom[2]);
}

// Compares against tests/data/render/oak_256.png. Regenerate it on purpose with
// SEEDWOOD_UPDATE_REFERENCES=1 (then look at the image before committing it).
TEST(Render, OakMatchesTheReferenceImage) {
  const Rendered r = renderPreset("oak");
  const std::string ref = std::string(SEEDWOOD_SOURCE_DIR) + "/tests/data/render/oak_256.png";
  if (std::getenv("SEEDWOOD_UPDATE_REFERENCES")) {
    std::string error;
    ASSERT_TRUE(writePng(ref, kSize, kSize, r.withTree, &error)) << error;
  }
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load(ref.c_str(), &w, &h, &n, 4);
  ASSERT_NE(pixels, nullptr) << "missing reference " << ref;
  ASSERT_EQ(w, kSize);
  ASSERT_EQ(h, kSize);
  double sum = 0;
  size_t far = 0;
  for (size_t i = 0; i < r.withTree.size(); ++i) {
    if (i % 4 == 3) continue;
    const int d = std::abs(int(r.withTree[i]) - int(pixels[i]));
    sum += d;
    far += d > 40;
  }
  stbi_image_free(pixels);
  const double mean = sum / (kSize * kSize * 3.0);
  EXPECT_LT(mean, 2.0) << "mean channel difference to the reference";
  EXPECT_LT(static_cast<double>(far) / (kSize * kSize * 3.0), 0.01) << "share of very different channels";
}

}  // namespace seedwood::editor
