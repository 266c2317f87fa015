// Framebuffer: clears, the unorm8 conversion, load/store in window coordinates.
#include "pipeline/framebuffer.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace pipette::pipeline {
namespace {

TEST(Unorm8, RoundsToNearestAfterClamp) {
  EXPECT_EQ(toUnorm8(0.0f), 0);
  EXPECT_EQ(toUnorm8(1.0f), 255);
  EXPECT_EQ(toUnorm8(-3.0f), 0);
  EXPECT_EQ(toUnorm8(7.0f), 255);
  EXPECT_EQ(toUnorm8(0.5f), 128);           // 127.5 + 0.5 = 128
  EXPECT_EQ(toUnorm8(1.0f / 255.0f), 1);
  EXPECT_EQ(toUnorm8(0.498f / 255.0f), 0);  // below half a step rounds down
  EXPECT_EQ(toUnorm8(0.502f / 255.0f), 1);  // above half a step rounds up
  EXPECT_EQ(toUnorm8(std::nanf("")), 0);
}

TEST(Framebuffer, ClearsEveryTargetAndDepth) {
  Framebuffer fb({3, 2, {ColorFormat::Rgba8Unorm, ColorFormat::Rgba32Float}, true});
  ASSERT_EQ(fb.colorTargetCount(), 2u);
  fb.clearColor({0.2f, 0.4f, 1.5f, -1.0f});
  fb.clearDepth(0.25f);
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 3; ++x) {
      EXPECT_EQ(fb.colorTarget(0).bytes()[(y * 3 + x) * 4 + 0], 51);  // 0.2*255 = 51
      EXPECT_EQ(fb.colorTarget(0).bytes()[(y * 3 + x) * 4 + 1], 102);
      EXPECT_EQ(fb.colorTarget(0).bytes()[(y * 3 + x) * 4 + 2], 255);
      EXPECT_EQ(fb.colorTarget(0).bytes()[(y * 3 + x) * 4 + 3], 0);
      // Float targets are not clamped.
      EXPECT_EQ(fb.colorTarget(1).loadPixel(x, y), glm::vec4(0.2f, 0.4f, 1.5f, -1.0f));
      EXPECT_EQ(fb.depthBuffer().load(x, y), 0.25f);
    }
}

TEST(Framebuffer, StoresAtWindowCoordinatesBottomRowFirst) {
  Framebuffer fb({2, 2, {ColorFormat::Rgba8Unorm}, false});
  EXPECT_FALSE(fb.hasDepth());
  fb.clearColor(glm::vec4(0.0f));
  fb.colorTarget(0).storePixel(1, 0, {1.0f, 0.0f, 0.0f, 1.0f});  // bottom-right
  std::vector<uint8_t> rgba = fb.colorTarget(0).readRgba8();
  EXPECT_EQ(rgba[4], 255);  // index (0*2+1)*4: bottom row stored first
  EXPECT_EQ(rgba[7], 255);
  EXPECT_EQ(fb.colorTarget(0).loadPixel(1, 0), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(fb.colorTarget(0).loadPixel(0, 1), glm::vec4(0.0f));
}

TEST(Framebuffer, FloatTargetReadsBackAsRgba8) {
  ColorTarget t(1, 1, ColorFormat::Rgba32Float);
  t.storePixel(0, 0, {0.5f, 2.0f, -1.0f, 0.25f});
  std::vector<uint8_t> rgba = t.readRgba8();
  EXPECT_EQ(rgba, (std::vector<uint8_t>{128, 255, 0, 64}));  // 0.25*255+0.5 = 64.25
}

}  // namespace
}  // namespace pipette::pipeline
