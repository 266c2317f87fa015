// The debugger's hook on the engine (design decision 5): with a hook set, every executed
// instruction (terminators too) is reported before and after it runs, with the lanes it runs
// for and its result in the register file; block entries, edges, kills, calls and returns are
// reported with the call depth (0 = entry point); the outputs are the same with and without.
#include <gtest/gtest.h>

#include <spirv/unified1/spirv.hpp>

#include "interpreter/debug/hook.hpp"
#include "interpreter/exec_state.hpp"
#include "tests/interpreter/helpers/spirv_fixture.hpp"

namespace pipette::test {
namespace {

// Writes every event as one line of text ("call f0 d0 m7", "op OpFMul d0 m1f", ...), and keeps
// lane 0..31 of the first component of each instruction's result.
class EventLog : public interp::DebugHook {
 public:
  std::vector<std::string> events;
  struct Result {
    uint32_t resultId;
    interp::LaneMask active;
    std::array<uint32_t, interp::kLanes> firstComponent;
  };
  std::vector<Result> results;
  uint32_t before = 0, after = 0;

  static std::string mask(interp::LaneMask m) {
    char text[16];
    std::snprintf(text, sizeof text, "%x", m);
    return text;
  }
  void beforeInstruction(const interp::ExecState& s, const interp::Instruction& in, uint32_t depth) override {
    ++before;
    events.push_back(std::string("op ") + opName(in.opcode) + " d" + std::to_string(depth) + " m" + mask(s.active));
  }
  void afterInstruction(const interp::ExecState& s, const interp::Instruction& in, uint32_t) override {
    ++after;
    Result r{in.resultId, s.active, {}};
    if (in.resultId && s.module->regOf[in.resultId] != ~0u)
      for (uint32_t l = 0; l < interp::kLanes; ++l) r.firstComponent[l] = s.regs[s.module->regOf[in.resultId] + l];
    results.push_back(r);
  }
  void onCall(const interp::ExecState&, uint32_t f, interp::LaneMask lanes, uint32_t depth) override {
    events.push_back("call f" + std::to_string(f) + " d" + std::to_string(depth) + " m" + mask(lanes));
  }
  void onReturn(const interp::ExecState&, uint32_t f, uint32_t depth) override {
    events.push_back("return f" + std::to_string(f) + " d" + std::to_string(depth));
  }
  void onBlockEnter(const interp::ExecState&, uint32_t, uint32_t block, interp::LaneMask lanes, uint32_t) override {
    events.push_back("block " + std::to_string(block) + " m" + mask(lanes));
  }
  void onEdge(const interp::ExecState&, uint32_t, uint32_t from, uint32_t to, interp::LaneMask lanes) override {
    events.push_back("edge " + std::to_string(from) + "->" + std::to_string(to) + " m" + mask(lanes));
  }
  void onKill(const interp::ExecState&, uint32_t, interp::LaneMask lanes) override {
    events.push_back("kill m" + mask(lanes));
  }

