// forest_walk: a small game on the installed Seedwood SDK (docs/runtime.md walks through it). It loads
// a seed pack from memory (or a JSON forest whose species come through a resolver, as a game's asset
// system would hand them over),
// walks a camera through it with a triangle budget, grabs the branch under the screen centre and lets
// it go, and draws the two merged meshes with plain OpenGL 3.3 and its own shaders. Built twice: with a
// GLFW window, and headless on OSMesa (FOREST_WALK_HEADLESS), writing the last frame to a PNG.
//   forest_walk FOREST.swpack|FOREST.json [--frames N] [--budget TRIANGLES] [--size W H] [--png OUT.png]
//               [--no-ground]
// Frame 0 is the forest as loaded, at rest, from its own camera; each frame after walks 0.4 m forward.
#define GL_GLEXT_PROTOTYPES
#ifdef FOREST_WALK_HEADLESS
#include <GL/osmesa.h>
#else
#include <GLFW/glfw3.h>
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cinttypes>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <seedwood/seedwood.h>

namespace sw = seedwood::core;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Shaders of our own, over the documented vertex format (MeshVertex: position, normal, uv, RGBA8).
const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aColor;
uniform mat4 uViewProj;
out vec3 vNormal; out vec2 vUv; out vec4 vColor;
void main() { vNormal = aNormal; vUv = aUv; vColor = aColor; gl_Position = uViewProj * vec4(aPosition, 1.0); })";
const char* kBark = R"(#version 330 core
in vec3 vNormal; in vec2 vUv; in vec4 vColor; out vec4 frag;
const vec3 kSun = normalize(vec3(-0.6, 0.5, 0.5));
void main() { float l = 0.35 + 0.65 * max(dot(normalize(vNormal), kSun), 0.0); frag = vec4(vColor.rgb * l, 1.0); })";
const char* kLeaf = R"(#version 330 core
in vec3 vNormal; in vec2 vUv; in vec4 vColor; out vec4 frag;
const vec3 kSun = normalize(vec3(-0.6, 0.5, 0.5));
void main() {
  float x = abs(vUv.x * 2.0 - 1.0), y = clamp((vUv.y - 0.08) / 0.92, 0.0, 1.0);   // across, along the blade
  float halfWidth = mix(0.3, 1.0, vColor.a) * sin(3.14159 * pow(y, mix(0.6, 0.9, vColor.a)));  // alpha = shape
  if (vUv.y < 0.08 ? x > 0.05 : x > halfWidth) discard;                                    // a stalk, a blade
  float l = 0.45 + 0.55 * abs(dot(normalize(vNormal), kSun));                                 // lit from both sides
  frag = vec4(vColor.rgb * l, 1.0);
})";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    std::fprintf(stderr, "shader: %s\n", log);
  }
  return s;
}

GLuint program(const char* fragment) {
  const GLuint p = glCreateProgram();
  glAttachShader(p, compile(GL_VERTEX_SHADER, kVertex));
  glAttachShader(p, compile(GL_FRAGMENT_SHADER, fragment));
  glLinkProgram(p);
  return p;
}

/// One mesh part on the GPU: a vertex array with the MeshVertex layout, refilled every frame.
struct GpuPart {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei indices = 0;
  void create() {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ibo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    const GLsizei stride = sizeof(sw::MeshVertex);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(sw::MeshVertex, position)));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(sw::MeshVertex, normal)));
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(sw::MeshVertex, uv)));
    glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(sw::MeshVertex, color)));
    for (GLuint a = 0; a < 4; ++a) glEnableVertexAttribArray(a);
  }
  void upload(const sw::MeshPart& part) {
    glBindVertexArray(vao);                // binds the index buffer (vertex array state) ...
    glBindBuffer(GL_ARRAY_BUFFER, vbo);    // ... but not the vertex buffer (global state)
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(part.vertices.size() * sizeof(sw::MeshVertex)),
                 part.vertices.data(), GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(part.indices.size() * sizeof(uint32_t)),
                 part.indices.data(), GL_STREAM_DRAW);
    indices = static_cast<GLsizei>(part.indices.size());
  }
  void draw(GLuint prog, const glm::mat4& viewProj) const {
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "uViewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr);
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: forest_walk FOREST.swpack|FOREST.json [--frames N] [--budget N] [--size W H] [--png OUT.png] [--no-ground]\n");
    return 2;
  }
  int frames = 240, width = 960, height = 540;
  size_t budget = 150000;
  std::string png;
  bool ground = true;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--budget" && i + 1 < argc) budget = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--size" && i + 2 < argc) width = std::atoi(argv[++i]), height = std::atoi(argv[++i]);
    else if (a == "--png" && i + 1 < argc) png = argv[++i];
    else if (a == "--no-ground") ground = false;
  }

  // The game's asset system, here: every file read into memory once. Seedwood never sees a path:
  // a seed pack is handed over as bytes; a JSON forest's species come through a resolver.
  const std::string forestPath = argv[1];
  const std::string bytes = readFile(forestPath);
  const std::span<const std::byte> memory(reinterpret_cast<const std::byte*>(bytes.data()), bytes.size());
  std::map<std::string, std::string> assets;
  const sw::Expected<sw::ForestDesc> desc = [&] {
    if (sw::isSeedPack(memory)) return sw::loadPack(memory, forestPath);
    const std::string dir = forestPath.substr(0, forestPath.find_last_of('/') + 1);
    const sw::SpeciesResolver resolve = [&](const std::string& path) -> sw::Expected<sw::ResolvedSpecies> {
      if (!assets.count(path)) assets[path] = readFile(dir + path);
      if (assets[path].empty()) return sw::Expected<sw::ResolvedSpecies>::failure({sw::LoadError{path, "", "no such asset"}});
      return sw::ResolvedSpecies{path, assets[path]};
    };
    return sw::parseForest(bytes, forestPath, resolve);
  }();
  if (!desc) {
    std::fputs(sw::formatErrors(desc.errors()).c_str(), stderr);
    return 1;
  }
  sw::Forest forest(desc.value());
  sw::ThreadPool pool(2);
  forest.setJobSystem(&pool);
  for (uint32_t t = 0; t < forest.treeCount(); ++t) {
    std::printf("tree %u %016" PRIx64 "\n", t, sw::hashSkeleton(forest.skeleton(sw::TreeId{t})));
  }

