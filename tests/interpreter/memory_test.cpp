// Variables, access chains with dynamic indices (clamped, never faulting), stores under
// divergence, and uniform blocks unpacked from bytes laid out by Offset decorations.
#include <gtest/gtest.h>

#include <cstring>

#include <spirv/unified1/spirv.hpp>

#include "tests/interpreter/helpers/spirv_fixture.hpp"

namespace pipette::test {
namespace {

TEST(Memory, DynamicArrayIndexIsPerLaneAndClamped) {
  auto m = buildFragment(R"(
      %u4 = OpConstant %u32 4
      %arr = OpTypeArray %f32 %u4
      %parr = OpTypePointer Function %arr
      %f3 = OpConstant %f32 3
      %f7 = OpConstant %f32 7
      %init = OpConstantComposite %arr %f1 %f2 %f3 %f7)", R"(
      %var = OpVariable %parr Function
      OpStore %var %init
      %x = OpCompositeExtract %f32 %a 0
      %idx = OpConvertFToS %i32 %x
      %p = OpAccessChain %pfnf %var %idx
      %val = OpLoad %f32 %p
      %sq = OpFMul %f32 %val %val
      OpStore %p %sq
      %p0 = OpAccessChain %pfnf %var %i0
      %first = OpLoad %f32 %p0
      %p3 = OpAccessChain %pfnf %var %i3
      %last = OpLoad %f32 %p3
      %v = OpCompositeConstruct %v4f %val %first %last %f0
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  std::vector<Vec4> in;
  for (int l = 0; l < 16; ++l) in.push_back({float(l - 2), 0, 0, 0});  // -2 .. 13
  LaneRun r = runLanes(m, in, {});
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const float values[4] = {1, 2, 3, 7};
  for (int l = 0; l < 16; ++l) {
    int clamped = std::clamp(l - 2, 0, 3);
    EXPECT_FLOAT_EQ(r.out[l][0], values[clamped]) << l;
    EXPECT_FLOAT_EQ(r.out[l][1], clamped == 0 ? 1.0f : 1.0f) << l;
    EXPECT_FLOAT_EQ(r.out[l][2], clamped == 3 ? 49.0f : 7.0f) << l;
  }
}

TEST(Memory, StoresUnderDivergenceOnlyTouchActiveLanes) {
  auto m = buildFragment("", R"(
      %var = OpVariable %pfn4f Function
      OpStore %var %b
      %x = OpCompositeExtract %f32 %a 0
      %c = OpFOrdLessThan %bool %x %f1
      OpSelectionMerge %merge None
      OpBranchConditional %c %then %merge
   %then = OpLabel
      OpStore %var %a
      OpBranch %merge
  %merge = OpLabel
      %v = OpLoad %v4f %var
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  std::vector<Vec4> a, b;
  for (int l = 0; l < 16; ++l) {
    a.push_back({float(l % 2), 10, 10, 10});
    b.push_back({-1, -2, -3, float(l)});
  }
  LaneRun r = runLanes(m, a, b);
  ASSERT_TRUE(r.result.ok);
  for (int l = 0; l < 16; ++l) EXPECT_FLOAT_EQ(r.out[l][3], l % 2 == 0 ? 10.0f : float(l)) << l;
}

// How many decoded instructions are stores (forwarded stores are not decoded at all).
size_t storeCount(const interp::Module& m) {
  size_t n = 0;
  for (const interp::Instruction& in : m.instructions) n += in.opcode == spv::OpStore;
  return n;
}

TEST(Memory, ForwardedStoreUnderDivergenceOnlyTouchesActiveLanes) {
  // The composite is built straight into out0 (its only use is the store), inside a branch
  // half the lanes take: the other half keep what the first store wrote.
  auto m = buildFragment("", R"(
      OpStore %out0 %b
      %x = OpCompositeExtract %f32 %a 0
      %c = OpFOrdLessThan %bool %x %f1
      OpSelectionMerge %merge None
      OpBranchConditional %c %then %merge
   %then = OpLabel
      %y = OpCompositeExtract %f32 %a 1
      %v = OpCompositeConstruct %v4f %y %x %f0 %f1
      OpStore %out0 %v
      OpBranch %merge
  %merge = OpLabel
      OpReturn)");
  ASSERT_TRUE(m);
  EXPECT_EQ(storeCount(*m), 1u);  // the store of %b; the one of %v was forwarded
  std::vector<Vec4> a, b;
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    a.push_back({float(l % 2), float(l), 10, 10});
    b.push_back({-1, -2, -3, float(100 + l)});
  }
  LaneRun r = runLanes(m, a, b);
  ASSERT_TRUE(r.result.ok);
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    const bool took = l % 2 == 0;
    EXPECT_FLOAT_EQ(r.out[l][0], took ? float(l) : -1.0f) << l;
    EXPECT_FLOAT_EQ(r.out[l][1], took ? 0.0f : -2.0f) << l;
    EXPECT_FLOAT_EQ(r.out[l][3], took ? 1.0f : float(100 + l)) << l;
  }
}

TEST(Memory, StoreInACalleeCalledBySomeLanesLeavesTheOthersAlone) {
  // The callee builds a vec4 only to store it to out0. Called for half the lanes, it must not
  // write the other half's out0 (which a composite built in place for every lane would).
  auto m = buildFragment(R"(
      %paint = OpFunction %void None %fnv
      %pe = OpLabel
      %pv = OpCompositeConstruct %v4f %f1 %f1 %f1 %f1
      OpStore %out0 %pv
      OpReturn
      OpFunctionEnd)", R"(
      OpStore %out0 %b
      %x = OpCompositeExtract %f32 %a 0
      %c = OpFOrdLessThan %bool %x %f1
      OpSelectionMerge %merge None
      OpBranchConditional %c %then %merge
   %then = OpLabel
      %r = OpFunctionCall %void %paint
      OpBranch %merge
  %merge = OpLabel
      OpReturn)");
  ASSERT_TRUE(m);
  std::vector<Vec4> a, b;
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    a.push_back({float(l % 2), 0, 0, 0});
    b.push_back({-1, -2, -3, float(l)});
  }
  LaneRun r = runLanes(m, a, b);
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    EXPECT_FLOAT_EQ(r.out[l][0], l % 2 == 0 ? 1.0f : -1.0f) << l;
    EXPECT_FLOAT_EQ(r.out[l][3], l % 2 == 0 ? 1.0f : float(l)) << l;
  }
}

