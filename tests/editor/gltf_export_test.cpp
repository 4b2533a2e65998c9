// glTF export (editor/export, docs/export.md): counts as `seedwood info`, per-branch attribution, round trip
// through tinygltf's reader, the skin's rest pose, the looping clip, LOD levels and the Khronos validator.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "run_command.h"
#include <nlohmann/json.hpp>

#include "export/branch_wind.h"
#include "export/export_mesh.h"
#include "export/gltf_export.h"
#include "export/gltf_model.h"
#include "export/gltf_read_back.h"
#include "forest/forest.h"
#include "io/load_scene.h"
#include "render/offscreen_context.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "skeleton/generate_skeleton.h"

namespace seedwood::editor {
namespace {

const char* const kSpecies[] = {"oak", "pine", "birch", "willow", "bush", "winter"};

using seedwood_test::preset;

std::filesystem::path tempDir() {
  auto dir = std::filesystem::temp_directory_path() / ("seedwood_gltf_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

core::ForestDesc load(const std::string& path, uint32_t seed = 1) {
  auto scene = core::loadSceneFile(path, seed);
  EXPECT_TRUE(static_cast<bool>(scene)) << path;
  return static_cast<bool>(scene) ? std::move(scene).value().forest : core::ForestDesc{};
}

using seedwood_test::Outcome;
Outcome run(const std::string& command) { return seedwood_test::runCommand(command); }

/// Floats of a float accessor of the model.
std::vector<float> readFloats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[static_cast<size_t>(accessor)];
  const tinygltf::BufferView& bv = m.bufferViews[static_cast<size_t>(a.bufferView)];
  const size_t comps = static_cast<size_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
  std::vector<float> out(a.count * comps);
  std::memcpy(out.data(), m.buffers[static_cast<size_t>(bv.buffer)].data.data() + bv.byteOffset + a.byteOffset,
              out.size() * sizeof(float));
  return out;
}

glm::mat4 nodeMatrix(const tinygltf::Node& n) {
  glm::mat4 t(1.0f), r(1.0f), s(1.0f);
  if (n.translation.size() == 3) {
    t[3] = glm::vec4(static_cast<float>(n.translation[0]), static_cast<float>(n.translation[1]),
                     static_cast<float>(n.translation[2]), 1.0f);
  }
  if (n.rotation.size() == 4) {
    r = glm::mat4_cast(glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                                 static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2])));
  }
  if (n.scale.size() == 3) {
    s = glm::mat4(1.0f);
    s[0][0] = static_cast<float>(n.scale[0]), s[1][1] = static_cast<float>(n.scale[1]), s[2][2] = static_cast<float>(n.scale[2]);
  }
  return t * r * s;
}

/// World matrices of every node of the default scene.
std::vector<glm::mat4> worldMatrices(const tinygltf::Model& m) {
  std::vector<glm::mat4> world(m.nodes.size(), glm::mat4(1.0f));
  std::vector<std::pair<int, glm::mat4>> stack;
  for (int n : m.scenes[0].nodes) stack.emplace_back(n, glm::mat4(1.0f));
  while (!stack.empty()) {
    auto [n, parent] = stack.back();
    stack.pop_back();
    world[static_cast<size_t>(n)] = parent * nodeMatrix(m.nodes[static_cast<size_t>(n)]);
    for (int c : m.nodes[static_cast<size_t>(n)].children) stack.emplace_back(c, world[static_cast<size_t>(n)]);
  }
  return world;
}

bool sameVertices(const core::MeshPart& a, const core::MeshPart& b) {
  return a.vertices.size() == b.vertices.size() && a.indices.size() == b.indices.size() &&
         (a.vertices.empty() ||
          std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(core::MeshVertex)) == 0) &&
         (a.indices.empty() || std::memcmp(a.indices.data(), b.indices.data(), a.indices.size() * sizeof(uint32_t)) == 0);
}

}  // namespace

