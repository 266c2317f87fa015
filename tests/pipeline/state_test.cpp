// Draw state: the defaults are OpenGL's initial state.
#include "pipeline/state.hpp"

#include <gtest/gtest.h>

namespace pipette::pipeline {
namespace {

TEST(DrawState, DefaultsAreGlInitialState) {
  DrawState s;
  EXPECT_EQ(s.topology, PrimitiveTopology::Triangles);
  EXPECT_EQ(s.raster.provokingVertex, ProvokingVertex::Last);
  EXPECT_EQ(s.raster.frontFace, FrontFace::CounterClockwise);
  EXPECT_EQ(s.raster.cullMode, CullMode::None);
  EXPECT_EQ(s.raster.pointSize, 1.0f);
  EXPECT_EQ(s.raster.lineWidth, 1.0f);
  EXPECT_EQ(s.raster.clipDistancesEnabled, 0);
  EXPECT_FALSE(s.depth.testEnable);
  EXPECT_EQ(s.depth.func, CompareFunc::Less);
  EXPECT_TRUE(s.depth.writeMask);
  EXPECT_EQ(s.depth.clearValue, 1.0f);
  EXPECT_EQ(s.depthRange.nearValue, 0.0f);
  EXPECT_EQ(s.depthRange.farValue, 1.0f);
  for (const ColorTargetState& t : s.targets) {
    EXPECT_FALSE(t.blend.enable);
    EXPECT_EQ(t.blend.srcRgb, BlendFactor::One);
    EXPECT_EQ(t.blend.dstRgb, BlendFactor::Zero);
    EXPECT_EQ(t.blend.rgbEquation, BlendEquation::Add);
    EXPECT_EQ(t.writeMask, kColorWriteAll);
  }
}

}  // namespace
}  // namespace pipette::pipeline
