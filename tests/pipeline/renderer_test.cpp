// The renderer end to end: GLSL compiled, drawn through every stage into a framebuffer, and
// checked against values computed on the host (the examples' Blinn-Phong per pixel, depth
// order, full coverage), and byte-identical across thread counts.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "frontend/uniform_data.hpp"
#include "pipeline/assets/mesh.hpp"
#include "pipeline/rasterizer.hpp"
#include "pipeline/renderer.hpp"
#include "tests/pipeline/helpers/test_program.hpp"

namespace pipette::pipeline {
namespace {

UniformBinding uniforms(const frontend::UniformData& d) {
  return {uint32_t(d.set()), uint32_t(d.binding()), d.bytes()};
}

const char* kFlatVs = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
out vec3 vColor;
void main() { vColor = aColor; gl_Position = vec4(aPosition, 1.0); }
)";
const char* kFlatFs = R"(#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)";
// Never leaves its loop (line 6): every fragment runs out of its instruction budget.
const char* kRunawayFs = R"(#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main() {
  float x = 0.0;
  while (vColor.r < 2.0) { x += 1.0; }
  fragColor = vec4(x);
}
)";

AttributeStream stream(const char* name, int32_t location, uint32_t components) {
  AttributeStream a;
  a.name = name;
  a.location = location;
  a.components = components;
  return a;
}

DrawCall quadDraw(const ShaderProgram& p, float z, glm::vec3 color) {
  DrawCall call;
  call.program = &p;
  AttributeStream pos = stream("aPosition", 0, 3);
  pos.floats = {-1, -1, z, 1, -1, z, -1, 1, z, 1, 1, z};
  AttributeStream col = stream("aColor", 1, 3);
  for (int i = 0; i < 4; ++i) col.floats.insert(col.floats.end(), {color.r, color.g, color.b});
  call.attributes = {pos, col};
  call.vertexCount = 4;
  call.state.topology = PrimitiveTopology::TriangleStrip;
  return call;
}

TEST(Renderer, FullScreenStripCoversEveryPixelOnce) {
  ShaderProgram p = makeProgram(kFlatVs, kFlatFs);
  ASSERT_TRUE(p.vertex);
  Framebuffer fb({33, 17, {ColorFormat::Rgba8Unorm}, true});
  fb.clearColor(glm::vec4(0.0f));
  Renderer renderer;
  std::vector<uint32_t> overdraw(33 * 17, 0);
  renderer.setOverdrawCounters(&overdraw);
  DrawCall call = quadDraw(p, 0.0f, {0.25f, 0.5f, 1.0f});
  call.state.viewport = {0, 0, 33, 17};
  DrawResult r = renderer.draw(call, fb);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.stats.fragmentsShaded, 33u * 17u);
  for (uint32_t y = 0; y < 17; ++y)
    for (uint32_t x = 0; x < 33; ++x) {
      EXPECT_EQ(overdraw[y * 33 + x], 1u) << x << "," << y;
      glm::vec4 c = fb.colorTarget(0).loadPixel(x, y);
      EXPECT_NEAR(c.r, 64 / 255.0f, 1e-6f);
      EXPECT_NEAR(c.b, 1.0f, 1e-6f);
    }
}

