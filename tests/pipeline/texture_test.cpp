// The pipeline's texture sampler on hand-computed cases: nearest and linear filtering at texel
// centres and edges, every wrap mode and the border colour, mipmap level selection from
// derivatives with bias and clamps, trilinear blends, every depth comparison, cube-map faces,
// arrays, integer formats, texelFetch, textureSize, textureGather and textureQueryLod.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "pipeline/texture.hpp"

namespace pipette::pipeline {
namespace {

TextureLevel level(int w, int h, std::vector<float> rgba) { return TextureLevel{w, h, 1, std::move(rgba)}; }

glm::vec4 sample2D(const Texture& t, float s, float u, float lod = 0.0f, bool dref = false, float ref = 0.0f) {
  interp::SampleRequest req;
  req.coordCount = 2;
  req.coord[0][0] = s;
  req.coord[1][0] = u;
  req.explicitLod = true;
  req.lod[0] = lod;
  req.hasDref = dref;
  req.dref[0] = ref;
  req.lanes = 1;
  interp::SampleResult out{};
  t.sample(req, out);
  return {std::bit_cast<float>(out[0][0]), std::bit_cast<float>(out[1][0]), std::bit_cast<float>(out[2][0]),
          std::bit_cast<float>(out[3][0])};
}

// Two texels in a row: black and white.
Texture twoTexels(TextureFilter filter, TextureWrap wrap) {
  SamplerState s;
  s.minFilter = s.magFilter = filter;
  s.wrap = {wrap, wrap, wrap};
  s.borderColor = glm::vec4(1, 0, 0, 1);
  return Texture(interp::ImageDim::Dim2D, false, {level(2, 1, {0, 0, 0, 1, 1, 1, 1, 1})}, s);
}

TEST(Texture, NearestPicksTheTexelContainingTheCoordinate) {
  Texture t = twoTexels(TextureFilter::Nearest, TextureWrap::ClampToEdge);
  EXPECT_EQ(sample2D(t, 0.49f, 0.5f).x, 0.0f);
  EXPECT_EQ(sample2D(t, 0.51f, 0.5f).x, 1.0f);
}

TEST(Texture, LinearWeightsTheTwoNearestTexelCentres) {
  Texture t = twoTexels(TextureFilter::Linear, TextureWrap::ClampToEdge);
  EXPECT_FLOAT_EQ(sample2D(t, 0.5f, 0.5f).x, 0.5f);   // halfway between centres 0.25 and 0.75
  EXPECT_FLOAT_EQ(sample2D(t, 0.375f, 0.5f).x, 0.25f);
  EXPECT_FLOAT_EQ(sample2D(t, 0.1f, 0.5f).x, 0.0f);   // clamped to the edge texel
}

TEST(Texture, WrapModes) {
  EXPECT_EQ(sample2D(twoTexels(TextureFilter::Nearest, TextureWrap::Repeat), 1.75f, 0.5f).x, 1.0f);
  EXPECT_EQ(sample2D(twoTexels(TextureFilter::Nearest, TextureWrap::MirroredRepeat), 1.25f, 0.5f).x, 1.0f);
  glm::vec4 border = sample2D(twoTexels(TextureFilter::Nearest, TextureWrap::ClampToBorder), 1.5f, 0.5f);
  EXPECT_EQ(border, glm::vec4(1, 0, 0, 1));
}

TEST(Texture, MipmapLevelFromTheDerivatives) {
  SamplerState s;
  s.minFilter = TextureFilter::NearestMipmapNearest;
  s.magFilter = TextureFilter::Nearest;
  std::vector<float> red(4 * 4 * 4), green(2 * 2 * 4), blue(4);
  for (size_t i = 0; i < red.size(); i += 4) red[i] = 1, red[i + 3] = 1;
  for (size_t i = 0; i < green.size(); i += 4) green[i + 1] = 1, green[i + 3] = 1;
  blue = {0, 0, 1, 1};
  Texture t(interp::ImageDim::Dim2D, false, {level(4, 4, red), level(2, 2, green), level(1, 1, blue)}, s);
  ASSERT_TRUE(t.complete());
  interp::SampleRequest req;
  req.coordCount = 2;
  req.coord[0][0] = req.coord[1][0] = 0.5f;
  req.hasGrad = true;
  req.ddx[0][0] = 0.5f;  // 2 texels of level 0 per pixel: lambda = 1 -> level 1
  req.lanes = 1;
  interp::SampleResult out{};
  t.sample(req, out);
  EXPECT_EQ(std::bit_cast<float>(out[1][0]), 1.0f);
}

TEST(Texture, IncompleteMipmapSamplesOpaqueBlack) {
  SamplerState s;  // default min filter uses mipmaps; one level only
  Texture t(interp::ImageDim::Dim2D, false, {level(2, 1, {1, 1, 1, 1, 1, 1, 1, 1})}, s);
  EXPECT_FALSE(t.complete());
  EXPECT_EQ(sample2D(t, 0.5f, 0.5f), glm::vec4(0, 0, 0, 1));
}

TEST(Texture, DepthComparison) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  s.compareEnable = true;
  s.compareFunc = CompareFunc::Greater;
  Texture t(interp::ImageDim::Dim2D, false, {level(2, 1, {0.25f, 0, 0, 1, 0.75f, 0, 0, 1})}, s);
  t.setDepthFormat(true);
  EXPECT_EQ(sample2D(t, 0.25f, 0.5f, 0, true, 0.5f).x, 1.0f);  // 0.5 > 0.25
  EXPECT_EQ(sample2D(t, 0.75f, 0.5f, 0, true, 0.5f).x, 0.0f);  // 0.5 > 0.75 is false
}


glm::vec4 resultLane(const interp::SampleResult& out, uint32_t lane = 0) {
  return {std::bit_cast<float>(out[0][lane]), std::bit_cast<float>(out[1][lane]), std::bit_cast<float>(out[2][lane]),
          std::bit_cast<float>(out[3][lane])};
}

// Four texels in a row, grey levels 0, 0.25, 0.5, 0.75 (texel centres at s = 1/8, 3/8, 5/8, 7/8).
Texture fourTexels(TextureFilter filter, TextureWrap wrap) {
  SamplerState s;
  s.minFilter = s.magFilter = filter;
  s.wrap = {wrap, wrap, wrap};
  s.borderColor = glm::vec4(1, 0, 0, 1);
  std::vector<float> rgba;
  for (float v : {0.0f, 0.25f, 0.5f, 0.75f}) rgba.insert(rgba.end(), {v, v, v, 1});
  return Texture(interp::ImageDim::Dim2D, false, {level(4, 1, rgba)}, s);
}

TEST(Texture, NearestAtTexelCentresAndEdges) {
  Texture t = fourTexels(TextureFilter::Nearest, TextureWrap::ClampToEdge);
  EXPECT_EQ(sample2D(t, 0.125f, 0.5f).x, 0.0f);
  EXPECT_EQ(sample2D(t, 0.375f, 0.5f).x, 0.25f);
  EXPECT_EQ(sample2D(t, 0.25f, 0.5f).x, 0.25f);  // the edge between texels 0 and 1 belongs to 1
  EXPECT_EQ(sample2D(t, 0.999f, 0.5f).x, 0.75f);
  EXPECT_EQ(sample2D(t, 1.0f, 0.5f).x, 0.75f);   // u = 4 clamps to the last texel
}

TEST(Texture, LinearAtTexelCentresAndEdges) {
  Texture t = fourTexels(TextureFilter::Linear, TextureWrap::ClampToEdge);
  EXPECT_FLOAT_EQ(sample2D(t, 0.375f, 0.5f).x, 0.25f);   // a centre: that texel alone
  EXPECT_FLOAT_EQ(sample2D(t, 0.5f, 0.5f).x, 0.375f);    // the edge: half of 0.25 and 0.5
  EXPECT_FLOAT_EQ(sample2D(t, 0.4375f, 0.5f).x, 0.3125f); // a quarter of the way: 0.75*0.25 + 0.25*0.5
  EXPECT_FLOAT_EQ(sample2D(t, 0.0f, 0.5f).x, 0.0f);      // clamped: texel 0 with itself
}

TEST(Texture, EachWrapModeWithLinearFiltering) {
  // s = 0: u - 1/2 = -1/2, halfway between texel -1 (wrapped) and texel 0.
  EXPECT_FLOAT_EQ(sample2D(fourTexels(TextureFilter::Linear, TextureWrap::Repeat), 0.0f, 0.5f).x, 0.375f);
  EXPECT_FLOAT_EQ(sample2D(fourTexels(TextureFilter::Linear, TextureWrap::MirroredRepeat), 0.0f, 0.5f).x, 0.0f);
  EXPECT_FLOAT_EQ(sample2D(fourTexels(TextureFilter::Linear, TextureWrap::ClampToEdge), 0.0f, 0.5f).x, 0.0f);
  glm::vec4 border = sample2D(fourTexels(TextureFilter::Linear, TextureWrap::ClampToBorder), 0.0f, 0.5f);
  EXPECT_FLOAT_EQ(border.x, 0.5f);  // half the red border (1, 0, 0, 1), half texel 0 (0, 0, 0, 1)
  EXPECT_FLOAT_EQ(border.y, 0.0f);
  // Nearest, one period on: repeat reads texel 1 again, mirrored repeat texel 2 (counting back).
  EXPECT_EQ(sample2D(fourTexels(TextureFilter::Nearest, TextureWrap::Repeat), 1.375f, 0.5f).x, 0.25f);
  EXPECT_EQ(sample2D(fourTexels(TextureFilter::Nearest, TextureWrap::MirroredRepeat), 1.375f, 0.5f).x, 0.5f);
  EXPECT_EQ(sample2D(fourTexels(TextureFilter::Nearest, TextureWrap::ClampToEdge), 1.375f, 0.5f).x, 0.75f);
}

// 4x4 red, 2x2 green, 1x1 blue.
Texture threeLevels(TextureFilter min) {
  SamplerState s;
  s.minFilter = min;
  s.magFilter = TextureFilter::Nearest;
  auto solid = [](int size, glm::vec4 c) {
    std::vector<float> v;
    for (int i = 0; i < size * size; ++i) v.insert(v.end(), {c.r, c.g, c.b, c.a});
    return level(size, size, v);
  };
  return Texture(interp::ImageDim::Dim2D, false, {solid(4, {1, 0, 0, 1}), solid(2, {0, 1, 0, 1}), solid(1, {0, 0, 1, 1})}, s);
}

glm::vec4 sampleWithGradient(const Texture& t, float ddx, float bias = 0.0f) {
  interp::SampleRequest req;
  req.coordCount = 2;
  req.coord[0][0] = req.coord[1][0] = 0.5f;
  req.hasGrad = true;
  req.ddx[0][0] = ddx;
  req.hasBias = bias != 0.0f;
  req.bias[0] = bias;
  req.lanes = 1;
  interp::SampleResult out{};
  t.sample(req, out);
  return resultLane(out);
}

TEST(Texture, LevelFromTheDerivativeBiasAndClamps) {
  Texture t = threeLevels(TextureFilter::NearestMipmapNearest);
  // ds/dx = 1/4: one level-0 texel per pixel, lambda = log2(1) = 0 -> level 0.
  EXPECT_EQ(sampleWithGradient(t, 0.25f), glm::vec4(1, 0, 0, 1));
  // ds/dx = 1: 4 texels per pixel, lambda = 2 -> level 2.
  EXPECT_EQ(sampleWithGradient(t, 1.0f), glm::vec4(0, 0, 1, 1));
  // The shader's bias of +1 turns lambda 0 into 1 -> level 1.
  EXPECT_EQ(sampleWithGradient(t, 0.25f, 1.0f), glm::vec4(0, 1, 0, 1));
  t.sampler().lodBias = 1.0f;  // GL_TEXTURE_LOD_BIAS adds the same
  EXPECT_EQ(sampleWithGradient(t, 0.25f), glm::vec4(0, 1, 0, 1));
  t.sampler().lodBias = 0.0f;
  t.sampler().maxLod = 1.0f;   // lambda 2 clamped to 1
  EXPECT_EQ(sampleWithGradient(t, 1.0f), glm::vec4(0, 1, 0, 1));
  t.sampler().maxLod = 1000.0f;
  t.sampler().minLod = 2.0f;   // lambda 0 raised to 2
  EXPECT_EQ(sampleWithGradient(t, 0.25f), glm::vec4(0, 0, 1, 1));
}

TEST(Texture, TrilinearBlendsTwoLevels) {
  Texture t = threeLevels(TextureFilter::LinearMipmapLinear);
  // ds/dx = sqrt(2)/4: lambda = 0.5, half level 0 (red) and half level 1 (green).
  glm::vec4 v = sampleWithGradient(t, std::sqrt(2.0f) / 4.0f);
  EXPECT_NEAR(v.r, 0.5f, 1e-5f);
  EXPECT_NEAR(v.g, 0.5f, 1e-5f);
  EXPECT_EQ(v.b, 0.0f);
  // lambda = 1.25: three quarters green, a quarter blue.
  v = sampleWithGradient(t, std::exp2(1.25f) / 4.0f);
  EXPECT_NEAR(v.g, 0.75f, 1e-5f);
  EXPECT_NEAR(v.b, 0.25f, 1e-5f);
}

TEST(Texture, EveryDepthComparison) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  s.compareEnable = true;
  Texture t(interp::ImageDim::Dim2D, false, {level(1, 1, {0.5f, 0, 0, 1})}, s);
  t.setDepthFormat(true);
  struct Case { CompareFunc func; float below, equal, above; };  // results for ref 0.25, 0.5, 0.75
  const Case cases[] = {
      {CompareFunc::Never, 0, 0, 0},     {CompareFunc::Less, 1, 0, 0},    {CompareFunc::Equal, 0, 1, 0},
      {CompareFunc::LessEqual, 1, 1, 0}, {CompareFunc::Greater, 0, 0, 1}, {CompareFunc::NotEqual, 1, 0, 1},
      {CompareFunc::GreaterEqual, 0, 1, 1}, {CompareFunc::Always, 1, 1, 1},
  };
  for (const Case& c : cases) {
    t.sampler().compareFunc = c.func;
    EXPECT_EQ(sample2D(t, 0.5f, 0.5f, 0, true, 0.25f).x, c.below) << int(c.func);
    EXPECT_EQ(sample2D(t, 0.5f, 0.5f, 0, true, 0.5f).x, c.equal) << int(c.func);
    EXPECT_EQ(sample2D(t, 0.5f, 0.5f, 0, true, 0.75f).x, c.above) << int(c.func);
  }
  // Linear filtering compares each texel first, then weighs the results (PCF).
  Texture pcf(interp::ImageDim::Dim2D, false, {level(2, 1, {0.25f, 0, 0, 1, 0.75f, 0, 0, 1})}, s);
  pcf.setDepthFormat(true);
  pcf.sampler().magFilter = pcf.sampler().minFilter = TextureFilter::Linear;
  pcf.sampler().compareFunc = CompareFunc::LessEqual;
  pcf.sampler().wrap = {TextureWrap::ClampToEdge, TextureWrap::ClampToEdge, TextureWrap::ClampToEdge};
  EXPECT_FLOAT_EQ(sample2D(pcf, 0.5f, 0.5f, 0, true, 0.5f).x, 0.5f);
}