// The branch-by-branch mesh is the mesher's full-detail mesh byte for byte, so the export draws what
// Seedwood draws and the attribution is exact.
TEST(GltfExport, BranchByBranchMeshIsTheFullDetailMesh) {
  for (const char* name : kSpecies) {
    const core::ForestDesc f = load(preset(std::string("species/") + name + ".json"), 7);
    core::Skeleton s;
    core::generateSkeleton(f.species[0].params, 7, s);
    core::Pose pose;
    core::restPose(s, pose);
    std::vector<core::BranchFrame> frames;
    core::forwardKinematics(s, pose, core::BranchFrame{}, 1.0f, frames);
    core::Mesh reference;
    core::buildMesh(s, frames, 1.0f, core::MeshDetail{}, reference);
    ExportMesh em;
    buildExportMesh(s, frames, fullDetailLod(s, frames), em);
    EXPECT_TRUE(sameVertices(em.mesh.bark, reference.bark)) << name;
    EXPECT_TRUE(sameVertices(em.mesh.leaves, reference.leaves)) << name;
    // Every vertex of a branch is within the branch's reach from its pivot; leaves hang on leaf-bearing branches.
    for (size_t v = 0; v < em.mesh.bark.vertices.size(); ++v) {
      const core::Branch& b = s.branches[em.barkBranch[v]];
      const float reach = b.length + b.baseDiameter + b.wobble + 1e-3f;
      EXPECT_LE(glm::length(em.mesh.bark.vertices[v].position - frames[em.barkBranch[v]].origin), reach) << name;
    }
    for (size_t v = 0; v < em.leafBranch.size(); ++v) {
      EXPECT_GT(s.branches[em.leafBranch[v]].leafCount, 0u) << name;
    }
  }
}

// Vertex and triangle counts equal `seedwood info`'s, for a species and a whole forest.
TEST(GltfExport, CountsEqualSeedwoodInfo) {
  for (const std::string& file : {preset("species/oak.json"), preset("forests/grove.json")}) {
    const Outcome info = run(std::string("'") + SEEDWOOD_EXE + "' info --json '" + file + "'");
    ASSERT_EQ(info.code, 0) << info.out;
    const auto j = nlohmann::json::parse(info.out);
    tinygltf::Model m;
    GltfExportStats st;
    std::string error;
    ASSERT_TRUE(buildGltfModel(load(file), GltfExportOptions{}, m, &st, &error)) << error;
    EXPECT_EQ(st.vertices, j["total"]["vertices"].get<size_t>()) << file;
    EXPECT_EQ(st.triangles, j["total"]["triangles"].get<size_t>()) << file;
    EXPECT_EQ(st.trees, j["total"]["trees"].get<size_t>()) << file;
    // And what the file's primitives hold adds up to the same.
    size_t vertices = 0, triangles = 0;
    for (const tinygltf::Node& n : m.nodes) {
      if (n.mesh < 0) continue;
      for (const auto& p : m.meshes[static_cast<size_t>(n.mesh)].primitives) {
        vertices += m.accessors[static_cast<size_t>(p.attributes.at("POSITION"))].count;
        triangles += m.accessors[static_cast<size_t>(p.indices)].count / 3;
      }
    }
    EXPECT_EQ(vertices, st.vertices);
    EXPECT_EQ(triangles, st.triangles);
  }
}

