// Render tests through OSMesa: the same renderer the editor uses, offscreen. They check that an image
// holds a tree (silhouette coverage, leaf and bark colours) and that it matches a stored reference.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "forest/forest.h"
#include "lod/lod_budget.h"
#include "lod/lod_view.h"
#include "mesh/packed_rest_mesh.h"
#include "mesh/pose_rest_mesh.h"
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
  core::Forest(forest).appendMesh(core::unculledView(forest.camera), core::MeshDetail{}, mesh);  // no update yet: every tree at rest
  return mesh;
}

/// Draws each mesh from `cam` in one offscreen context and returns their RGBA images, in order.
std::vector<std::vector<uint8_t>> renderImages(std::initializer_list<const core::Mesh*> meshes, const core::Camera& cam,
                                               int width, int height, const RenderSettings& settings) {
  OffscreenContext ctx;
  std::string error;
  EXPECT_TRUE(ctx.create(width, height, &error)) << error;
  Renderer renderer;
  EXPECT_TRUE(renderer.init(&error)) << error;
  std::vector<std::vector<uint8_t>> out;
  for (const core::Mesh* mesh : meshes) {
    renderer.draw(*mesh, cam, width, height, settings);
    out.push_back(ctx.readRgba());
  }
  renderer.shutdown();
  return out;
}