// A cube map with 2x2 faces: face f holds (f / 8, texel index / 4, 0, 1), texels 0..3 row by row.
Texture cubeTexture(bool arrayed = false) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  const int layers = arrayed ? 2 : 1;
  std::vector<float> rgba;
  for (int layer = 0; layer < layers; ++layer)
    for (int face = 0; face < 6; ++face)
      for (int texel = 0; texel < 4; ++texel) rgba.insert(rgba.end(), {face / 8.0f, texel / 4.0f, float(layer), 1});
  return Texture(interp::ImageDim::Cube, arrayed, {TextureLevel{2, 2, 6 * layers, rgba}}, s);
}

glm::vec4 sampleCube(const Texture& t, float x, float y, float z, float layer = 0.0f) {
  interp::SampleRequest req;
  req.coordCount = t.arrayed() ? 4 : 3;
  req.coord[0][0] = x, req.coord[1][0] = y, req.coord[2][0] = z, req.coord[3][0] = layer;
  req.explicitLod = true;
  req.lanes = 1;
  interp::SampleResult out{};
  t.sample(req, out);
  return resultLane(out);
}

TEST(Texture, CubeFaceSelectionFollowsTheSpecTable) {
  Texture t = cubeTexture();
  EXPECT_EQ(sampleCube(t, 1, 0.1f, 0.2f).x, 0 / 8.0f);   // +X
  EXPECT_EQ(sampleCube(t, -1, 0.1f, 0.2f).x, 1 / 8.0f);  // -X
  EXPECT_EQ(sampleCube(t, 0.1f, 1, 0.2f).x, 2 / 8.0f);   // +Y
  EXPECT_EQ(sampleCube(t, 0.1f, -1, 0.2f).x, 3 / 8.0f);  // -Y
  EXPECT_EQ(sampleCube(t, 0.1f, 0.2f, 1).x, 4 / 8.0f);   // +Z
  EXPECT_EQ(sampleCube(t, 0.1f, 0.2f, -1).x, 5 / 8.0f);  // -Z
  // +X: sc = -rz, tc = -ry. r = (1, -0.5, -0.5): s = t = (0.5 + 1) / 2 = 0.75 -> texel (1, 1) = 3.
  EXPECT_EQ(sampleCube(t, 1, -0.5f, -0.5f).y, 3 / 4.0f);
  // r = (1, 0.5, 0.5): s = t = 0.25 -> texel (0, 0).
  EXPECT_EQ(sampleCube(t, 1, 0.5f, 0.5f).y, 0.0f);
  // +Y: sc = rx, tc = rz. r = (0.5, 1, -0.5): s = 0.75, t = 0.25 -> texel (1, 0) = 1.
  EXPECT_EQ(sampleCube(t, 0.5f, 1, -0.5f).y, 1 / 4.0f);
  // -Z: sc = -rx, tc = -ry. r = (0.5, -0.5, -1): s = 0.25, t = 0.75 -> texel (0, 1) = 2.
  EXPECT_EQ(sampleCube(t, 0.5f, -0.5f, -1).y, 2 / 4.0f);
  // The length of the direction does not matter.
  EXPECT_EQ(sampleCube(t, 10, -5, -5).y, 3 / 4.0f);
}