// Loads read a variable in place only while nothing writes it (decode_loads_in_place.cpp):
// each of these reads an old value after the variable was overwritten, directly, through a
// view of the loaded vector, and through a callee's pointer parameter.
TEST(Memory, AValueLoadedBeforeAStoreKeepsTheOldValue) {
  auto m = buildFragment(R"(
      %fnp = OpTypeFunction %void %pfn4f
      %zeros = OpConstantComposite %v4f %f0 %f0 %f0 %f0
      %clobber = OpFunction %void None %fnp
      %target = OpFunctionParameter %pfn4f
      %ce = OpLabel
      OpStore %target %zeros
      OpReturn
      OpFunctionEnd)", R"(
      %var = OpVariable %pfnf Function
      %vec = OpVariable %pfn4f Function
      %x = OpCompositeExtract %f32 %a 0
      OpStore %var %x
      %old = OpLoad %f32 %var
      OpStore %var %f2
      %new = OpLoad %f32 %var
      OpStore %vec %a
      %whole = OpLoad %v4f %vec
      %oldY = OpCompositeExtract %f32 %whole 1
      OpStore %vec %b
      %before = OpLoad %v4f %vec
      %beforeZ = OpCompositeExtract %f32 %before 2
      %none = OpFunctionCall %void %clobber %vec
      %sum = OpFAdd %f32 %oldY %beforeZ
      %v = OpCompositeConstruct %v4f %old %new %sum %f0
      OpStore %out0 %v
      OpReturn)");
  ASSERT_TRUE(m);
  std::vector<Vec4> a, b;
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    a.push_back({float(l), float(2 * l), 0, 0});
    b.push_back({0, 0, 100.0f + float(l), 0});
  }
  LaneRun r = runLanes(m, a, b);
  ASSERT_TRUE(r.result.ok) << r.result.error;
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    EXPECT_FLOAT_EQ(r.out[l][0], float(l)) << l;
    EXPECT_FLOAT_EQ(r.out[l][1], 2.0f) << l;
    EXPECT_FLOAT_EQ(r.out[l][2], float(2 * l) + 100.0f + float(l)) << l;
  }
}

TEST(Memory, StoreOfAValueUsedTwiceIsKept) {
  // %v is stored and used again: it needs its own register, so the store stays a copy.
  auto m = buildFragment("%poutf = OpTypePointer Output %f32", R"(
      %x = OpCompositeExtract %f32 %a 0
      %v = OpCompositeConstruct %v4f %x %x %f0 %f1
      OpStore %out0 %v
      %w = OpFAdd %v4f %v %v
      %z = OpCompositeExtract %f32 %w 0
      %p = OpAccessChain %poutf %out0 %i2
      OpStore %p %z
      OpReturn)");
  ASSERT_TRUE(m);
  EXPECT_EQ(storeCount(*m), 2u);
  LaneRun r = runLanes(m, {{3, 0, 0, 0}}, {});
  ASSERT_TRUE(r.result.ok);
  EXPECT_FLOAT_EQ(r.out[0][0], 3.0f);
  EXPECT_FLOAT_EQ(r.out[0][2], 6.0f);
  EXPECT_FLOAT_EQ(r.out[0][3], 1.0f);
}

