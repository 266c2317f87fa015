// The pipeline's texture sampler on hand-computed cases: nearest and linear filtering, wrap
// modes and border colour, mipmap level selection from derivatives, depth comparison.
#include <gtest/gtest.h>

#include <bit>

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

}  // namespace
}  // namespace pipette::pipeline
