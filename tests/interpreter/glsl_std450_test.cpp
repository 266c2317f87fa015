// GLSL.std.450 functions against the C library and hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/interpreter/helpers/spirv_fixture.hpp"

namespace pipette::test {
namespace {

LaneRun runBody(const std::string& decl, const std::string& body, Vec4 a, Vec4 b) {
  std::string error;
  auto m = assembleModule(fragmentModule(decl, body), &error);
  EXPECT_TRUE(m) << error;
  if (!m) return {};
  LaneRun r = runLanes(m, {a}, {b});
  EXPECT_TRUE(r.result.ok) << r.result.error;
  return r;
}

TEST(GlslStd450, ElementwiseFunctions) {
  LaneRun r = runBody("", R"(
      %fl = OpExtInst %v4f %std Floor %a
      %fr = OpExtInst %v4f %std Fract %a
      %cl = OpExtInst %v4f %std FClamp %a %b %b
      %mx = OpExtInst %v4f %std FMix %a %b %b
      %s = OpFAdd %v4f %fl %fr
      OpStore %out0 %mx
      OpReturn)", {-1.25f, 2.5f, 0.0f, 3.0f}, {0.5f, 0.25f, 1.0f, 0.0f});
  ASSERT_EQ(r.out.size(), interp::kLanes);
  // mix(x, y, a) = x (1 - a) + y a with a = y
  EXPECT_FLOAT_EQ(r.out[0][0], -1.25f * 0.5f + 0.5f * 0.5f);
  EXPECT_FLOAT_EQ(r.out[0][1], 2.5f * 0.75f + 0.25f * 0.25f);
  EXPECT_FLOAT_EQ(r.out[0][2], 1.0f);
  EXPECT_FLOAT_EQ(r.out[0][3], 3.0f);
}

TEST(GlslStd450, GeometricFunctions) {
  LaneRun r = runBody("", R"(
      %a3 = OpVectorShuffle %v3f %a %a 0 1 2
      %b3 = OpVectorShuffle %v3f %b %b 0 1 2
      %len = OpExtInst %f32 %std Length %a3
      %n = OpExtInst %v3f %std Normalize %a3
      %ny = OpCompositeExtract %f32 %n 1
      %c = OpExtInst %v3f %std Cross %a3 %b3
      %cz = OpCompositeExtract %f32 %c 2
      %rf = OpExtInst %v3f %std Reflect %a3 %b3
      %rx = OpCompositeExtract %f32 %rf 0
      %v = OpCompositeConstruct %v4f %len %ny %cz %rx
      OpStore %out0 %v
      OpReturn)", {3, 4, 0, 0}, {0, 1, 0, 0});
  EXPECT_FLOAT_EQ(r.out[0][0], 5.0f);
  EXPECT_FLOAT_EQ(r.out[0][1], 0.8f);
  EXPECT_FLOAT_EQ(r.out[0][2], 3.0f * 1.0f - 4.0f * 0.0f);
  EXPECT_FLOAT_EQ(r.out[0][3], 3.0f);  // reflect((3,4,0), (0,1,0)) = (3,-4,0)
}

TEST(GlslStd450, DeterminantAndInverse) {
  LaneRun r = runBody("%f3 = OpConstant %f32 3\n%f4 = OpConstant %f32 4\n"
                      "%c0 = OpConstantComposite %v3f %f2 %f0 %f0\n"
                      "%c1 = OpConstantComposite %v3f %f1 %f3 %f0\n"
                      "%c2 = OpConstantComposite %v3f %f0 %f1 %f4\n", R"(
      %m = OpCompositeConstruct %m3 %c0 %c1 %c2
      %det = OpExtInst %f32 %std Determinant %m
      %inv = OpExtInst %m3 %std MatrixInverse %m
      %prod = OpMatrixTimesMatrix %m3 %m %inv
      %d00 = OpCompositeExtract %f32 %prod 0 0
      %d10 = OpCompositeExtract %f32 %prod 1 0
      %d22 = OpCompositeExtract %f32 %prod 2 2
      %v = OpCompositeConstruct %v4f %det %d00 %d10 %d22
      OpStore %out0 %v
      OpReturn)", {}, {});
  EXPECT_FLOAT_EQ(r.out[0][0], 24.0f);  // upper-triangular transpose: 2*3*4
  EXPECT_NEAR(r.out[0][1], 1.0f, 1e-6);
  EXPECT_NEAR(r.out[0][2], 0.0f, 1e-6);
  EXPECT_NEAR(r.out[0][3], 1.0f, 1e-6);
}

TEST(GlslStd450, PackUnpackRoundTrip) {
  LaneRun r = runBody("", R"(
      %a2 = OpVectorShuffle %v2f %a %a 0 1
      %p = OpExtInst %u32 %std PackHalf2x16 %a2
      %u = OpExtInst %v2f %std UnpackHalf2x16 %p
      %pn = OpExtInst %u32 %std PackUnorm4x8 %b
      %un = OpExtInst %v4f %std UnpackUnorm4x8 %pn
      %ux = OpCompositeExtract %f32 %u 0
      %uy = OpCompositeExtract %f32 %u 1
      %nx = OpCompositeExtract %f32 %un 0
      %ny = OpCompositeExtract %f32 %un 1
      %v = OpCompositeConstruct %v4f %ux %uy %nx %ny
      OpStore %out0 %v
      OpReturn)", {1.5f, -0.333333f, 0, 0}, {0.5f, 2.0f, 0, 0});
  EXPECT_FLOAT_EQ(r.out[0][0], 1.5f);
  EXPECT_NEAR(r.out[0][1], -0.333333f, 2e-4);
  EXPECT_FLOAT_EQ(r.out[0][2], 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(r.out[0][3], 1.0f);  // clamped
}

TEST(GlslStd450, MinMaxClampReturnTheNumberBesideANaN) {
  LaneRun r = runBody("", R"(
      %zero = OpFSub %f32 %f0 %f0
      %nan = OpFDiv %f32 %zero %zero
      %x = OpCompositeExtract %f32 %a 0
      %mx = OpExtInst %f32 %std FMax %nan %x
      %mn = OpExtInst %f32 %std FMin %x %nan
      %cl = OpExtInst %f32 %std FClamp %nan %f1 %f2
      %v = OpCompositeConstruct %v4f %mx %mn %cl %f0
      OpStore %out0 %v
      OpReturn)", {3.0f, 0, 0, 0}, {});
  EXPECT_EQ(r.out[0][0], 3.0f);
  EXPECT_EQ(r.out[0][1], 3.0f);
  EXPECT_EQ(r.out[0][2], 1.0f);
}

}  // namespace
}  // namespace pipette::test