// A renderer keeps its shader stages from draw to draw; a uniform bound by one draw must not
// leak into the next draw of the same program that binds none (it reads zero, as in a new one).
TEST(Renderer, ReusedStagesForgetTheLastDrawsBindings) {
  ShaderProgram p = makeProgram(kFlatVs, R"(#version 330 core
in vec3 vColor;
uniform vec4 uTint;
out vec4 fragColor;
void main() { fragColor = uTint; }
)");
  ASSERT_TRUE(p.vertex);
  Renderer renderer;
  frontend::UniformData tint(p.fragmentShader.reflection);
  const float red[4] = {1, 0, 0, 1};
  ASSERT_TRUE(tint.set("uTint", std::span<const float>(red, 4)));
  for (int draw = 0; draw < 2; ++draw) {
    Framebuffer fb({8, 8, {ColorFormat::Rgba8Unorm}, false});
    fb.clearColor(glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    DrawCall call = quadDraw(p, 0.0f, {0, 1, 0});
    call.state.viewport = {0, 0, 8, 8};
    if (draw == 0) call.fragmentUniforms = {uniforms(tint)};
    ASSERT_TRUE(renderer.draw(call, fb).ok);
    glm::vec4 c = fb.colorTarget(0).loadPixel(3, 3);
    EXPECT_EQ(c, draw == 0 ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 0, 0)) << "draw " << draw;
  }
}

TEST(Renderer, DepthTestKeepsTheNearerSurfaceInEitherOrder) {
  ShaderProgram p = makeProgram(kFlatVs, kFlatFs);
  ASSERT_TRUE(p.vertex);
  for (int order = 0; order < 2; ++order) {
    Framebuffer fb({16, 16, {ColorFormat::Rgba8Unorm}, true});
    fb.clearColor(glm::vec4(0.0f));
    fb.clearDepth(1.0f);
    Renderer renderer;
    DrawCall nearQuad = quadDraw(p, -0.5f, {1, 0, 0}), farQuad = quadDraw(p, 0.5f, {0, 1, 0});
    for (DrawCall* c : {&nearQuad, &farQuad}) {
      c->state.viewport = {0, 0, 16, 16};
      c->state.depth.testEnable = true;
    }
    ASSERT_TRUE(renderer.draw(order ? farQuad : nearQuad, fb).ok);
    ASSERT_TRUE(renderer.draw(order ? nearQuad : farQuad, fb).ok);
    glm::vec4 c = fb.colorTarget(0).loadPixel(7, 9);
    EXPECT_EQ(c, glm::vec4(1, 0, 0, 1)) << "order " << order;
    EXPECT_NEAR(fb.depthBuffer().load(7, 9), 0.25f, 1e-6f);
  }
}

// The lecture's Phong shaders (shaders/examples/phong.vert and phong.frag) on a UV sphere. To
// check phong.frag's pixels on the host, a second draw with the same vertex shader writes the
// varyings it was given (kPhongInputsFs) to float targets: the same triangles rasterize the
// same way, so every pixel's inputs are known, and the host evaluates Blinn-Phong on them.
const char* kPhongInputsFs = R"(#version 330 core
in vec3 vViewPosition;
in vec3 vNormal;
in vec3 vColor;
layout(location = 0) out vec4 normalOut;
layout(location = 1) out vec4 positionOut;
layout(location = 2) out vec4 colorOut;
void main() {
  normalOut = vec4(vNormal, 0.0);
  positionOut = vec4(vViewPosition, 0.0);
  colorOut = vec4(vColor, 1.0);
}
)";

struct PhongScene {
  ShaderProgram program;  // phong.vert + phong.frag
  ShaderProgram inputs;   // phong.vert + kPhongInputsFs
  Mesh mesh;
  DrawCall call;
  glm::vec3 lightDir{0.4f, 0.7f, 0.6f}, lightColor{1.0f, 0.95f, 0.9f}, ambient{0.1f, 0.1f, 0.12f};
  float shininess = 40.0f;
};