 private:
  static std::string opName(uint32_t opcode) {
    switch (opcode) {
      case spv::OpFOrdLessThan: return "OpFOrdLessThan";
      case spv::OpBranchConditional: return "OpBranchConditional";
      case spv::OpBranch: return "OpBranch";
      case spv::OpKill: return "OpKill";
      case spv::OpReturn: return "OpReturn";
      case spv::OpReturnValue: return "OpReturnValue";
      case spv::OpStore: return "OpStore";
      case spv::OpFMul: return "OpFMul";
      case spv::OpFunctionCall: return "OpFunctionCall";
      case spv::OpCompositeConstruct: return "OpCompositeConstruct";
      default: return "op" + std::to_string(opcode);
    }
  }
};

// Runs `m` for `lanes` with in0.x = lane index and the log attached.
void runLogged(const std::shared_ptr<const interp::Module>& m, interp::Batch& batch, EventLog& log,
               interp::LaneMask lanes = interp::kAllLanes) {
  batch.setDebugHook(&log);
  const interp::InterfaceVariable* in0 = m->findInput("in0");
  for (uint32_t l = 0; l < interp::kLanes; ++l) setFloatAt(batch, in0->memoryOffset, l, float(l));
  ASSERT_TRUE(batch.run(lanes).ok);
}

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
  EventLog hook;
  runLogged(m, batch, hook);
  EXPECT_EQ(hook.before, hook.after);
  // The multiply ran only for lanes 0..4, and computed 2x there.
  bool sawMultiply = false;
  for (const EventLog::Result& r : hook.results) {
    if (r.active != 0x1Fu || !r.resultId) continue;
    sawMultiply = true;
    for (uint32_t l = 0; l < 5; ++l) {
      float f;
      std::memcpy(&f, &r.firstComponent[l], 4);
      EXPECT_EQ(f, 2.0f * l);
    }
  }
  EXPECT_TRUE(sawMultiply);
  // The outputs with a hook equal those without.
  const uint32_t out = m->findOutput("out0")->memoryOffset;
  for (uint32_t l = 0; l < interp::kLanes; ++l) EXPECT_EQ(floatAt(batch, out, l), plain.out[l][0]) << l;
}

// The probe from the debugger's issue: `if (x < 5) discard; color = vec4(x, x, 0, 1);` showed
// two instructions. Now the hook hears the entry at depth 0, the branch and both its edges,
// the kill, the store (forwarded into the output's words, so the construct is the store) and
// the return, in that order.
TEST(DebugHook, SeesBranchesKillsStoresAndTheReturn) {
  std::string error;
  auto m = assembleModule(fragmentModule("%f5 = OpConstant %f32 5\n", R"(
      %x = OpCompositeExtract %f32 %a 0
      %c = OpFOrdLessThan %bool %x %f5
      OpSelectionMerge %merge None
      OpBranchConditional %c %kill %merge
   %kill = OpLabel
      OpKill
  %merge = OpLabel
      %v = OpCompositeConstruct %v4f %x %x %f0 %f1
      OpStore %out0 %v
      OpReturn)"), &error);
  ASSERT_TRUE(m) << error;
  interp::Batch batch(m);
  EventLog hook;
  runLogged(m, batch, hook);
  const std::vector<std::string> expected = {
      "call f0 d0 mffffffff", "block 0 mffffffff",
      "op OpFOrdLessThan d0 mffffffff", "op OpBranchConditional d0 mffffffff",
      "edge 0->1 m1f", "edge 0->2 mffffffe0",
      "block 1 m1f", "op OpKill d0 m1f", "kill m1f",
      "block 2 mffffffe0", "op OpCompositeConstruct d0 mffffffe0", "op OpReturn d0 mffffffe0",
      "return f0 d0"};
  EXPECT_EQ(hook.events, expected);
  EXPECT_EQ(batch.discardedLanes(), 0x1Fu);
}

// A call is reported at depth 1 with the caller's active lanes, and its return before the
// caller's next instruction.
TEST(DebugHook, CallsAreOneDeeperThanTheEntryPoint) {
  std::string error;
  auto m = assembleModule(fragmentModule(R"(
    %fnf = OpTypeFunction %f32 %f32
    %twice = OpFunction %f32 None %fnf
    %p = OpFunctionParameter %f32
    %tb = OpLabel
    %r = OpFMul %f32 %p %f2
    OpReturnValue %r
    OpFunctionEnd
  )", R"(
      %x = OpCompositeExtract %f32 %a 0
      %y = OpFunctionCall %f32 %twice %x
      %v = OpCompositeConstruct %v4f %y %x %f0 %f1
      OpStore %out0 %v
      OpReturn)"), &error);
  ASSERT_TRUE(m) << error;
  interp::Batch batch(m);
  EventLog hook;
  runLogged(m, batch, hook, 0xFu);
  std::vector<std::string> calls;
  for (const std::string& e : hook.events)
    if (e.rfind("call", 0) == 0 || e.rfind("return", 0) == 0 || e.find("OpFMul") != std::string::npos ||
        e.find("OpReturnValue") != std::string::npos || e.find("OpFunctionCall") != std::string::npos)
      calls.push_back(e);
  const uint32_t twice = m->entryFunction == 0 ? 1 : 0;
  const std::string f = "f" + std::to_string(twice), main = "f" + std::to_string(m->entryFunction);
  const std::vector<std::string> expected = {
      "call " + main + " d0 mf", "op OpFunctionCall d0 mf", "call " + f + " d1 mf", "op OpFMul d1 mf",
      "op OpReturnValue d1 mf", "return " + f + " d1", "return " + main + " d0"};
  EXPECT_EQ(calls, expected);
}

}  // namespace
}  // namespace pipette::test