TEST(Texture, CubeArraysPickTheLayer) {
  Texture t = cubeTexture(true);
  glm::vec4 v = sampleCube(t, 0, 0, -1, 1.0f);
  EXPECT_EQ(v.x, 5 / 8.0f);
  EXPECT_EQ(v.z, 1.0f);
  EXPECT_EQ(t.size(0), (std::array<int32_t, 3>{2, 2, 2}));
  EXPECT_EQ(cubeTexture().size(0), (std::array<int32_t, 3>{2, 2, 0}));
}

TEST(Texture, ArraysAnd3D) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  // 2D array: 1x1 layers 0, 1, 2 holding 0, 0.5, 1; the layer coordinate rounds.
  Texture array(interp::ImageDim::Dim2D, true, {TextureLevel{1, 1, 3, {0, 0, 0, 1, 0.5f, 0, 0, 1, 1, 0, 0, 1}}}, s);
  interp::SampleRequest req;
  req.coordCount = 3;
  req.coord[0][0] = req.coord[1][0] = 0.5f;
  req.coord[2][0] = 1.4f;  // layer round(1.4) = 1
  req.coord[2][1] = 7.0f;  // clamped to the last layer
  req.explicitLod = true;
  req.lanes = 3;
  interp::SampleResult out{};
  array.sample(req, out);
  EXPECT_EQ(resultLane(out, 0).x, 0.5f);
  EXPECT_EQ(resultLane(out, 1).x, 1.0f);
  EXPECT_EQ(array.size(0), (std::array<int32_t, 3>{1, 1, 3}));
  // 3D, linear: halfway between two slices along r.
  s.minFilter = s.magFilter = TextureFilter::Linear;
  s.wrap = {TextureWrap::ClampToEdge, TextureWrap::ClampToEdge, TextureWrap::ClampToEdge};
  Texture volume(interp::ImageDim::Dim3D, false, {TextureLevel{1, 1, 2, {0, 0, 0, 1, 1, 1, 1, 1}}}, s);
  req.coord[2][0] = 0.5f;
  req.lanes = 1;
  volume.sample(req, out);
  EXPECT_FLOAT_EQ(resultLane(out).x, 0.5f);
  EXPECT_EQ(volume.size(0), (std::array<int32_t, 3>{1, 1, 2}));
}