void preparePhong(PhongScene& s, uint32_t size, uint32_t rings = 24, float distance = 3.0f) {
  const std::string vs = readExample("phong.vert");
  s.program = makeProgram(vs, readExample("phong.frag"));
  s.inputs = makeProgram(vs, kPhongInputsFs);
  s.mesh = makeUvSphere(rings, 2 * rings);
  DrawCall& call = s.call;
  call.program = &s.program;
  AttributeStream pos = stream("aPosition", 0, 3), nrm = stream("aNormal", 1, 3), col = stream("aColor", 2, 3);
  for (const MeshVertex& v : s.mesh.vertices) {
    pos.floats.insert(pos.floats.end(), {v.position.x, v.position.y, v.position.z});
    nrm.floats.insert(nrm.floats.end(), {v.normal.x, v.normal.y, v.normal.z});
    col.floats.insert(col.floats.end(), {v.color.r, v.color.g, v.color.b});
  }
  call.attributes = {pos, nrm, col};
  call.indices = s.mesh.indices;
  call.state.viewport = {0, 0, float(size), float(size)};
  call.state.depth.testEnable = true;
  glm::mat4 modelView = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -distance));
  glm::mat4 projection = glm::perspective(0.8f, 1.0f, 0.5f, 10.0f);
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
  frontend::UniformData vu(s.program.vertexShader.reflection), fu(s.program.fragmentShader.reflection);
  EXPECT_TRUE(vu.set("uModelView", std::span<const float>(glm::value_ptr(modelView), 16)));
  EXPECT_TRUE(vu.set("uProjection", std::span<const float>(glm::value_ptr(projection), 16)));
  EXPECT_TRUE(vu.set("uNormalMatrix", std::span<const float>(glm::value_ptr(normalMatrix), 9)));
  EXPECT_TRUE(fu.set("uLightDir", std::span<const float>(glm::value_ptr(s.lightDir), 3)));
  EXPECT_TRUE(fu.set("uLightColor", std::span<const float>(glm::value_ptr(s.lightColor), 3)));
  EXPECT_TRUE(fu.set("uAmbient", std::span<const float>(glm::value_ptr(s.ambient), 3)));
  EXPECT_TRUE(fu.set("uShininess", std::span<const float>(&s.shininess, 1)));
  call.vertexUniforms = {uniforms(vu)};
  call.fragmentUniforms = {uniforms(fu)};
}

// phong.frag's formula on the host.
glm::vec3 blinnPhong(const PhongScene& s, glm::vec3 normal, glm::vec3 viewPosition, glm::vec3 color) {
  glm::vec3 n = glm::normalize(normal), l = glm::normalize(s.lightDir);
  glm::vec3 h = glm::normalize(l + glm::normalize(-viewPosition));
  float diffuse = std::max(glm::dot(n, l), 0.0f);
  float specular = diffuse > 0.0f ? std::pow(std::max(glm::dot(n, h), 0.0f), s.shininess) : 0.0f;
  return color * (s.ambient + s.lightColor * diffuse) + s.lightColor * specular;
}

TEST(Renderer, PhongPixelsMatchBlinnPhongOnTheHost) {
  PhongScene s;
  preparePhong(s, 96);
  ASSERT_TRUE(s.program.vertex && s.inputs.vertex);
  Framebuffer shaded({96, 96, {ColorFormat::Rgba8Unorm}, true});
  Framebuffer inputs({96, 96, {ColorFormat::Rgba32Float, ColorFormat::Rgba32Float, ColorFormat::Rgba32Float}, true});
  for (Framebuffer* fb : {&shaded, &inputs}) {
    fb->clearColor(glm::vec4(0.0f));
    fb->clearDepth(1.0f);
  }
  Renderer renderer;
  DrawResult r = renderer.draw(s.call, shaded);
  ASSERT_TRUE(r.ok) << r.error;
  DrawCall inputsCall = s.call;
  inputsCall.program = &s.inputs;
  inputsCall.fragmentUniforms.clear();
  r = renderer.draw(inputsCall, inputs);
  ASSERT_TRUE(r.ok) << r.error;
  uint32_t checked = 0, lit = 0;
  for (uint32_t y = 0; y < 96; y += 3)
    for (uint32_t x = 0; x < 96; x += 3) {
      const glm::vec4 color = inputs.colorTarget(2).loadPixel(x, y);
      if (color.a == 0.0f) continue;  // background
      const glm::vec3 expected = blinnPhong(s, inputs.colorTarget(0).loadPixel(x, y),
                                            inputs.colorTarget(1).loadPixel(x, y), color);
      const glm::vec4 c = shaded.colorTarget(0).loadPixel(x, y);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], std::min(1.0f, expected[k]), 1.0f / 255.0f) << x << "," << y;
      ++checked;
      lit += expected.r > color.r * s.ambient.r + 0.05f;
    }
  EXPECT_GT(checked, 300u);  // the sphere covers a good part of the image
  EXPECT_GT(lit, 100u);      // and much of it faces the light
}