// Written as GLB and as .gltf, read back by tinygltf: the same positions (z up → y up), bit for bit.
TEST(GltfExport, RoundTripThroughTinygltfKeepsPositions) {
  const core::ForestDesc f = load(preset("species/birch.json"), 3);
  core::Skeleton s;
  core::generateSkeleton(f.species[0].params, 3, s);
  core::Pose pose;
  core::restPose(s, pose);
  std::vector<core::BranchFrame> frames;
  core::forwardKinematics(s, pose, core::BranchFrame{}, 1.0f, frames);
  core::Mesh reference;
  core::buildMesh(s, frames, 1.0f, core::MeshDetail{}, reference);
  for (const bool binary : {true, false}) {
    GltfExportOptions o;
    o.binary = binary;
    const std::string path = (tempDir() / (binary ? "birch.glb" : "birch.gltf")).string();
    std::string error;
    GltfExportStats st;
    ASSERT_TRUE(exportGltf(f, o, path, &st, &error)) << error;
    EXPECT_EQ(st.bytes, std::filesystem::file_size(path));
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    const bool ok = binary ? loader.LoadBinaryFromFile(&m, &err, &warn, path) : loader.LoadASCIIFromFile(&m, &err, &warn, path);
    ASSERT_TRUE(ok) << err;
    ASSERT_EQ(m.meshes.size(), 1u);
    ASSERT_EQ(m.meshes[0].primitives.size(), 2u);
    const core::MeshPart* parts[2] = {&reference.bark, &reference.leaves};
    for (int k = 0; k < 2; ++k) {
      const auto& prim = m.meshes[0].primitives[static_cast<size_t>(k)];
      const std::vector<float> pos = readFloats(m, prim.attributes.at("POSITION"));
      ASSERT_EQ(pos.size(), 3 * parts[k]->vertices.size());
      size_t mismatches = 0;
      for (size_t v = 0; v < parts[k]->vertices.size(); ++v) {
        const glm::vec3 e = toGltf(parts[k]->vertices[v].position);
        if (pos[3 * v] != e.x || pos[3 * v + 1] != e.y || pos[3 * v + 2] != e.z) ++mismatches;
      }
      EXPECT_EQ(mismatches, 0u) << (binary ? "glb" : "gltf") << " primitive " << k;
      const auto& mat = m.materials[static_cast<size_t>(prim.material)];
      EXPECT_EQ(mat.alphaMode, k == 0 ? "OPAQUE" : "MASK");
      EXPECT_GE(mat.pbrMetallicRoughness.baseColorTexture.index, 0);
      for (const char* attr : {"NORMAL", "TEXCOORD_0", "TEXCOORD_1", "TEXCOORD_2", "COLOR_0", "COLOR_1", "_BRANCH",
                               "_PIVOT", "_AXIS", "_WIND"}) {
        EXPECT_TRUE(prim.attributes.count(attr)) << attr;
      }
      EXPECT_EQ(prim.attributes.count("_LEAF_ANCHOR"), k == 1 ? 1u : 0u);
    }
    // The images decode (stb_image through tinygltf): a leaf mask with transparent and opaque texels.
    ASSERT_EQ(m.images.size(), 2u);
    const tinygltf::Image& leaf = m.images[1];
    ASSERT_GT(leaf.width, 0);
    size_t opaque = 0, clear = 0;
    for (size_t i = 3; i < leaf.image.size(); i += 4) (leaf.image[i] > 127 ? opaque : clear)++;
    EXPECT_GT(opaque, leaf.image.size() / 40);
    EXPECT_GT(clear, leaf.image.size() / 40);
  }
}