TEST(Texture, TexelFetchAndSize) {
  Texture t = threeLevels(TextureFilter::NearestMipmapNearest);
  interp::SampleRequest req;
  req.integerCoords = true;
  req.coordCount = 2;
  req.coord[0][0] = std::bit_cast<float>(1);
  req.coord[1][0] = std::bit_cast<float>(0);
  req.explicitLod = true;
  req.lod[0] = std::bit_cast<float>(1);  // level 1: green
  req.coord[0][1] = std::bit_cast<float>(5);  // outside level 0: zeros
  req.lod[1] = std::bit_cast<float>(0);
  req.lanes = 3;
  interp::SampleResult out{};
  t.sample(req, out);
  EXPECT_EQ(resultLane(out, 0), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(resultLane(out, 1), glm::vec4(0, 0, 0, 0));
  EXPECT_EQ(t.size(0), (std::array<int32_t, 3>{4, 4, 0}));
  EXPECT_EQ(t.size(2), (std::array<int32_t, 3>{1, 1, 0}));
  EXPECT_EQ(t.levels(), 3);
}

TEST(Texture, IntegerFormatsReturnIntegerBits) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Nearest;
  Texture t(interp::ImageDim::Dim2D, false, {level(1, 1, {-3, 7, 0, 1})}, s);
  t.setFormat(TexelFormat::Int);
  interp::SampleRequest req;
  req.coordCount = 2;
  req.explicitLod = true;
  req.lanes = 1;
  interp::SampleResult out{};
  t.sample(req, out);
  EXPECT_EQ(std::bit_cast<int32_t>(out[0][0]), -3);
  EXPECT_EQ(std::bit_cast<int32_t>(out[1][0]), 7);
  EXPECT_EQ(std::bit_cast<int32_t>(out[3][0]), 1);
  t.sampler().magFilter = TextureFilter::Linear;  // integer formats cannot filter: incomplete
  EXPECT_FALSE(t.complete());
}