TEST(Renderer, ImageIsByteIdenticalForAnyThreadCount) {
  PhongScene s;
  preparePhong(s, 160);
  ASSERT_TRUE(s.program.vertex);
  std::vector<uint8_t> reference;
  for (unsigned threads : {1u, 2u, 3u}) {
    Framebuffer fb({160, 160, {ColorFormat::Rgba8Unorm}, true});
    fb.clearColor(glm::vec4(0.2f));
    fb.clearDepth(1.0f);
    Renderer renderer(threads);
    ASSERT_TRUE(renderer.draw(s.call, fb).ok);
    std::vector<uint8_t> bytes = fb.colorTarget(0).readRgba8();
    if (reference.empty()) reference = bytes;
    else EXPECT_EQ(bytes, reference) << threads << " threads";
  }
}

// Large draws are shaded, clipped, set up and binned in parts on several threads; the parts
// must join into exactly the single-thread result. A 37k-triangle sphere 1.2 from the eye
// crosses the near plane (0.5) and the sides of the frustum, so clipping adds vertices in
// every part.
TEST(Renderer, ClippedLargeDrawIsByteIdenticalForAnyThreadCount) {
  PhongScene s;
  preparePhong(s, 128, 96, 1.2f);
  ASSERT_TRUE(s.program.vertex);
  ASSERT_GT(s.mesh.indices.size() / 3, 3u * 8192u);  // enough primitives for three set-up parts
  std::vector<uint8_t> reference;
  std::vector<float> referenceDepth;
  DrawStats referenceStats;
  for (unsigned threads : {1u, 2u, 3u}) {
    Framebuffer fb({128, 128, {ColorFormat::Rgba8Unorm}, true});
    fb.clearColor(glm::vec4(0.2f));
    fb.clearDepth(1.0f);
    Renderer renderer(threads);
    DrawResult r = renderer.draw(s.call, fb);
    ASSERT_TRUE(r.ok) << r.error;
    std::vector<uint8_t> bytes = fb.colorTarget(0).readRgba8();
    std::vector<float> depth(fb.depthBuffer().values().begin(), fb.depthBuffer().values().end());
    if (reference.empty()) {
      reference = bytes, referenceDepth = depth, referenceStats = r.stats;
      EXPECT_GT(r.stats.fragmentsWritten, 128u * 128u / 2);  // the sphere fills most of the view
      continue;
    }
    EXPECT_EQ(bytes, reference) << threads << " threads";
    EXPECT_EQ(depth, referenceDepth) << threads << " threads";
    EXPECT_EQ(r.stats.trianglesRasterized, referenceStats.trianglesRasterized) << threads << " threads";
    EXPECT_EQ(r.stats.fragmentsShaded, referenceStats.fragmentsShaded) << threads << " threads";
  }
}