// --skin: one joint per branch, and the skinned rest pose (node hierarchy × inverse bind matrices) is the mesh.
TEST(GltfExport, SkinJointsAreBranchesAndRestSkinningIsTheMesh) {
  for (const std::string& file : {preset("species/oak.json"), preset("forests/grove.json")}) {
    const core::ForestDesc f = load(file);
    GltfExportOptions o;
    o.skin = true;
    tinygltf::Model m;
    std::string error;
    GltfExportStats st;
    ASSERT_TRUE(buildGltfModel(f, o, m, &st, &error)) << error;
    ASSERT_EQ(m.skins.size(), f.trees.size());
    const std::vector<glm::mat4> world = worldMatrices(m);
    for (size_t t = 0; t < f.trees.size(); ++t) {
      core::Skeleton s;
      core::generateSkeleton(f.species[f.trees[t].species].params, f.trees[t].seed, s);
      const tinygltf::Skin& skin = m.skins[t];
      EXPECT_EQ(skin.joints.size(), s.branches.size());
      const std::vector<float> ibm = readFloats(m, skin.inverseBindMatrices);
      // The tree's placement: the trunk joint's parent node.
      int treeNode = -1;
      for (size_t n = 0; n < m.nodes.size(); ++n) {
        for (int c : m.nodes[n].children) treeNode = c == skin.joints[0] ? static_cast<int>(n) : treeNode;
      }
      ASSERT_GE(treeNode, 0);
      const glm::mat4 placement = world[static_cast<size_t>(treeNode)];
      // The mesh node using this skin.
      for (const tinygltf::Node& node : m.nodes) {
        if (node.skin != static_cast<int>(t) || node.mesh < 0) continue;
        float worst = 0;
        for (const auto& prim : m.meshes[static_cast<size_t>(node.mesh)].primitives) {
          const std::vector<float> pos = readFloats(m, prim.attributes.at("POSITION"));
          const std::vector<float> branch = readFloats(m, prim.attributes.at("_BRANCH"));
          for (size_t v = 0; v < branch.size(); ++v) {
            const auto j = static_cast<size_t>(branch[v]);
            const glm::mat4 bind = glm::make_mat4(ibm.data() + 16 * j);
            const glm::vec4 p(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1.0f);
            const glm::vec4 skinned = world[static_cast<size_t>(skin.joints[j])] * bind * p;
            const glm::vec4 placed = placement * p;
            worst = std::max(worst, glm::length(glm::vec3(skinned - placed)));
          }
        }
        EXPECT_LT(worst, 1e-4f) << file << " tree " << t;
      }
    }
  }
}

// --wind-clip: one channel per joint, first and last keys equal (the clip loops), and the wrap from the last
// key to the first is no larger a step than the clip's own steps.
TEST(GltfExport, WindClipLoopsWithoutAJump) {
  const core::ForestDesc f = load(preset("species/willow.json"));
  GltfExportOptions o;
  o.skin = true;
  o.windClipSeconds = 3.7;  // deliberately not a whole number of the wind's periods
  tinygltf::Model m;
  std::string error;
  GltfExportStats st;
  ASSERT_TRUE(buildGltfModel(f, o, m, &st, &error)) << error;
  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& a = m.animations[0];
  ASSERT_EQ(a.channels.size(), m.skins[0].joints.size());
  const std::vector<float> times = readFloats(m, a.samplers[0].input);
  EXPECT_FLOAT_EQ(times.front(), 0.0f);
  EXPECT_NEAR(times.back(), 3.7f, 1e-5f);
  float worstWrap = 0, largestStep = 0, largestMotion = 0;
  for (const auto& sampler : a.samplers) {
    const std::vector<float> q = readFloats(m, sampler.output);
    const size_t keys = q.size() / 4;
    auto quat = [&](size_t k) { return glm::quat(q[4 * k + 3], q[4 * k], q[4 * k + 1], q[4 * k + 2]); };
    auto angle = [](glm::quat x, glm::quat y) { return 2.0f * std::acos(std::min(1.0f, std::fabs(glm::dot(x, y)))); };
    worstWrap = std::max(worstWrap, angle(quat(0), quat(keys - 1)));
    for (size_t k = 1; k < keys; ++k) {
      largestStep = std::max(largestStep, angle(quat(k - 1), quat(k)));
      largestMotion = std::max(largestMotion, angle(quat(0), quat(k)));
    }
  }
  EXPECT_GT(largestMotion, 0.01f) << "the wind moves the branches";
  EXPECT_LT(worstWrap, 1e-3f) << "first and last keys match";
  EXPECT_LT(worstWrap, 0.1f * largestStep);
  // The pulsation was rounded to a whole number of periods in the clip.
  const double periods = st.clipPulsation * 3.7 / (2.0 * M_PI);
  EXPECT_NEAR(periods, std::round(periods), 1e-4);
}