/// Renders the preset species with and without its tree (shadows off, so only the silhouette differs).
Rendered renderPreset(const std::string& name) {
  const auto scene = core::loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/species/" + name + ".json");
  EXPECT_TRUE(scene.ok()) << core::formatErrors(scene.errors());
  if (!scene) return {};
  RenderSettings settings;
  settings.shadows = false;
  const core::Mesh tree = restMesh(scene.value().forest), empty;
  auto images = renderImages({&tree, &empty}, scene.value().forest.camera, kSize, kSize, settings);
  return Rendered{std::move(images[0]), std::move(images[1])};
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

// "At an unchanged look from the camera": the grove drawn under a budget of a fifteenth of its full-detail
// triangles against the full-detail image, compared at the scale a viewer judges a forest by (8 x 8 pixel
// blocks), and by its share of leaf-green pixels. Far twigs go, their foliage stays (docs/model.md §2.7).
TEST(Render, LodUnderATightBudgetLooksLikeFullDetail) {
  constexpr int kW = 480, kH = 270, kBlock = 8;
  const auto scene = core::loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json");
  ASSERT_TRUE(scene.ok()) << core::formatErrors(scene.errors());
  const core::ForestDesc& desc = scene.value().forest;
  core::Forest forest(desc);
  const core::LodView view = core::makeLodView(desc.camera, kW, kH);
  forest.update(0.0, 0.0, view);
  core::Mesh full, lod;
  forest.appendMesh(view, core::MeshDetail{}, full);
  core::LodBudget budget;
  budget.targetTriangles = full.triangleCount() / 15;
  for (int frame = 0; frame < 4; ++frame) {
    lod.clear();
    forest.appendMesh(view, &budget, lod);
  }
  ASSERT_LT(lod.triangleCount() * 12, full.triangleCount()) << "the budget must bite";

  const core::Mesh empty;
  const auto images = renderImages({&full, &lod, &empty}, desc.camera, kW, kH, RenderSettings{});
  ASSERT_EQ(images.size(), 3u);
  const std::vector<uint8_t>& a = images[0];
  const std::vector<uint8_t>& b = images[1];
  const std::vector<uint8_t>& ground = images[2];

  double blockDiff = 0;
  for (int by = 0; by < kH / kBlock; ++by) {
    for (int bx = 0; bx < kW / kBlock; ++bx) {
      for (int k = 0; k < 3; ++k) {
        double sa = 0, sb = 0;
        for (int y = by * kBlock; y < (by + 1) * kBlock; ++y) {
          for (int x = bx * kBlock; x < (bx + 1) * kBlock; ++x) {
            const size_t i = 4 * (static_cast<size_t>(y) * kW + static_cast<size_t>(x)) + static_cast<size_t>(k);
            sa += a[i], sb += b[i];
          }
        }
        blockDiff += std::fabs(sa - sb) / (kBlock * kBlock);
      }
    }
  }
  blockDiff /= (kW / kBlock) * (kH / kBlock) * 3.0;
  auto leafShare = [&ground](const std::vector<uint8_t>& img) {  // of the image, leaf-green pixels the trees made
    size_t leaf = 0;
    for (size_t i = 0; i + 3 < img.size(); i += 4) {
      int diff = 0;
      for (int k = 0; k < 3; ++k) diff += std::abs(int(img[i + k]) - int(ground[i + k]));
      const int red = img[i], green = img[i + 1], blue = img[i + 2];
      leaf += diff >= 24 && green * 4 > red * 5 + 24 && green * 4 > blue * 5 + 24 ? 1 : 0;
    }
    return static_cast<double>(leaf) / static_cast<double>(img.size() / 4);
  };
  RecordProperty("blockDifference", std::to_string(blockDiff));
  RecordProperty("leafShareFull", std::to_string(leafShare(a)));
  RecordProperty("leafShareLod", std::to_string(leafShare(b)));
  EXPECT_LT(blockDiff, 6.0) << "mean channel difference of 8 x 8 block means (of 255)";
  // The foliage stays (dropping far twigs with their leaves left bare trees: a share near 0). At this
  // budget the kept leaves grow to keep their area and overlap less than the full crown's: the crowns
  // read up to about twice as leafy (measured 2.1x), bounded here.
  EXPECT_GT(leafShare(b), 0.6 * leafShare(a)) << "share of leaf-green pixels";
  EXPECT_LT(leafShare(b), 2.5 * leafShare(a)) << "share of leaf-green pixels";
}


// The GPU path through the shader against the same rest meshes bent on the CPU (poseRestMesh, the CPU mesher's
// output for that pose and LOD within 1e-5 m) drawn by the CPU path: the grove in wind, a few frames in, under
// LOD, shadows on over the same fixed area (the GPU path fits its shadow map to the trees' bounding spheres, the
// CPU path to the mesh's box). The GPU path draws the packed rest meshes (core/mesh/packed_rest_mesh.h); so
// the image is also held against the packed meshes posed on the CPU (poseRestMesh of packRestMesh: the shader's
// decoding), which must be closer still. Set SEEDWOOD_RENDER_OUT to a folder to keep the images.
TEST(Render, GpuPathMatchesCpuMeshingOfTheSamePose) {
  constexpr int kW = 480, kH = 270;
  const auto scene = core::loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json");
  ASSERT_TRUE(scene.ok()) << core::formatErrors(scene.errors());
  const core::ForestDesc& desc = scene.value().forest;
  core::Forest forest(desc);
  core::GpuForest gpu;
  gpu.settings().keepFloatVertices = true;  // the float rest meshes, posed on the CPU below
  core::LodBudget budget;
  budget.targetTriangles = 150000;
  const core::LodView view = core::makeLodView(desc.camera, kW, kH);
  for (int frame = 0; frame < 20; ++frame) {
    forest.update(frame / 30.0, 1 / 30.0, view);
    gpu.prepare(forest, view, budget);
  }
  ASSERT_GT(gpu.drawn().size(), 1u);
  core::Mesh posed, posedPacked;
  size_t bones = 0;
  core::PackedRestMesh packed;
  for (const uint32_t i : gpu.drawn()) {
    const core::RestMesh& rest = gpu.restMesh(core::TreeId{i});
    const auto palette = gpu.palette().subspan(gpu.paletteOffset(core::TreeId{i}), rest.boneCount);
    core::poseRestMesh(rest, palette, posed);
    core::packRestMesh(rest, packed);
    core::poseRestMesh(packed, palette, posedPacked);
    bones += rest.boneCount;
  }
  ASSERT_GT(bones, gpu.drawn().size()) << "the trees sway: more than one palette entry per tree";

  OffscreenContext ctx;
  std::string error;
  ASSERT_TRUE(ctx.create(kW, kH, &error)) << error;
  Renderer renderer;
  ASSERT_TRUE(renderer.init(&error)) << error;
  RenderSettings settings;
  settings.shadowRadius = 40.0f;
  renderer.draw(posedPacked, desc.camera, kW, kH, settings);
  const std::vector<uint8_t> cpuPacked = ctx.readRgba();
  renderer.draw(posed, desc.camera, kW, kH, settings);
  const std::vector<uint8_t> cpu = ctx.readRgba();
  const size_t cpuBytes = renderer.stats().uploadedBytes;
  renderer.draw(gpu, desc.camera, kW, kH, settings);
  const std::vector<uint8_t> first = ctx.readRgba();
  const size_t firstBytes = renderer.stats().uploadedBytes;
  EXPECT_FALSE(renderer.stats().shadowReused) << "after a CPU-path draw the shadow map is drawn again";
  EXPECT_EQ(renderer.stats().triangles, posed.triangleCount());
  renderer.draw(gpu, desc.camera, kW, kH, settings);  // nothing rebuilt: only the palette is sent
  const std::vector<uint8_t> image = ctx.readRgba();
  const RenderStats again = renderer.stats();
  renderer.shutdown();
  EXPECT_EQ(again.meshBytes, 0u);
  EXPECT_TRUE(again.shadowReused) << "same trees, palette and light: the shadow map is kept (same image below)";
  EXPECT_EQ(again.paletteBytes, gpu.palette().size_bytes());
  EXPECT_LT(again.uploadedBytes * 100, cpuBytes) << "palette only";
  EXPECT_GT(firstBytes, again.uploadedBytes) << "the first draw uploads the rest meshes";
  if (const char* out = std::getenv("SEEDWOOD_RENDER_OUT")) {
    ASSERT_TRUE(writePng(std::string(out) + "/grove_cpu_path.png", kW, kH, cpu, &error)) << error;
    ASSERT_TRUE(writePng(std::string(out) + "/grove_gpu_path.png", kW, kH, image, &error)) << error;
  }
  ASSERT_EQ(image.size(), cpu.size());
  EXPECT_EQ(image, first);
  struct Difference {
    double mean = 0, far = 0;
  };
  const auto difference = [&](const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    double sum = 0;
    size_t far = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      if (i % 4 == 3) continue;
      const int d = std::abs(int(a[i]) - int(b[i]));
      sum += d;
      far += d > 40;
    }
    const double channels = kW * kH * 3.0;
    return Difference{sum / channels, static_cast<double>(far) / channels};
  };
  const Difference toFloat = difference(image, cpu), toPacked = difference(image, cpuPacked);
  RecordProperty("meanChannelDifference", std::to_string(toFloat.mean));
  RecordProperty("shareOfVeryDifferentChannels", std::to_string(toFloat.far));
  RecordProperty("meanChannelDifferenceToPackedOnCpu", std::to_string(toPacked.mean));
  EXPECT_LT(toFloat.mean, 0.5) << "mean channel difference (of 255)";
  EXPECT_LT(toFloat.far, 0.002) << "share of channels more than 40 apart";
  EXPECT_LT(toPacked.mean, 0.5) << "mean channel difference (of 255) to the packed meshes posed on the CPU";
  EXPECT_LT(toPacked.far, 0.002);
  EXPECT_LE(toPacked.mean, toFloat.mean) << "the shader decodes as core's decoding does";
}