// Whether the module resets the words at `reg` before every run.
bool resetBeforeRun(const interp::Module& m, uint32_t reg) {
  for (const interp::Module::Init& init : m.perRunInit)
    if (init.reg == reg) return true;
  return false;
}

TEST(Memory, OutputStoredFirstIsNotResetButOneReadFirstIs) {
  // out0 is stored whole before anything reads it: resetting it first would be wasted.
  auto stored = buildFragment("", R"(
      OpStore %out0 %a
      OpReturn)");
  ASSERT_TRUE(stored);
  EXPECT_FALSE(resetBeforeRun(*stored, stored->findOutput("out0")->memoryOffset));

  // out0 += in0 reads it first: it must start every run at zero, or runs would accumulate.
  auto accumulated = buildFragment("", R"(
      %old = OpLoad %v4f %out0
      %sum = OpFAdd %v4f %old %a
      OpStore %out0 %sum
      OpReturn)");
  ASSERT_TRUE(accumulated);
  EXPECT_TRUE(resetBeforeRun(*accumulated, accumulated->findOutput("out0")->memoryOffset));
  interp::Batch batch(accumulated);
  const interp::InterfaceVariable* in0 = accumulated->findInput("in0");
  for (uint32_t c = 0; c < 4; ++c)
    for (uint32_t l = 0; l < interp::kLanes; ++l) setFloatAt(batch, in0->memoryOffset, c * interp::kLanes + l, 1.0f);
  for (int run = 0; run < 2; ++run) {
    ASSERT_TRUE(batch.run(interp::kAllLanes).ok);
    EXPECT_EQ(floatAt(batch, accumulated->findOutput("out0")->memoryOffset, 0), 1.0f) << run;
  }
}

TEST(Memory, UniformBlockUnpackedFromOffsets) {
  // uniform Block { vec3 v; float s; mat2x3-like: float arr[2] with stride 16; }
  std::string decorated = fragmentModule(R"(
      %u2c = OpConstant %u32 2
      %farr = OpTypeArray %f32 %u2c
      %blk = OpTypeStruct %v3f %f32 %farr
      %pblk = OpTypePointer Uniform %blk
      %ub = OpVariable %pblk Uniform
      %pu3 = OpTypePointer Uniform %v3f
      %puf = OpTypePointer Uniform %f32)", R"(
      %pv = OpAccessChain %pu3 %ub %i0
      %v3 = OpLoad %v3f %pv
      %ps = OpAccessChain %puf %ub %i1
      %s = OpLoad %f32 %ps
      %x = OpCompositeExtract %f32 %a 0
      %ix = OpConvertFToS %i32 %x
      %pe = OpAccessChain %puf %ub %i2 %ix
      %e = OpLoad %f32 %pe
      %vx = OpCompositeExtract %f32 %v3 0
      %vz = OpCompositeExtract %f32 %v3 2
      %v = OpCompositeConstruct %v4f %vx %vz %s %e
      OpStore %out0 %v
      OpReturn)");
  const std::string decorations = R"(
               OpDecorate %farr ArrayStride 16
               OpMemberDecorate %blk 0 Offset 0
               OpMemberDecorate %blk 1 Offset 12
               OpMemberDecorate %blk 2 Offset 16
               OpDecorate %blk Block
               OpDecorate %ub DescriptorSet 0
               OpDecorate %ub Binding 3
)";
  decorated.insert(decorated.find("       %void"), decorations);
  std::string error;
  auto mod = assembleModule(decorated, &error);
  ASSERT_TRUE(mod) << error;
  ASSERT_EQ(mod->buffers.size(), 1u);
  EXPECT_EQ(mod->buffers[0].binding, 3u);
  EXPECT_EQ(mod->buffers[0].byteSize, 16u + 16u + 4u);
  float bytes[12] = {1.5f, 0, 2.5f, 3.5f, 10, 0, 0, 0, 20, 0, 0, 0};
  interp::Batch batch(mod);
  batch.bindBuffer(0, 3, std::as_bytes(std::span<const float>(bytes)));
  const interp::InterfaceVariable* in0 = mod->findInput("in0");
  for (uint32_t l = 0; l < interp::kLanes; ++l) setFloatAt(batch, in0->memoryOffset, l, float(l % 2));
  ASSERT_TRUE(batch.run(interp::kAllLanes).ok);
  const uint32_t out = mod->findOutput("out0")->memoryOffset;
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    EXPECT_FLOAT_EQ(floatAt(batch, out, 0 * interp::kLanes + l), 1.5f);
    EXPECT_FLOAT_EQ(floatAt(batch, out, 1 * interp::kLanes + l), 2.5f);
    EXPECT_FLOAT_EQ(floatAt(batch, out, 2 * interp::kLanes + l), 3.5f);
    EXPECT_FLOAT_EQ(floatAt(batch, out, 3 * interp::kLanes + l), l % 2 ? 20.0f : 10.0f);
  }
}

}  // namespace
}  // namespace pipette::test
