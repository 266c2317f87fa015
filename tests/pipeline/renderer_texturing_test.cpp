// GLSL texturing, instancing and multiple render targets end to end through the renderer:
// a full-screen quad whose fragment shader samples a bound Texture with each lookup function
// (texture, textureLod, textureGrad, textureOffset, textureProj, texelFetch, textureSize,
// textureQueryLevels, textureGather, textureQueryLod, the legacy texture2D/shadow2D/textureCube),
// into float targets so the values can be compared exactly with hand-computed texels.
#include <gtest/gtest.h>

#include <map>

#include "pipeline/renderer.hpp"
#include "pipeline/texture.hpp"
#include "tests/pipeline/helpers/test_program.hpp"

namespace pipette::pipeline {
namespace {

const char* kQuadVs = R"(#version 330 core
layout(location = 0) in vec2 aPosition;
out vec2 vUv;
void main() { vUv = aPosition * 0.5 + 0.5; gl_Position = vec4(aPosition, 0.0, 1.0); }
)";

AttributeStream quadPositions() {
  AttributeStream a;
  a.name = "aPosition";
  a.location = 0;
  a.components = 2;
  a.floats = {-1, -1, 1, -1, -1, 1, 1, 1};
  return a;
}

// Draws the full-screen quad into a size x size float target with `textures` bound by
// sampler name (both stages).
Framebuffer drawQuad(const std::string& fs, const std::map<std::string, const Texture*>& textures, uint32_t size = 4,
                     uint32_t targets = 1) {
  ShaderProgram p = makeProgram(kQuadVs, fs);
  Framebuffer fb({size, size, std::vector<ColorFormat>(targets, ColorFormat::Rgba32Float), false});
  fb.clearColor(glm::vec4(-1.0f));
  if (!p.vertex) return fb;
  DrawCall call;
  call.program = &p;
  call.attributes = {quadPositions()};
  call.vertexCount = 4;
  call.state.topology = PrimitiveTopology::TriangleStrip;
  call.state.viewport = {0, 0, float(size), float(size)};
  for (const frontend::SamplerBinding& s : p.fragmentShader.reflection.samplers)
    if (auto it = textures.find(s.displayName); it != textures.end())
      call.fragmentImages.push_back({uint32_t(s.set), uint32_t(s.binding), 0, it->second});
  Renderer renderer;
  DrawResult r = renderer.draw(call, fb);
  EXPECT_TRUE(r.ok) << r.error;
  return fb;
}

// 4x4 texels, texel (x, y) = (x / 4, y / 4, 0, 1): every texel tells where it is.
Texture coordinateTexture(TextureFilter filter = TextureFilter::Nearest) {
  std::vector<float> rgba;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) rgba.insert(rgba.end(), {x / 4.0f, y / 4.0f, 0.0f, 1.0f});
  SamplerState s;
  s.minFilter = s.magFilter = filter;
  s.wrap = {TextureWrap::ClampToEdge, TextureWrap::ClampToEdge, TextureWrap::ClampToEdge};
  return Texture(interp::ImageDim::Dim2D, false, {TextureLevel{4, 4, 1, rgba}}, s);
}

TEST(RendererTexturing, TextureAtPixelCentresReadsTheMatchingTexel) {
  Texture t = coordinateTexture();
  Framebuffer fb = drawQuad(R"(#version 330 core
in vec2 vUv; uniform sampler2D uTex; out vec4 color;
void main() { color = texture(uTex, vUv); })", {{"uTex", &t}});
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(fb.colorTarget(0).loadPixel(x, y), glm::vec4(x / 4.0f, y / 4.0f, 0, 1));
}

TEST(RendererTexturing, LegacyTexture2DAndTextureProj) {
  Texture t = coordinateTexture();
  // texture2DProj divides by q: (vUv * 2) / 2 is vUv again.
  Framebuffer fb = drawQuad(R"(#version 120
varying vec2 vUv; uniform sampler2D uTex;
void main() { gl_FragColor = texture2D(uTex, vUv) + texture2DProj(uTex, vec3(vUv * 2.0, 2.0)); })",
                            {{"uTex", &t}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(3, 1), glm::vec4(1.5f, 0.5f, 0, 2));
}

TEST(RendererTexturing, FetchSizeLevelsOffsetAndExplicitLod) {
  Texture t = coordinateTexture();
  Framebuffer fb = drawQuad(R"(#version 430 core
in vec2 vUv; uniform sampler2D uTex; out vec4 color;
void main() {
  ivec2 size = textureSize(uTex, 0);
  vec4 fetched = texelFetch(uTex, ivec2(gl_FragCoord.xy), 0);
  vec4 offset = textureOffset(uTex, vUv, ivec2(1, 0));   // one texel to the right (clamped)
  vec4 lod = textureLod(uTex, vUv, 0.0);
  color = vec4(fetched.x, offset.x, lod.y, float(size.x * 10 + textureQueryLevels(uTex)));
})", {{"uTex", &t}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(1, 2), glm::vec4(0.25f, 0.5f, 0.5f, 41));
  EXPECT_EQ(fb.colorTarget(0).loadPixel(3, 0), glm::vec4(0.75f, 0.75f, 0.0f, 41));
}

