// Arithmetic opcodes: element-wise float and integer operations (with division by zero
// that must not fault), and the linear-algebra instructions against hand-computed values.
#include <gtest/gtest.h>

#include "tests/interpreter/helpers/spirv_fixture.hpp"

namespace pipette::test {
namespace {

TEST(Arithmetic, FloatElementwisePerLane) {
  auto m = buildFragment("", R"(
      %s = OpFAdd %v4f %a %b
      %d = OpFSub %v4f %s %b
      %p = OpFMul %v4f %d %b
      %q = OpFDiv %v4f %p %b
      %r = OpFAdd %v4f %q %s
      OpStore %out0 %r
      OpReturn)");
  ASSERT_TRUE(m);
  std::vector<Vec4> a, b;
  for (int l = 0; l < 16; ++l) {
    a.push_back({float(l), 1.0f, -2.0f, 0.5f});
    b.push_back({2.0f, float(l + 1), 4.0f, 8.0f});
  }
  LaneRun r = runLanes(m, a, b);
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (int l = 0; l < 16; ++l)
    for (int c = 0; c < 4; ++c)
      EXPECT_FLOAT_EQ(r.out[l][c], a[l][c] + (a[l][c] + b[l][c])) << "lane " << l << " c " << c;
}

TEST(Arithmetic, FModTakesDivisorSignFRemDividendSign) {
  auto m = buildFragment("", R"(
      %x = OpCompositeExtract %f32 %a 0
      %y = OpCompositeExtract %f32 %a 1
      %mod = OpFMod %f32 %x %y
      %rem = OpFRem %f32 %x %y
      %neg = OpFNegate %f32 %x
      %v = OpCompositeConstruct %v4f %mod %rem %neg %y
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, {{-7.0f, 3.0f, 0, 0}}, {});
  ASSERT_TRUE(r.result.ok);
  EXPECT_FLOAT_EQ(r.out[0][0], 2.0f);   // mod(-7, 3) = 2
  EXPECT_FLOAT_EQ(r.out[0][1], -1.0f);  // fmod(-7, 3) = -1
  EXPECT_FLOAT_EQ(r.out[0][2], 7.0f);
}

TEST(Arithmetic, IntegerDivisionByZeroDoesNotFault) {
  auto m = buildFragment("%imin = OpConstant %i32 -2147483648\n%im1 = OpConstant %i32 -1\n", R"(
      %ai = OpConvertFToS %v4i %a
      %bi = OpConvertFToS %v4i %b
      %q = OpSDiv %v4i %ai %bi
      %r = OpSMod %v4i %ai %bi
      %s = OpSRem %v4i %ai %bi
      %e = OpSDiv %i32 %imin %im1
      %q0 = OpCompositeExtract %i32 %q 0
      %r0 = OpCompositeExtract %i32 %r 0
      %s0 = OpCompositeExtract %i32 %s 0
      %q1 = OpCompositeExtract %i32 %q 1
      %v = OpCompositeConstruct %v4i %q0 %r0 %s0 %q1
      %f = OpConvertSToF %v4f %v
      OpStore %out0 %f
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, {{-7.0f, 5.0f, 0, 0}}, {{2.0f, 0.0f, 0, 0}});
  ASSERT_TRUE(r.result.ok);
  EXPECT_FLOAT_EQ(r.out[0][0], -3.0f);  // -7 / 2 truncates
  EXPECT_FLOAT_EQ(r.out[0][1], 1.0f);   // SMod(-7, 2): sign of divisor
  EXPECT_FLOAT_EQ(r.out[0][2], -1.0f);  // SRem(-7, 2): sign of dividend
  EXPECT_FLOAT_EQ(r.out[0][3], 0.0f);   // 5 / 0: no fault, 0
}

TEST(Arithmetic, MatrixTimesVectorIsColumnMajor) {
  // Columns are in0, in1, (0,0,1,0), (10,20,30,1): M*v = v.x*col0 + v.y*col1 + v.z*col2 + v.w*col3.
  auto m = buildFragment(R"(
      %c2 = OpConstantComposite %v4f %f0 %f0 %f1 %f0
      %f10 = OpConstant %f32 10
      %f20 = OpConstant %f32 20
      %f30 = OpConstant %f32 30
      %c3 = OpConstantComposite %v4f %f10 %f20 %f30 %f1
      %vec = OpConstantComposite %v4f %f1 %f2 %f1 %f1)", R"(
      %mat = OpCompositeConstruct %m4 %a %b %c2 %c3
      %mv = OpMatrixTimesVector %v4f %mat %vec
      %vm = OpVectorTimesMatrix %v4f %vec %mat
      %t = OpTranspose %m4 %mat
      %tv = OpMatrixTimesVector %v4f %t %vec
      %d = OpFSub %v4f %tv %vm
      %r = OpFAdd %v4f %mv %d
      OpStore %out0 %r
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, {{1, 2, 3, 4}}, {{5, 6, 7, 8}});
  ASSERT_TRUE(r.result.ok);
  // v = (1,2,1,1): 1*(1,2,3,4) + 2*(5,6,7,8) + (0,0,1,0) + (10,20,30,1); transpose(M)*v == v*M.
  EXPECT_FLOAT_EQ(r.out[0][0], 1 + 10 + 0 + 10);
  EXPECT_FLOAT_EQ(r.out[0][1], 2 + 12 + 0 + 20);
  EXPECT_FLOAT_EQ(r.out[0][2], 3 + 14 + 1 + 30);
  EXPECT_FLOAT_EQ(r.out[0][3], 4 + 16 + 0 + 1);
}

TEST(Arithmetic, MatrixTimesMatrixOuterProductDot) {
  auto m = buildFragment("", R"(
      %a3 = OpVectorShuffle %v3f %a %a 0 1 2
      %b3 = OpVectorShuffle %v3f %b %b 0 1 2
      %op = OpOuterProduct %m3 %a3 %b3
      %mm = OpMatrixTimesMatrix %m3 %op %op
      %col1 = OpCompositeExtract %v3f %mm 1
      %e = OpCompositeExtract %f32 %op 2 1
      %dt = OpDot %f32 %a3 %b3
      %x = OpCompositeExtract %f32 %col1 0
      %v = OpCompositeConstruct %v4f %e %dt %x %f0
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, {{1, 2, 3, 0}}, {{4, 5, 6, 0}});
  ASSERT_TRUE(r.result.ok);
  EXPECT_FLOAT_EQ(r.out[0][0], 2.0f * 6.0f);  // outer(a,b)[col 2][row 1] = a[1]*b[2]
  EXPECT_FLOAT_EQ(r.out[0][1], 32.0f);
  // (a b^T)(a b^T) = a (b.a) b^T: column 1 row 0 = a[0] * 32 * b[1]
  EXPECT_FLOAT_EQ(r.out[0][2], 1.0f * 32.0f * 5.0f);
}

TEST(Arithmetic, DenormalsFlushToZeroAsOnGpus) {
  auto m = buildFragment("", R"(
      %x = OpCompositeExtract %f32 %a 0
      %y = OpCompositeExtract %f32 %a 1
      %p = OpFMul %f32 %x %y
      %z = OpFOrdEqual %bool %p %f0
      %d = OpCompositeExtract %f32 %a 2
      %dz = OpFOrdEqual %bool %d %f0
      %zf = OpSelect %f32 %z %f1 %f0
      %dzf = OpSelect %f32 %dz %f1 %f0
      %v = OpCompositeConstruct %v4f %p %zf %dzf %f0
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  // 1e-20 * 1e-20 underflows to a denormal in IEEE arithmetic; 1e-40 is a denormal input.
  LaneRun r = runLanes(m, {{1e-20f, 1e-20f, 1e-40f, 0}}, {});
  ASSERT_TRUE(r.result.ok);
  EXPECT_EQ(r.out[0][0], 0.0f);
  EXPECT_EQ(r.out[0][1], 1.0f);  // the product compares equal to zero
  EXPECT_EQ(r.out[0][2], 1.0f);  // a denormal operand reads as zero
}

}  // namespace
}  // namespace pipette::test
