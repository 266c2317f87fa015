// The debugger's hook on the engine (design decision 5): with a hook set, every executed
// instruction is reported before and after it runs, with the lanes it runs for and its
// result in the register file; the image-side values are the same with and without a hook.
#include <gtest/gtest.h>

#include <map>

#include "interpreter/debug/hook.hpp"
#include "interpreter/exec_state.hpp"
#include "tests/interpreter/helpers/spirv_fixture.hpp"

namespace pipette::test {
namespace {

// Records, per SPIR-V result id, the active mask and lane 0..15 words of its first
// component after each execution.
class RecordingHook : public interp::DebugHook {
 public:
  struct Step {
    uint32_t resultId;
    interp::LaneMask active;
    std::array<uint32_t, interp::kLanes> firstComponent;
  };
  std::vector<Step> steps;
  uint32_t before = 0;

  void beforeInstruction(const interp::ExecState&, const interp::Instruction&, uint32_t) override { ++before; }
  void afterInstruction(const interp::ExecState& s, const interp::Instruction& in, uint32_t) override {
    Step step{in.resultId, s.active, {}};
    if (in.resultId && s.module->regOf[in.resultId] != ~0u)
      for (uint32_t l = 0; l < interp::kLanes; ++l) step.firstComponent[l] = s.regs[s.module->regOf[in.resultId] + l];
    steps.push_back(step);
  }
};

TEST(DebugHook, SeesEveryInstructionWithItsLanesAndValues) {
  std::string error;
  auto m = assembleModule(fragmentModule("%f5 = OpConstant %f32 5\n", R"(
      %x = OpCompositeExtract %f32 %a 0
      %c = OpFOrdLessThan %bool %x %f5
      OpSelectionMerge %merge None
      OpBranchConditional %c %then %merge
   %then = OpLabel
      %t = OpFMul %f32 %x %f2
      OpBranch %merge
  %merge = OpLabel
      %p = OpPhi %f32 %t %then %x %entry
      %v = OpCompositeConstruct %v4f %p %x %f0 %f1
      OpStore %out0 %v
      OpReturn)"), &error);
  ASSERT_TRUE(m) << error;
  std::vector<Vec4> in;
  for (uint32_t l = 0; l < interp::kLanes; ++l) in.push_back({float(l), 0, 0, 0});
  LaneRun plain = runLanes(m, in, {});

  interp::Batch batch(m);
  RecordingHook hook;
  batch.setDebugHook(&hook);
  const interp::InterfaceVariable* in0 = m->findInput("in0");
  for (uint32_t l = 0; l < interp::kLanes; ++l) setFloatAt(batch, in0->memoryOffset, l, float(l));
  ASSERT_TRUE(batch.run(interp::kAllLanes).ok);
  EXPECT_EQ(hook.before, hook.steps.size());
  // The multiply ran only for lanes 0..4, and computed 2x there.
  bool sawMultiply = false;
  for (const RecordingHook::Step& s : hook.steps) {
    if (s.active != 0x1Fu) continue;
    sawMultiply = true;
    for (uint32_t l = 0; l < 5; ++l) {
      float f;
      std::memcpy(&f, &s.firstComponent[l], 4);
      EXPECT_EQ(f, 2.0f * l);
    }
  }
  EXPECT_TRUE(sawMultiply);
  // The outputs with a hook equal those without.
  const uint32_t out = m->findOutput("out0")->memoryOffset;
  for (uint32_t l = 0; l < interp::kLanes; ++l) EXPECT_EQ(floatAt(batch, out, l), plain.out[l][0]) << l;
}

}  // namespace
}  // namespace pipette::test