// 4x4 red, 2x2 green, 1x1 blue, nearest within a level.
Texture mipTexture(TextureFilter min) {
  auto solid = [](int size, glm::vec4 c) {
    std::vector<float> v;
    for (int i = 0; i < size * size; ++i) v.insert(v.end(), {c.r, c.g, c.b, c.a});
    return TextureLevel{size, size, 1, v};
  };
  SamplerState s;
  s.minFilter = min;
  s.magFilter = TextureFilter::Nearest;
  return Texture(interp::ImageDim::Dim2D, false, {solid(4, {1, 0, 0, 1}), solid(2, {0, 1, 0, 1}), solid(1, {0, 0, 1, 1})}, s);
}

TEST(RendererTexturing, ImplicitLodFromQuadDerivatives) {
  Texture t = mipTexture(TextureFilter::NearestMipmapNearest);
  // On a 4x4 target, vUv * 4 moves 4 level-0 texels a pixel: lambda = 2 -> blue; vUv * 2 is
  // lambda 1 -> green; vUv alone lambda 0 -> red. A bias of -1 on the first gives green.
  Framebuffer fb = drawQuad(R"(#version 330 core
in vec2 vUv; uniform sampler2D uTex; out vec4 color;
void main() {
  color = vec4(texture(uTex, vUv * 4.0).b, texture(uTex, vUv * 2.0).g, texture(uTex, vUv).r,
               texture(uTex, vUv * 4.0, -1.0).g);
})", {{"uTex", &t}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(1, 1), glm::vec4(1, 1, 1, 1));
}

TEST(RendererTexturing, TextureGradAndQueryLod) {
  Texture t = mipTexture(TextureFilter::LinearMipmapLinear);
  Framebuffer fb = drawQuad(R"(#version 400 core
in vec2 vUv; uniform sampler2D uTex; out vec4 color;
void main() {
  vec4 g = textureGrad(uTex, vUv, vec2(0.5, 0.0), vec2(0.0));  // 2 texels: lambda 1 -> green
  vec2 q = textureQueryLod(uTex, vUv * 2.0);                    // lambda 1 from the quad
  color = vec4(g.rg, q);
})", {{"uTex", &t}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(2, 2), glm::vec4(0, 1, 1, 1));
}

TEST(RendererTexturing, GatherReturnsTheFourTexels) {
  Texture t = coordinateTexture(TextureFilter::Linear);
  // At the corner shared by texels (1,1), (2,1), (1,2), (2,2): s = t = 0.5.
  Framebuffer fb = drawQuad(R"(#version 400 core
uniform sampler2D uTex; out vec4 color;
void main() { color = textureGather(uTex, vec2(0.5), 0); })", {{"uTex", &t}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(0, 0), glm::vec4(0.25f, 0.5f, 0.5f, 0.25f));
}

TEST(RendererTexturing, ShadowLookupsCompareWithTheReference) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  s.compareEnable = true;
  s.compareFunc = CompareFunc::LessEqual;
  // depth 0.25 on the left half, 0.75 on the right
  Texture t(interp::ImageDim::Dim2D, false, {TextureLevel{2, 1, 1, {0.25f, 0, 0, 1, 0.75f, 0, 0, 1}}}, s);
  t.setDepthFormat(true);
  Framebuffer fb = drawQuad(R"(#version 120
varying vec2 vUv; uniform sampler2DShadow uShadow;
void main() { gl_FragColor = vec4(shadow2D(uShadow, vec3(vUv, 0.5)).r, 0.0, 0.0, 1.0); })",
                            {{"uShadow", &t}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(0, 0).r, 0.0f);  // 0.5 <= 0.25 fails
  EXPECT_EQ(fb.colorTarget(0).loadPixel(3, 0).r, 1.0f);  // 0.5 <= 0.75 passes
}

TEST(RendererTexturing, CubeMapsPickTheFaceOfTheDirection) {
  std::vector<float> rgba;
  for (int face = 0; face < 6; ++face) rgba.insert(rgba.end(), {face / 8.0f, 0, 0, 1});
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  Texture t(interp::ImageDim::Cube, false, {TextureLevel{1, 1, 6, rgba}}, s);
  Framebuffer fb = drawQuad(R"(#version 330 core
uniform samplerCube uSky; out vec4 color;
void main() {
  color = vec4(texture(uSky, vec3(-1.0, 0.2, 0.1)).r, texture(uSky, vec3(0.1, 0.9, -0.3)).r,
               texture(uSky, vec3(0.2, 0.3, -2.0)).r, textureCube(uSky, vec3(0.0, -1.0, 0.0)).r);
})", {{"uSky", &t}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(0, 0), glm::vec4(1 / 8.0f, 2 / 8.0f, 5 / 8.0f, 3 / 8.0f));
}