TEST(Texture, GatherReturnsOneComponentOfTheFourTexels) {
  SamplerState s;
  s.minFilter = s.magFilter = TextureFilter::Linear;
  // 2x2: red channel 0.1 (0,0), 0.2 (1,0), 0.3 (0,1), 0.4 (1,1).
  Texture t(interp::ImageDim::Dim2D, false, {level(2, 2, {0.1f, 0, 0, 1, 0.2f, 0, 0, 1, 0.3f, 0, 0, 1, 0.4f, 0, 0, 1})}, s);
  interp::SampleRequest req;
  req.coordCount = 2;
  req.coord[0][0] = req.coord[1][0] = 0.5f;
  req.gatherComponent = 0;
  req.lanes = 1;
  interp::SampleResult out{};
  t.sample(req, out);
  EXPECT_EQ(resultLane(out), glm::vec4(0.3f, 0.4f, 0.2f, 0.1f));  // (i0,j1) (i1,j1) (i1,j0) (i0,j0)
}

TEST(Texture, QueryLodReportsLambda) {
  Texture t = threeLevels(TextureFilter::LinearMipmapLinear);
  interp::SampleRequest req;
  req.coordCount = 2;
  req.hasGrad = true;
  req.ddx[0][0] = 2.0f;  // 8 texels per pixel: lambda 3, the chain ends at level 2
  req.lanes = 1;
  interp::SampleResult out{};
  t.queryLod(req, out);
  EXPECT_FLOAT_EQ(std::bit_cast<float>(out[0][0]), 2.0f);
  EXPECT_FLOAT_EQ(std::bit_cast<float>(out[1][0]), 3.0f);
}

}  // namespace
}  // namespace pipette::pipeline