#ifdef FOREST_WALK_HEADLESS
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 4);
  if (context == nullptr || !OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, width, height)) {
    std::fprintf(stderr, "no OpenGL 3.3 core context from OSMesa\n");
    return 1;
  }
#else
  if (!glfwInit()) return 1;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(width, height, "forest_walk", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "no window (no display?): try forest_walk_headless\n");
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
#endif
  const GLuint barkProgram = program(kBark), leafProgram = program(kLeaf);
  GpuPart bark, leaves, floor;
  bark.create();
  leaves.create();
  floor.create();
  if (ground) {  // a 2 km square of grass at z = 0, lit like the bark
    sw::MeshPart quad;
    for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      quad.vertices.push_back(sw::MeshVertex{glm::vec3(1000.0f * c, 0.0f), glm::vec3(0, 0, 1), c, 0xff509678u});
    }
    quad.indices = {0, 1, 2, 0, 2, 3};
    floor.upload(quad);
  }
  glEnable(GL_DEPTH_TEST);

  sw::LodBudget lod;
  lod.targetTriangles = budget;
  sw::Mesh mesh;
  sw::Camera camera = desc.value().camera;
  const glm::vec3 forward = glm::normalize(glm::vec3(camera.target - sw::cameraEye(camera)) * glm::vec3(1, 1, 0));
  glm::vec3 grabTarget(0.0f);
  for (int k = 0; k < frames; ++k) {
#ifndef FOREST_WALK_HEADLESS
    if (glfwWindowShouldClose(window)) break;
    glfwGetFramebufferSize(window, &width, &height);
#endif
    const double time = k / 60.0;
    camera.target += (k > 0 ? 0.4f : 0.0f) * forward;
    // The game's own matrices (z-up world): Seedwood derives its LOD view from them.
    const glm::mat4 view = sw::cameraView(camera);
    const glm::mat4 projection = sw::cameraProjection(camera, static_cast<float>(width) / static_cast<float>(height));
    const sw::LodView lodView = sw::makeLodView(view, projection, static_cast<float>(height));

    // Touch: a quarter of the way in, grab what is under the screen centre and lift it; let go at half.
    if (k == frames / 4 && k > 0) {
      const sw::Ray ray = sw::cameraRay(camera, 0.5f * width, 0.5f * height, static_cast<float>(width), static_cast<float>(height));
      if (const auto hit = sw::pickBranch(forest, ray)) {
        grabTarget = hit->point;
        forest.grab(hit->tree, hit->branch, grabTarget);
        std::printf("grabbed tree %u branch %u at %.1f m\n", hit->tree.value, hit->branch, hit->distance);
      }
    } else if (forest.grabbedTree() && k < frames / 2) {
      forest.moveGrab(grabTarget + glm::vec3(0.0f, 0.0f, 0.02f * static_cast<float>(k - frames / 4)));
    } else if (forest.grabbedTree()) {
      forest.release();
    }

    if (k > 0) forest.update(time, 1.0 / 60.0, lodView);  // frame 0: the forest at rest, as loaded
    mesh.clear();
    if (budget > 0) {
      forest.appendMesh(lodView, &lod, mesh);
    } else {
      forest.appendMesh(lodView, sw::MeshDetail{}, mesh);
    }
    bark.upload(mesh.bark);
    leaves.upload(mesh.leaves);

    glViewport(0, 0, width, height);
    glClearColor(0.56f, 0.64f, 0.76f, 1.0f);  // the horizon's sky
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    bark.draw(barkProgram, projection * view);
    leaves.draw(leafProgram, projection * view);
    if (ground) floor.draw(barkProgram, projection * view);
#ifndef FOREST_WALK_HEADLESS
    glfwSwapBuffers(window);
    glfwPollEvents();
#endif
  }
  std::printf("last frame: %zu triangles, %zu trees drawn, G = %.3f\n", mesh.triangleCount(), forest.drawnTrees().size(),
              budget > 0 ? lod.factor : 0.0f);
  if (!png.empty()) {
    std::vector<unsigned char> rgba(static_cast<size_t>(width) * height * 4);
    glFinish();
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    stbi_flip_vertically_on_write(1);
    if (!stbi_write_png(png.c_str(), width, height, 4, rgba.data(), width * 4)) return 1;
  }
#ifdef FOREST_WALK_HEADLESS
  OSMesaDestroyContext(context);
#else
  glfwTerminate();
#endif
  return 0;
}
