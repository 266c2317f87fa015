// The benchmark scenes: meshes, shader files, uniforms and textures, the same for Pipette and
// for llvmpipe. The sphere scenes are the reference scene of reference.md; the shader scenes
// fill an 800x600 target by default, so the time is the fragment shader's.
#include "bench/bench_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "pipeline/assets/texture_loader.hpp"

namespace pipette::bench {

const std::vector<std::string> kSphereScenes = {"flat", "gouraud", "phong"};
const std::vector<std::string> kShaderScenes = {"raymarch", "fbm", "lights", "textured"};

bool isSphereScene(const std::string& name) {
  return std::find(kSphereScenes.begin(), kSphereScenes.end(), name) != kSphereScenes.end();
}
bool isShaderScene(const std::string& name) {
  return std::find(kShaderScenes.begin(), kShaderScenes.end(), name) != kShaderScenes.end();
}

namespace {

std::string readShader(const std::string& relativePath) {
  std::ifstream in(std::string(PIPETTE_SOURCE_DIR) + "/shaders/" + relativePath);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void setSources(Scene& s, const std::string& vertexPath, const std::string& fragmentPath) {
  s.vertexPath = vertexPath, s.fragmentPath = fragmentPath;
  s.vertexSource = readShader(vertexPath);
  s.fragmentSource = readShader(fragmentPath);
}

void addUniform(Scene& s, const char* name, const float* v, size_t n) {
  s.uniforms.push_back({name, std::vector<float>(v, v + n)});
}

// A quad in the plane y = `y` spanning [-half, half] in x and z, or (flat) clip space's
// [-1, 1]^2 at z = 0.
pipeline::Mesh quad(float half, bool floor) {
  pipeline::Mesh m;
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& c : corners) {
    pipeline::MeshVertex v;
    v.position = floor ? glm::vec3(c[0] * half, 0.0f, c[1] * half) : glm::vec3(c[0], c[1], 0.0f);
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// Camera 2.69 units from a unit sphere with a 45 degree field of view: the sphere's outline
// has a radius of ~0.97 of the half-height, ~74% of a square target.
Scene sphereScene(const std::string& name, uint32_t tris, uint32_t width, uint32_t height) {
  Scene s;
  s.mesh = pipeline::makeUvSphereWithTriangles(tris);
  setSources(s, "examples/" + name + ".vert", "examples/" + name + ".frag");
  glm::mat4 model(1.0f);
  glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 2.69f), glm::vec3(0), glm::vec3(0, 1, 0));
  glm::mat4 projection = glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.1f, 10.0f);
  glm::mat4 modelView = view * model;
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
  glm::vec3 lightDir = glm::normalize(glm::vec3(0.5f, 0.7f, 0.6f));
  addUniform(s, "uModel", glm::value_ptr(model), 16);
  addUniform(s, "uView", glm::value_ptr(view), 16);
  addUniform(s, "uProjection", glm::value_ptr(projection), 16);
  addUniform(s, "uModelView", glm::value_ptr(modelView), 16);
  addUniform(s, "uNormalMatrix", glm::value_ptr(normalMatrix), 9);
  addUniform(s, "uLightDir", glm::value_ptr(lightDir), 3);
  const float lightColor[3] = {1.0f, 1.0f, 1.0f}, ambient[3] = {0.1f, 0.1f, 0.12f}, shininess = 48.0f;
  const float camera[3] = {0.0f, 0.0f, 0.0f};
  addUniform(s, "uLightColor", lightColor, 3);
  addUniform(s, "uAmbient", ambient, 3);
  addUniform(s, "uShininess", &shininess, 1);
  addUniform(s, "uCameraPos", camera, 3);
  return s;
}

float quantize(float v) { return std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f; }

// A mip chain whose every level holds 8-bit values, as an RGBA8 texture of either renderer.
std::vector<pipeline::TextureLevel> rgba8MipChain(pipeline::TextureLevel base) {
  std::vector<pipeline::TextureLevel> levels = pipeline::generateMipmaps(std::move(base), 2);
  for (pipeline::TextureLevel& level : levels)
    for (float& t : level.texels) t = quantize(t);
  return levels;
}

// Tiles in two colours with a darker mortar line, 256x256 texels a repeat.
pipeline::TextureLevel tileImage() {
  pipeline::TextureLevel image;
  image.width = image.height = 256;
  for (int32_t y = 0; y < 256; ++y)
    for (int32_t x = 0; x < 256; ++x) {
      const bool odd = ((x / 64) + (y / 64)) & 1, mortar = x % 64 < 3 || y % 64 < 3;
      glm::vec3 c = odd ? glm::vec3(0.75f, 0.45f, 0.3f) : glm::vec3(0.85f, 0.8f, 0.7f);
      if (mortar) c = glm::vec3(0.3f);
      image.texels.insert(image.texels.end(), {c.r, c.g, c.b, 1.0f});
    }
  return image;
}

// The normal map of a height field h = 0.5 sin(2 pi u) sin(2 pi v): n = normalize(-dh/du,
// -dh/dv, 1) in tangent space, stored as n * 0.5 + 0.5.
pipeline::TextureLevel bumpNormalImage() {
  pipeline::TextureLevel image;
  image.width = image.height = 256;
  const float k = 2.0f * 3.14159265f;
  for (int32_t y = 0; y < 256; ++y)
    for (int32_t x = 0; x < 256; ++x) {
      const float u = (x + 0.5f) / 256.0f, v = (y + 0.5f) / 256.0f;
      const float du = 0.5f * k * std::cos(k * u) * std::sin(k * v), dv = 0.5f * k * std::sin(k * u) * std::cos(k * v);
      const glm::vec3 n = glm::normalize(glm::vec3(-0.3f * du, -0.3f * dv, 1.0f)) * 0.5f + 0.5f;
      image.texels.insert(image.texels.end(), {n.x, n.y, n.z, 1.0f});
    }
  return image;
}

// A floor seen from 3 units up, looking down at ~27 degrees with a 45 degree field of view:
// the floor fills the target, and its far part is minified through many mip levels.
Scene texturedScene(uint32_t width, uint32_t height) {
  Scene s;
  s.mesh = quad(60.0f, true);
  setSources(s, "bench/textured.vert", "bench/textured.frag");
  glm::mat4 modelView = glm::lookAt(glm::vec3(0, 3, 3), glm::vec3(0, 0, -3), glm::vec3(0, 1, 0));
  glm::mat4 projection = glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.1f, 100.0f);
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
  glm::vec3 lightDir = glm::normalize(glm::mat3(modelView) * glm::vec3(0.4f, 1.0f, 0.3f));
  addUniform(s, "uModelView", glm::value_ptr(modelView), 16);
  addUniform(s, "uProjection", glm::value_ptr(projection), 16);
  addUniform(s, "uNormalMatrix", glm::value_ptr(normalMatrix), 9);
  addUniform(s, "uLightDir", glm::value_ptr(lightDir), 3);
  s.textures.push_back({"uDiffuseMap", rgba8MipChain(tileImage())});
  s.textures.push_back({"uNormalMap", rgba8MipChain(bumpNormalImage())});
  return s;
}

}  // namespace

Scene makeScene(const std::string& name, uint32_t tris, uint32_t width, uint32_t height) {
  if (isSphereScene(name)) return sphereScene(name, tris, width, height);
  if (name == "textured") return texturedScene(width, height);
  Scene s;
  s.mesh = quad(1.0f, false);
  setSources(s, "bench/fullscreen.vert", "bench/" + name + ".frag");
  const float resolution[2] = {float(width), float(height)}, time = 1.0f;
  addUniform(s, "uResolution", resolution, 2);
  addUniform(s, "uTime", &time, 1);
  return s;
}

}  // namespace pipette::bench