// RenderSettings::shadowReuseFrames (the viewport's cheap mode on a software renderer): while the grove sways,
// the shadow map is drawn on one frame in three and kept, stale, on the two after; at 0 it is drawn whenever the
// casters move; once they stop, a stale map is drawn again, never kept as if it held them.
TEST(Render, ShadowMapIsKeptAtMostShadowReuseFramesWhileTheTreesMove) {
  constexpr int kW = 160, kH = 90;
  const auto scene = core::loadSceneFile(std::string(SEEDWOOD_PRESETS_DIR) + "/forests/grove.json");
  ASSERT_TRUE(scene.ok()) << core::formatErrors(scene.errors());
  const core::ForestDesc& desc = scene.value().forest;
  core::Forest forest(desc);
  core::GpuForest gpu;
  core::LodBudget budget;
  budget.targetTriangles = 20000;
  const core::LodView view = core::makeLodView(desc.camera, kW, kH);
  OffscreenContext ctx;
  std::string error;
  ASSERT_TRUE(ctx.create(kW, kH, &error)) << error;
  Renderer renderer;
  ASSERT_TRUE(renderer.init(&error)) << error;
  RenderSettings settings;
  settings.shadowRadius = 40.0f;  // the same light every frame
  int frame = 0;
  const auto drawFrame = [&](bool move) {
    if (move) {
      ++frame;
      forest.update(frame / 30.0, 1 / 30.0, view);
      gpu.prepare(forest, view, budget);
    }
    renderer.draw(gpu, desc.camera, kW, kH, settings);
    return renderer.stats();
  };
  for (const int reuse : {0, 2}) {
    settings.shadowReuseFrames = reuse;
    renderer.forgetRestMeshes();
    std::string pattern;
    for (int k = 0; k < 9; ++k) {
      const RenderStats st = drawFrame(true);
      EXPECT_FALSE(st.shadowReused) << "the trees sway: the casters moved";
      pattern += st.shadowStale ? 's' : 'D';
    }
    EXPECT_EQ(pattern, reuse == 0 ? "DDDDDDDDD" : "DssDssDss") << "D: drawn, s: kept stale";
  }
  // The trees stop after a stale frame: the next frame draws the map (it did not hold them), then keeps it.
  EXPECT_TRUE(renderer.stats().shadowStale);
  const RenderStats still = drawFrame(false);
  EXPECT_FALSE(still.shadowStale);
  EXPECT_FALSE(still.shadowReused) << "the stale map is drawn again";
  EXPECT_TRUE(drawFrame(false).shadowReused) << "nothing moved since: kept, up to date";
  renderer.shutdown();
}

}  // namespace seedwood::editor
