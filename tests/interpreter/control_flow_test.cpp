// Structured control flow in lockstep: lanes that branch differently, leave a loop at
// different iterations, fall through switch cases, return early or are discarded must each
// get the result a lone invocation would.
#include <gtest/gtest.h>

#include "tests/interpreter/helpers/spirv_fixture.hpp"

namespace pipette::test {
namespace {

std::vector<Vec4> lanesWithX(float (*f)(int)) {
  std::vector<Vec4> v;
  for (int l = 0; l < 16; ++l) v.push_back({f(l), 0, 0, 0});
  return v;
}

TEST(ControlFlow, IfElseDivergesAndReconvergesWithPhi) {
  auto m = buildFragment("%f5 = OpConstant %f32 5\n", R"(
      %x = OpCompositeExtract %f32 %a 0
      %c = OpFOrdLessThan %bool %x %f5
      OpSelectionMerge %merge None
      OpBranchConditional %c %then %else
   %then = OpLabel
      %t = OpFMul %f32 %x %f2
      OpBranch %merge
   %else = OpLabel
      %e = OpFAdd %f32 %x %f1
      OpBranch %merge
  %merge = OpLabel
      %p = OpPhi %f32 %t %then %e %else
      %v = OpCompositeConstruct %v4f %p %x %f0 %f1
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, lanesWithX([](int l) { return float(l); }), {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (int l = 0; l < 16; ++l) EXPECT_FLOAT_EQ(r.out[l][0], l < 5 ? 2.0f * l : l + 1.0f) << l;
}

// for (i = 0; ; ++i) { if (i >= n) break; if (i == 2) continue; sum += i; }
TEST(ControlFlow, LoopWithBreakAndContinueAtDifferentIterations) {
  auto m2 = buildFragment("", std::string("%xf = OpCompositeExtract %f32 %a 0\n") + R"(
      %n = OpConvertFToS %i32 %xf
      OpBranch %header
 %header = OpLabel
      %i = OpPhi %i32 %i0 %entry %inext %cont
      %sum = OpPhi %i32 %i0 %entry %sumnext %cont
      OpLoopMerge %exit %cont None
      OpBranch %body
   %body = OpLabel
      %done = OpSGreaterThanEqual %bool %i %n
      OpSelectionMerge %bodymerge None
      OpBranchConditional %done %exit %bodymerge
 %bodymerge = OpLabel
      %skip = OpIEqual %bool %i %i2
      OpSelectionMerge %addmerge None
      OpBranchConditional %skip %addmerge %add
    %add = OpLabel
      %added = OpIAdd %i32 %sum %i
      OpBranch %addmerge
 %addmerge = OpLabel
      %sumnext = OpPhi %i32 %sum %bodymerge %added %add
      OpBranch %cont
   %cont = OpLabel
      %inext = OpIAdd %i32 %i %i1
      OpBranch %header
   %exit = OpLabel
      %sf = OpConvertSToF %f32 %sum
      %itf = OpConvertSToF %f32 %i
      %v = OpCompositeConstruct %v4f %sf %itf %f0 %f1
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m2);
  LaneRun r = runLanes(m2, lanesWithX([](int l) { return float(l); }), {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (int n = 0; n < 16; ++n) {
    int sum = 0;
    for (int i = 0; i < n; ++i)
      if (i != 2) sum += i;
    EXPECT_FLOAT_EQ(r.out[n][0], float(sum)) << "lane " << n;
    EXPECT_FLOAT_EQ(r.out[n][1], float(n)) << "lane " << n;
  }
}

TEST(ControlFlow, SwitchWithFallthroughAndDefault) {
  // switch (n) { case 0: r = 10; break; case 1: r = 20; (fall through) case 2: r += 1; break;
  //              default: r = -1; }
  auto m = buildFragment(R"(
      %f10 = OpConstant %f32 10
      %f20 = OpConstant %f32 20
      %fm1 = OpConstant %f32 -1)", R"(
      %x = OpCompositeExtract %f32 %a 0
      %n = OpConvertFToS %i32 %x
      OpSelectionMerge %merge None
      OpSwitch %n %default 0 %case0 1 %case1 2 %case2
  %case0 = OpLabel
      OpBranch %merge
  %case1 = OpLabel
      OpBranch %case2
  %case2 = OpLabel
      %in2 = OpPhi %f32 %f20 %case1 %f0 %entry
      %plus = OpFAdd %f32 %in2 %f1
      OpBranch %merge
 %default = OpLabel
      OpBranch %merge
  %merge = OpLabel
      %r = OpPhi %f32 %f10 %case0 %plus %case2 %fm1 %default
      %v = OpCompositeConstruct %v4f %r %f0 %f0 %f1
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, lanesWithX([](int l) { return float(l % 4); }), {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const float expected[4] = {10, 21, 1, -1};
  for (int l = 0; l < 16; ++l) EXPECT_FLOAT_EQ(r.out[l][0], expected[l % 4]) << l;
}

TEST(ControlFlow, KillRemovesLanesAndTheRestFinish) {
  auto m = buildFragment("", R"(
      %x = OpCompositeExtract %f32 %a 0
      %c = OpFOrdGreaterThan %bool %x %f1
      OpSelectionMerge %merge None
      OpBranchConditional %c %kill %merge
   %kill = OpLabel
      OpKill
  %merge = OpLabel
      OpStore %out0 %a
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, lanesWithX([](int l) { return float(l % 3); }), {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (int l = 0; l < 16; ++l) {
    EXPECT_EQ((r.discarded >> l) & 1u, l % 3 == 2 ? 1u : 0u) << l;
    if (l % 3 != 2) {
      EXPECT_FLOAT_EQ(r.out[l][0], float(l % 3));
    }
  }
}

TEST(ControlFlow, PhisOnOneEdgeReadTheirInputsSimultaneously) {
  // Swap x and y three times per loop trip count: phis a' = b, b' = a on the back edge.
  auto m = buildFragment("%i3c = OpConstant %i32 3\n", R"(
      %x = OpCompositeExtract %f32 %a 0
      %y = OpCompositeExtract %f32 %a 1
      OpBranch %header
 %header = OpLabel
      %p = OpPhi %f32 %x %entry %q %cont
      %q = OpPhi %f32 %y %entry %p %cont
      %i = OpPhi %i32 %i0 %entry %inext %cont
      OpLoopMerge %exit %cont None
      OpBranch %body
   %body = OpLabel
      %more = OpSLessThan %bool %i %i3c
      OpBranchConditional %more %cont %exit
   %cont = OpLabel
      %inext = OpIAdd %i32 %i %i1
      OpBranch %header
   %exit = OpLabel
      %v = OpCompositeConstruct %v4f %p %q %f0 %f1
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, {{1, 2, 0, 0}}, {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  EXPECT_FLOAT_EQ(r.out[0][0], 2.0f);  // three swaps
  EXPECT_FLOAT_EQ(r.out[0][1], 1.0f);
}

TEST(ControlFlow, RunawayLoopStopsWithBudgetError) {
  auto m = buildFragment("", R"(
      OpBranch %header
 %header = OpLabel
      OpLoopMerge %exit %cont None
      OpBranch %cont
   %cont = OpLabel
      OpBranch %header
   %exit = OpLabel
      OpStore %out0 %a
      OpReturn)");
  ASSERT_TRUE(m);
  interp::Batch batch(m);
  batch.setInstructionBudget(10000);
  interp::RunResult r = batch.run(interp::kAllLanes);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("budget"), std::string::npos) << r.error;
}

TEST(ControlFlow, FunctionCallWithPointerParameterAndEarlyReturn) {
  // float f(inout float v) { if (v > 1) { v = v * 2; return 1; } v = -v; return 0; }
  auto m = buildFragment(R"(
     %fnty = OpTypeFunction %f32 %pfnf
        %f = OpFunction %f32 None %fnty
        %v = OpFunctionParameter %pfnf
       %fe = OpLabel
       %lv = OpLoad %f32 %v
       %gt = OpFOrdGreaterThan %bool %lv %f1
             OpSelectionMerge %fm None
             OpBranchConditional %gt %big %fm
      %big = OpLabel
       %dv = OpFMul %f32 %lv %f2
             OpStore %v %dv
             OpReturnValue %f1
       %fm = OpLabel
       %nv = OpFNegate %f32 %lv
             OpStore %v %nv
             OpReturnValue %f0
             OpFunctionEnd)", R"(
      %var = OpVariable %pfnf Function
      %x = OpCompositeExtract %f32 %a 0
      OpStore %var %x
      %ret = OpFunctionCall %f32 %f %var
      %after = OpLoad %f32 %var
      %v4 = OpCompositeConstruct %v4f %ret %after %f0 %f1
      OpStore %out0 %v4
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, lanesWithX([](int l) { return float(l) * 0.5f; }), {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (int l = 0; l < 16; ++l) {
    float x = l * 0.5f;
    EXPECT_FLOAT_EQ(r.out[l][0], x > 1 ? 1.0f : 0.0f) << l;
    EXPECT_FLOAT_EQ(r.out[l][1], x > 1 ? 2 * x : -x) << l;
  }
}

TEST(ControlFlow, TwoPointerParametersToOneVariableAlias) {
  // float g(inout float a, inout float b) { b = 2.0; return a; } called as g(v, v): a reads
  // what b wrote, so neither may be a copy of its own (decode_parameters.cpp).
  auto m = buildFragment(R"(
    %fnty2 = OpTypeFunction %f32 %pfnf %pfnf
        %g = OpFunction %f32 None %fnty2
       %pa = OpFunctionParameter %pfnf
       %pb = OpFunctionParameter %pfnf
       %ge = OpLabel
             OpStore %pb %f2
       %ra = OpLoad %f32 %pa
             OpReturnValue %ra
             OpFunctionEnd)", R"(
      %var = OpVariable %pfnf Function
      %x = OpCompositeExtract %f32 %a 0
      OpStore %var %x
      %ret = OpFunctionCall %f32 %g %var %var
      %v4 = OpCompositeConstruct %v4f %ret %x %f0 %f1
      OpStore %out0 %v4
      OpReturn)");
  ASSERT_TRUE(m);
  LaneRun r = runLanes(m, lanesWithX([](int l) { return float(l); }), {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (int l = 0; l < 16; ++l) EXPECT_FLOAT_EQ(r.out[l][0], 2.0f) << l;
}

TEST(ControlFlow, DerivativesComeFromQuadLanes) {
  // Lane value v = 3*x + 5*y for a quad at (x, y) in {0,1}^2: dFdx = 3, dFdy = 5 everywhere.
  auto m = buildFragment("", R"(
      %x = OpCompositeExtract %f32 %a 0
      %dx = OpDPdx %f32 %x
      %dy = OpDPdy %f32 %x
      %dxf = OpDPdxFine %f32 %x
      %fw = OpFwidth %f32 %x
      %v = OpCompositeConstruct %v4f %dx %dy %dxf %fw
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  std::vector<Vec4> in;
  for (int l = 0; l < 16; ++l) {
    int x = l & 1, y = (l >> 1) & 1;
    in.push_back({3.0f * x + 5.0f * y + (l / 4) * 100.0f + (l % 4 == 3 ? 1.0f : 0.0f), 0, 0, 0});
  }
  LaneRun r = runLanes(m, in, {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (int l = 0; l < 16; ++l) {
    EXPECT_FLOAT_EQ(r.out[l][0], 3.0f) << l;  // coarse: first row
    EXPECT_FLOAT_EQ(r.out[l][1], 5.0f) << l;  // coarse: first column
    EXPECT_FLOAT_EQ(r.out[l][2], (l % 4) >= 2 ? 4.0f : 3.0f) << l;  // fine: own row (lane 3 is +1)
    EXPECT_FLOAT_EQ(r.out[l][3], 8.0f) << l;
  }
}

}  // namespace
}  // namespace pipette::test
