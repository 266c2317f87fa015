// Output merger: every depth function, every blend factor and equation on one example,
// separate RGB/alpha, unorm clamping and rounding, write masks, depth write mask.
#include "pipeline/output_merger.hpp"

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

namespace pipette::pipeline {
namespace {

TEST(OutputMerger, EveryDepthFunc) {
  // fragment 0.5 against stored 0.25 (fragment farther), 0.5 (equal), 0.75 (fragment nearer).
  struct Case { CompareFunc f; bool farther, equal, nearer; };
  const Case cases[] = {
      {CompareFunc::Never, false, false, false},       {CompareFunc::Less, false, false, true},
      {CompareFunc::Equal, false, true, false},        {CompareFunc::LessEqual, false, true, true},
      {CompareFunc::Greater, true, false, false},      {CompareFunc::NotEqual, true, false, true},
      {CompareFunc::GreaterEqual, true, true, false},  {CompareFunc::Always, true, true, true},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(compareDepth(c.f, 0.5f, 0.25f), c.farther) << int(c.f);
    EXPECT_EQ(compareDepth(c.f, 0.5f, 0.5f), c.equal) << int(c.f);
    EXPECT_EQ(compareDepth(c.f, 0.5f, 0.75f), c.nearer) << int(c.f);
  }
}

TEST(OutputMerger, DepthTestWritesOnlyWhenEnabledPassingAndMasked) {
  Framebuffer fb({2, 1, {ColorFormat::Rgba8Unorm}, true});
  fb.clearDepth(0.5f);
  DrawState s;
  OutputMerger om(s, fb);
  EXPECT_TRUE(om.testDepth(0, 0, 0.9f));  // test disabled: passes, depth untouched
  EXPECT_EQ(fb.depthBuffer().load(0, 0), 0.5f);
  s.depth.testEnable = true;
  EXPECT_FALSE(om.testDepth(0, 0, 0.9f));  // LESS: 0.9 < 0.5 fails
  EXPECT_TRUE(om.wouldPassDepth(0, 0, 0.25f));
  EXPECT_EQ(fb.depthBuffer().load(0, 0), 0.5f);
  EXPECT_TRUE(om.testDepth(0, 0, 0.25f));
  EXPECT_EQ(fb.depthBuffer().load(0, 0), 0.25f);
  s.depth.writeMask = false;
  EXPECT_TRUE(om.testDepth(1, 0, 0.125f));
  EXPECT_EQ(fb.depthBuffer().load(1, 0), 0.5f);
  s.depth.writeMask = true;
  EXPECT_TRUE(om.testDepth(1, 0, -3.0f));  // clamped to 0
  EXPECT_EQ(fb.depthBuffer().load(1, 0), 0.0f);
}

const glm::vec4 kSrc{0.8f, 0.6f, 0.4f, 0.5f}, kDst{0.2f, 0.4f, 0.6f, 0.25f}, kConst{0.1f, 0.2f, 0.3f, 0.4f};

TEST(OutputMerger, EveryBlendFactor) {
  struct Case { BlendFactor f; glm::vec4 expected; };
  const Case cases[] = {
      {BlendFactor::Zero, {0, 0, 0, 0}},
      {BlendFactor::One, {1, 1, 1, 1}},
      {BlendFactor::SrcColor, kSrc},
      {BlendFactor::OneMinusSrcColor, {0.2f, 0.4f, 0.6f, 0.5f}},
      {BlendFactor::DstColor, kDst},
      {BlendFactor::OneMinusDstColor, {0.8f, 0.6f, 0.4f, 0.75f}},
      {BlendFactor::SrcAlpha, glm::vec4(0.5f)},
      {BlendFactor::OneMinusSrcAlpha, glm::vec4(0.5f)},
      {BlendFactor::DstAlpha, glm::vec4(0.25f)},
      {BlendFactor::OneMinusDstAlpha, glm::vec4(0.75f)},
      {BlendFactor::ConstantColor, kConst},
      {BlendFactor::OneMinusConstantColor, {0.9f, 0.8f, 0.7f, 0.6f}},
      {BlendFactor::ConstantAlpha, glm::vec4(0.4f)},
      {BlendFactor::OneMinusConstantAlpha, glm::vec4(0.6f)},
      {BlendFactor::SrcAlphaSaturate, {0.5f, 0.5f, 0.5f, 1.0f}},  // min(0.5, 1 - 0.25)
  };
  for (const Case& c : cases) {
    glm::vec4 f = blendFactor(c.f, kSrc, kDst, kConst);
    for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(f[i], c.expected[i]) << "factor " << int(c.f) << " channel " << i;
  }
}

TEST(OutputMerger, EveryBlendEquationWithSeparateAlpha) {
  BlendState b;
  b.enable = true;
  b.srcRgb = BlendFactor::SrcAlpha;           // 0.5
  b.dstRgb = BlendFactor::OneMinusSrcAlpha;   // 0.5
  b.srcAlpha = BlendFactor::One;
  b.dstAlpha = BlendFactor::Zero;
  struct Case { BlendEquation eq; glm::vec3 rgb; float alphaWithAdd; };
  const Case cases[] = {
      {BlendEquation::Add, {0.5f, 0.5f, 0.5f}, 0.5f},              // 0.5 s + 0.5 d
      {BlendEquation::Subtract, {0.3f, 0.1f, -0.1f}, 0.5f},        // 0.5 s - 0.5 d
      {BlendEquation::ReverseSubtract, {-0.3f, -0.1f, 0.1f}, 0.5f},
      {BlendEquation::Min, {0.2f, 0.4f, 0.4f}, 0.5f},
      {BlendEquation::Max, {0.8f, 0.6f, 0.6f}, 0.5f},
  };
  for (const Case& c : cases) {
    b.rgbEquation = c.eq;
    b.alphaEquation = BlendEquation::Add;  // alpha: 1 * 0.5 + 0 * 0.25
    glm::vec4 r = blendColors(b, kSrc, kDst, kConst);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r[i], c.rgb[i], 1e-6f) << "equation " << int(c.eq);
    EXPECT_FLOAT_EQ(r.a, c.alphaWithAdd);
  }
  b.alphaEquation = BlendEquation::ReverseSubtract;  // 0 * 0.25 - 1 * 0.5
  EXPECT_FLOAT_EQ(blendColors(b, kSrc, kDst, kConst).a, -0.5f);
  b.alphaEquation = BlendEquation::Min;
  EXPECT_FLOAT_EQ(blendColors(b, kSrc, kDst, kConst).a, 0.25f);
  b.enable = false;
  EXPECT_EQ(blendColors(b, kSrc, kDst, kConst), kSrc);
}

TEST(OutputMerger, UnormTargetsClampAndRound) {
  Framebuffer fb({1, 1, {ColorFormat::Rgba8Unorm, ColorFormat::Rgba32Float}, false});
  fb.clearColor({0.2f, 0.4f, 0.6f, 0.25f});  // stored bytes 51, 102, 153, 64
  DrawState s;
  for (int t = 0; t < 2; ++t) {
    s.targets[t].blend.enable = true;
    s.targets[t].blend.rgbEquation = BlendEquation::Add;
    s.targets[t].blend.srcRgb = s.targets[t].blend.dstRgb = BlendFactor::One;
    s.targets[t].blend.srcAlpha = s.targets[t].blend.dstAlpha = BlendFactor::One;
  }
  OutputMerger om(s, fb);
  om.writeColor(0, 0, 0, {2.0f, -1.0f, 0.1f, 0.5f});
  om.writeColor(1, 0, 0, {2.0f, -1.0f, 0.1f, 0.5f});
  // Unorm: source clamped to (1, 0, 0.1, 0.5) first; 1 + 0.2 -> 1 -> 255; 0 + 102/255 -> 102;
  // 0.1 + 153/255 = 0.7 -> 178.5 + 0.5 -> 179; 0.5 + 64/255 -> 0.751 -> 192.
  const uint8_t* px = fb.colorTarget(0).bytes().data();
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 102);
  EXPECT_EQ(px[2], 179);
  EXPECT_EQ(px[3], 192);
  // Float: nothing is clamped.
  glm::vec4 f = fb.colorTarget(1).loadPixel(0, 0);
  EXPECT_FLOAT_EQ(f.r, 2.2f);
  EXPECT_FLOAT_EQ(f.g, -0.6f);
  EXPECT_FLOAT_EQ(f.b, 0.7f);
  EXPECT_FLOAT_EQ(f.a, 0.75f);
}

TEST(OutputMerger, ColorWriteMaskKeepsMaskedChannels) {
  Framebuffer fb({1, 1, {ColorFormat::Rgba8Unorm}, false});
  fb.clearColor({0.2f, 0.4f, 0.6f, 0.8f});
  DrawState s;
  s.targets[0].writeMask = 0b0101;  // red and blue only
  OutputMerger om(s, fb);
  om.writeColor(0, 0, 0, {1, 1, 1, 1});
  const uint8_t* px = fb.colorTarget(0).bytes().data();
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 102);
  EXPECT_EQ(px[2], 255);
  EXPECT_EQ(px[3], 204);
  om.writeColor(5, 0, 0, {0, 0, 0, 0});  // no such target: ignored
  EXPECT_EQ(px[0], 255);
}

}  // namespace
}  // namespace pipette::pipeline