// GL uniforms are program-wide: a value initialized in the vertex shader is the starting
// value of the fragment shader's uniform of the same name.
TEST(Renderer, UniformInitializerInOneStageFeedsTheOther) {
  ShaderProgram p = makeProgram(R"(#version 120
attribute vec3 aPosition;
uniform float k = 0.5;
void main() { gl_Position = vec4(aPosition * k * 2.0, 1.0); }
)", R"(#version 120
uniform float k;
void main() { gl_FragColor = vec4(k); }
)");
  ASSERT_TRUE(p.vertex);
  Framebuffer fb({8, 8, {ColorFormat::Rgba8Unorm}, false});
  fb.clearColor(glm::vec4(0.0f));
  frontend::UniformData fu(p.fragmentShader.reflection), vu(p.vertexShader.reflection);
  DrawCall call = quadDraw(p, 0.0f, {0, 0, 0});
  call.state.viewport = {0, 0, 8, 8};
  call.vertexUniforms = {uniforms(vu)};
  call.fragmentUniforms = {uniforms(fu)};
  Renderer renderer;
  ASSERT_TRUE(renderer.draw(call, fb).ok);
  EXPECT_EQ(fb.colorTarget(0).readRgba8()[0], 128);
}

TEST(Renderer, RunawayFragmentShaderStopsWithItsLine) {
  ShaderProgram p = makeProgram(kFlatVs, kRunawayFs);
  ASSERT_TRUE(p.vertex);
  Framebuffer fb({8, 8, {ColorFormat::Rgba8Unorm}, false});
  Renderer renderer;
  renderer.setInstructionBudget(100000);
  DrawCall call = quadDraw(p, 0.0f, {0.5f, 0.5f, 0.5f});
  call.state.viewport = {0, 0, 8, 8};
  DrawResult r = renderer.draw(call, fb);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("test.frag:6", 0), 0u) << r.error;
}

TEST(Renderer, DeferredClearReachesEveryTileEvenWhenTheDrawFails) {
  // The clear is carried out per tile by the fragment workers. A shader that runs away in the
  // first tile stops them there: the tiles they never reached must still be cleared.
  ShaderProgram p = makeProgram(kFlatVs, kRunawayFs);
  ASSERT_TRUE(p.vertex);
  const uint32_t size = 3 * Rasterizer::kTileSize;
  Framebuffer fb({size, size, {ColorFormat::Rgba8Unorm}, true});
  fb.clearColor(glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
  fb.clearDepth(0.75f);
  Renderer renderer;
  renderer.setInstructionBudget(1000);
  DrawCall call = quadDraw(p, 0.0f, {0.5f, 0.5f, 0.5f});
  call.state.viewport = {0, 0, 8, 8};  // a small square in the first tile only
  call.state.depth.testEnable = true;
  EXPECT_FALSE(renderer.draw(call, fb).ok);
  const ColorTarget& color = fb.colorTarget(0);
  for (uint32_t y : {0u, size / 2, size - 1})
    for (uint32_t x : {size / 2, size - 1}) {
      const glm::vec4 c = color.loadPixel(x, y);
      EXPECT_NEAR(c.r, 0.2f, 0.5f / 255) << x << "," << y;
      EXPECT_NEAR(c.b, 0.6f, 0.5f / 255) << x << "," << y;
      EXPECT_FLOAT_EQ(fb.depthBuffer().load(x, y), 0.75f) << x << "," << y;
    }
}

TEST(Renderer, ClearAfterAnotherClearOnlyKeepsTheLast) {
  // Recorded clears replace each other; a partial clear carries out the recorded one first.
  Framebuffer fb({4, 4, {ColorFormat::Rgba8Unorm}, true});
  fb.clearColor(glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
  fb.clearColor(glm::vec4(0.0f, 1.0f, 0.0f, 1.0f));
  fb.colorTarget(0).clearRect(glm::vec4(0.0f, 0.0f, 1.0f, 1.0f), 0, 0, 1, 1);
  EXPECT_EQ(fb.colorTarget(0).loadPixel(0, 0), glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(fb.colorTarget(0).loadPixel(3, 3), glm::vec4(0, 1, 0, 1));
  fb.clearDepth(2.0f);  // clamped to 1
  EXPECT_EQ(fb.depthBuffer().values()[5], 1.0f);
}

}  // namespace
}  // namespace pipette::pipeline