// --lod 1 2 4: three meshes, each at most 1/N of the full triangles and not far below, leaf area kept.
TEST(GltfExport, LodLevelsHalveTheTrianglesAndKeepTheFoliageArea) {
  const core::ForestDesc f = load(preset("species/oak.json"));
  GltfExportOptions o;
  o.lodDivisors = {1, 2, 4};
  tinygltf::Model m;
  std::string error;
  GltfExportStats st;
  ASSERT_TRUE(buildGltfModel(f, o, m, &st, &error)) << error;
  ASSERT_EQ(m.meshes.size(), 3u);
  ASSERT_EQ(m.extensionsUsed, std::vector<std::string>{"MSFT_lod"});
  auto triangles = [&](const tinygltf::Mesh& mesh) {
    size_t n = 0;
    for (const auto& p : mesh.primitives) n += m.accessors[static_cast<size_t>(p.indices)].count / 3;
    return n;
  };
  auto leafArea = [&](const tinygltf::Mesh& mesh) {
    const auto& p = mesh.primitives.back();
    const std::vector<float> pos = readFloats(m, p.attributes.at("POSITION"));
    double area = 0;
    for (size_t q = 0; q + 11 < pos.size(); q += 12) {
      const glm::vec3 a(pos[q], pos[q + 1], pos[q + 2]), b(pos[q + 3], pos[q + 4], pos[q + 5]),
          d(pos[q + 9], pos[q + 10], pos[q + 11]);
      area += glm::length(glm::cross(b - a, d - a));
    }
    return area;
  };
  const size_t full = triangles(m.meshes[0]);
  EXPECT_EQ(full, st.triangles);
  for (size_t l = 1; l < 3; ++l) {
    const size_t target = full / (l == 1 ? 2 : 4);
    EXPECT_LE(triangles(m.meshes[l]), target) << "LOD" << l;
    EXPECT_GE(triangles(m.meshes[l]), target * 8 / 10) << "LOD" << l;
    EXPECT_NEAR(leafArea(m.meshes[l]) / leafArea(m.meshes[0]), 1.0, 0.15) << "LOD" << l;
    std::printf("LOD%zu: %zu triangles (full %zu, target %zu), leaf area %.3f of full\n", l, triangles(m.meshes[l]), full,
                target, leafArea(m.meshes[l]) / leafArea(m.meshes[0]));
  }
  // The base node lists the two others and three decreasing screen coverages.
  const tinygltf::Node* base = nullptr;
  for (const auto& n : m.nodes) base = n.extensions.count("MSFT_lod") ? &n : base;
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(base->extensions.at("MSFT_lod").Get("ids").ArrayLen(), 2u);
  const tinygltf::Value& cov = base->extras.Get("MSFT_screencoverage");
  ASSERT_EQ(cov.ArrayLen(), 3u);
  EXPECT_GT(cov.Get(0).GetNumberAsDouble(), cov.Get(1).GetNumberAsDouble());
  EXPECT_GT(cov.Get(1).GetNumberAsDouble(), cov.Get(2).GetNumberAsDouble());
  std::printf("MSFT_screencoverage: %.4f %.4f %.4f\n", cov.Get(0).GetNumberAsDouble(), cov.Get(1).GetNumberAsDouble(),
              cov.Get(2).GetNumberAsDouble());
}

TEST(GltfExport, RefusesBadOptionsWithAMessage) {
  const core::ForestDesc f = load(preset("forests/grove.json"));
  GltfExportOptions o;
  o.tree = 99;
  EXPECT_NE(checkGltfExportOptions(f, o).find("no such tree"), std::string::npos);
  o = {};
  o.windClipSeconds = 2;
  EXPECT_NE(checkGltfExportOptions(f, o).find("--skin"), std::string::npos);
  o = {};
  o.lodDivisors = {1, 4, 2};
  EXPECT_NE(checkGltfExportOptions(f, o).find("increasing"), std::string::npos);
  const Outcome r = run(std::string("'") + SEEDWOOD_EXE + "' export-gltf '" + preset("species/oak.json") + "' -o x.obj");
  EXPECT_EQ(r.code, 2) << r.out;
}