TEST(RendererTexturing, IntegerSamplersAndArrays) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  Texture ints(interp::ImageDim::Dim2D, false, {TextureLevel{1, 1, 1, {-7, 300, 0, 1}}}, s);
  ints.setFormat(TexelFormat::Int);
  Texture layers(interp::ImageDim::Dim2D, true, {TextureLevel{1, 1, 2, {0.25f, 0, 0, 1, 0.75f, 0, 0, 1}}}, s);
  Framebuffer fb = drawQuad(R"(#version 330 core
uniform isampler2D uInts; uniform sampler2DArray uLayers; out vec4 color;
void main() {
  ivec4 i = texture(uInts, vec2(0.5));
  color = vec4(float(i.x), float(i.y), texture(uLayers, vec3(0.5, 0.5, 1.0)).r, float(textureSize(uLayers, 0).z));
})", {{"uInts", &ints}, {"uLayers", &layers}});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(0, 0), glm::vec4(-7, 300, 0.75f, 2));
}

TEST(RendererTexturing, UnboundSamplerReadsOpaqueBlack) {
  Framebuffer fb = drawQuad(R"(#version 330 core
in vec2 vUv; uniform sampler2D uNothing; out vec4 color;
void main() { color = texture(uNothing, vUv); })", {});
  EXPECT_EQ(fb.colorTarget(0).loadPixel(1, 1), glm::vec4(0, 0, 0, 1));
}

TEST(RendererTexturing, FragDataWritesEveryTarget) {
  Framebuffer fb = drawQuad(R"(#version 120
void main() { gl_FragData[0] = vec4(1.0, 0.0, 0.0, 1.0); gl_FragData[1] = vec4(0.0, 0.5, 0.0, 1.0); })", {}, 4, 2);
  EXPECT_EQ(fb.colorTarget(0).loadPixel(2, 2), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(fb.colorTarget(1).loadPixel(2, 2), glm::vec4(0, 0.5f, 0, 1));
}

TEST(RendererTexturing, LayoutLocationOutputsGoToTheirTargets) {
  Framebuffer fb = drawQuad(R"(#version 330 core
layout(location = 2) out vec4 third; layout(location = 0) out vec4 first;
void main() { first = vec4(0.25); third = vec4(0.75); })", {}, 4, 3);
  EXPECT_EQ(fb.colorTarget(0).loadPixel(0, 3), glm::vec4(0.25f));
  EXPECT_EQ(fb.colorTarget(1).loadPixel(0, 3), glm::vec4(-1.0f));  // nothing written: the clear value
  EXPECT_EQ(fb.colorTarget(2).loadPixel(0, 3), glm::vec4(0.75f));
}

// Instancing: one quad covering the left quarter, moved right by gl_InstanceID quarters;
// the colour says which instance and which vertex drew it.
TEST(RendererTexturing, InstancesRunTheVertexStageWithTheirId) {
  ShaderProgram p = makeProgram(R"(#version 330 core
layout(location = 0) in vec2 aPosition;
layout(location = 1) in float aShade;     // per instance (divisor 1)
flat out vec4 vColor;
void main() {
  vColor = vec4(float(gl_InstanceID), float(gl_VertexID), aShade, 1.0);
  gl_Position = vec4(aPosition.x * 0.25 - 0.75 + 0.5 * float(gl_InstanceID), aPosition.y, 0.0, 1.0);
})", R"(#version 330 core
flat in vec4 vColor; out vec4 color;
void main() { color = vColor; })");
  ASSERT_TRUE(p.vertex);
  Framebuffer fb({8, 2, {ColorFormat::Rgba32Float}, false});
  fb.clearColor(glm::vec4(-1.0f));
  DrawCall call;
  call.program = &p;
  AttributeStream shade;
  shade.name = "aShade";
  shade.location = 1;
  shade.components = 1;
  shade.divisor = 1;
  shade.floats = {10, 20, 30, 40};
  call.attributes = {quadPositions(), shade};
  call.vertexCount = 4;
  call.instanceCount = 4;
  call.state.topology = PrimitiveTopology::TriangleStrip;  // strips must not join across instances
  call.state.viewport = {0, 0, 8, 2};
  Renderer renderer;
  DrawResult r = renderer.draw(call, fb);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.stats.verticesShaded, 16u);
  EXPECT_EQ(r.stats.trianglesRasterized, 8u);
  for (uint32_t i = 0; i < 4; ++i) {
    glm::vec4 c = fb.colorTarget(0).loadPixel(2 * i, 0);
    EXPECT_EQ(c.x, float(i));
    EXPECT_EQ(c.y, 2.0f);  // the provoking (last) vertex of the strip's first triangle
    EXPECT_EQ(c.z, 10.0f * float(i + 1));
  }
}

}  // namespace
}  // namespace pipette::pipeline