// The Khronos validator (npm gltf-validator, installed by tools/gltf_validate) reports no error on the export
// of every preset species and of a forest, with and without skin and clip.
TEST(GltfExport, KhronosValidatorReportsNoErrors) {
  const std::string validator = std::string(SEEDWOOD_SOURCE_DIR) + "/build/npm/node_modules/gltf-validator";
  if (!std::filesystem::exists(validator) || run("node --version").code != 0) {
    GTEST_SKIP() << "gltf-validator not installed: run tools/gltf_validate first";
  }
  const auto dir = tempDir();
  std::string files;
  int k = 0;
  auto exportTo = [&](const std::string& in, const std::string& flags, const std::string& ext) {
    const std::string out = (dir / ("v" + std::to_string(k++) + ext)).string();
    const Outcome r = run(std::string("'") + SEEDWOOD_EXE + "' export-gltf '" + in + "' -o '" + out + "' " + flags);
    EXPECT_EQ(r.code, 0) << r.out;
    files += " '" + out + "'";
  };
  for (const char* name : kSpecies) {
    const std::string in = preset(std::string("species/") + name + ".json");
    exportTo(in, "", ".glb");
    exportTo(in, "--skin --wind-clip 2 --lod 1 2 4", ".glb");
  }
  exportTo(preset("species/oak.json"), "--skin", ".gltf");
  exportTo(preset("forests/grove.json"), "", ".glb");
  exportTo(preset("forests/grove.json"), "--skin --wind-clip 1", ".glb");
  const Outcome r = run("node '" + std::string(SEEDWOOD_SOURCE_DIR) + "/tools/gltf_validate.js'" + files);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("validator failed"), std::string::npos) << r.out;
  std::printf("%s", r.out.c_str());
}

}  // namespace seedwood::editor

namespace seedwood::editor {

// The export read back by tinygltf and drawn by Seedwood's renderer looks like the tree drawn directly: the
// same geometry (positions, normals, UVs from the file), bark colour from the embedded texture's mean.
// SEEDWOOD_EXPORT_SCREENSHOT=path keeps the picture (docs/img/export_gltf_oak.png).
TEST(GltfExport, RenderedBackLooksLikeTheTree) {
  const core::ForestDesc f = load(preset("species/oak.json"));
  const std::string path = (tempDir() / "oak_back.glb").string();
  std::string error;
  ASSERT_TRUE(exportGltf(f, GltfExportOptions{}, path, nullptr, &error)) << error;
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, path)) << err;
  core::Mesh back;
  ASSERT_TRUE(meshFromGltf(m, back, &error)) << error;
  core::Forest live(f);
  core::Mesh direct;
  live.appendMesh(core::unculledView(f.camera), core::MeshDetail{}, direct);
  EXPECT_EQ(back.vertexCount(), direct.vertexCount());
  EXPECT_EQ(back.triangleCount(), direct.triangleCount());

  constexpr int kW = 480, kH = 360;
  OffscreenContext ctx;
  ASSERT_TRUE(ctx.create(kW, kH, &error)) << error;
  Renderer renderer;
  ASSERT_TRUE(renderer.init(&error)) << error;
  RenderSettings settings;
  renderer.draw(back, f.camera, kW, kH, settings);
  const std::vector<uint8_t> a = ctx.readRgba();
  renderer.draw(direct, f.camera, kW, kH, settings);
  const std::vector<uint8_t> b = ctx.readRgba();
  ASSERT_EQ(a.size(), b.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); i += 4) {
    int d = 0;
    for (size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(static_cast<int>(a[i + c]) - static_cast<int>(b[i + c])));
    differ += d > 40 ? 1 : 0;
  }
  const double share = static_cast<double>(differ) / static_cast<double>(a.size() / 4);
  std::printf("rendered back vs direct: %.2f %% of pixels differ by more than 40/255\n", 100.0 * share);
  EXPECT_LT(share, 0.03);
  if (const char* keep = std::getenv("SEEDWOOD_EXPORT_SCREENSHOT")) {
    ASSERT_TRUE(writePng(keep, kW, kH, a, &error)) << error;
  }
}

}  // namespace seedwood::editor
