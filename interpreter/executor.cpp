// Lockstep execution of structured control flow. Every lane of a function call waits at a
// block index (structured order, decode_functions.cpp); the lowest index any running lane
// waits at runs next for exactly the lanes waiting there. Lanes that took different sides of
// a branch therefore meet at the merge block, lanes leaving a loop wait at its merge until
// the last lane leaves, and phis are copies made on the edge each lane takes.
#include "interpreter/executor.hpp"

#include <algorithm>
#include <spirv/unified1/spirv.hpp>

#include "interpreter/debug/hook.hpp"

namespace pipette::interp {

namespace {

constexpr uint32_t kExit = ~0u;

// Moves `lanes` along one edge (target, first phi copy, copy count) and makes its phi copies.
void takeEdge(ExecState& s, const uint32_t* edge, LaneMask lanes, uint32_t* waitingAt) {
  if (!lanes) return;
  const Module& m = *s.module;
  for (uint32_t i = 0; i < edge[2]; ++i) {
    const PhiCopy& c = m.phiCopies[edge[1] + i];
    copyMasked(s, c.dst, c.src, c.words, lanes);
  }
  for (uint32_t l = 0; l < kLanes; ++l)
    if (laneIn(lanes, l)) waitingAt[l] = edge[0];
}

void leaveFunction(ExecState& s, LaneMask lanes, uint32_t* waitingAt) {
  for (uint32_t l = 0; l < kLanes; ++l)
    if (laneIn(lanes, l)) waitingAt[l] = kExit;
  s.running &= ~lanes;
}

void runTerminator(ExecState& s, const Instruction& t, const Function& f, uint32_t* waitingAt) {
  const Module& m = *s.module;
  const LaneMask lanes = s.active;
  const uint32_t* edges = m.extra.data() + t.extra;
  switch (t.opcode) {
    case spv::OpBranch:
      takeEdge(s, edges, lanes, waitingAt);
      break;
    case spv::OpBranchConditional: {
      const uint32_t* cond = s.creg<uint32_t>(t.a);
      LaneMask taken = 0;
      for (uint32_t l = 0; l < kLanes; ++l)
        if (cond[l]) taken |= 1u << l;
      taken &= lanes;
      takeEdge(s, edges, taken, waitingAt);
      takeEdge(s, edges + 3, lanes & ~taken, waitingAt);
      break;
    }
    case spv::OpSwitch: {
      const uint32_t* selector = s.creg<uint32_t>(t.a);
      LaneMask remaining = lanes;
      for (uint32_t c = 0; c < t.n && remaining; ++c) {
        const uint32_t* e = edges + 3 + c * 4;  // literal, target, first copy, count
        LaneMask hit = 0;
        for (uint32_t l = 0; l < kLanes; ++l)
          if (selector[l] == e[0]) hit |= 1u << l;
        hit &= remaining;
        takeEdge(s, e + 1, hit, waitingAt);
        remaining &= ~hit;
      }
      takeEdge(s, edges, remaining, waitingAt);  // default
      break;
    }
    case spv::OpReturnValue:
      copyMasked(s, f.returnReg, t.a, t.n, lanes);
      leaveFunction(s, lanes, waitingAt);
      break;
    case spv::OpKill:
    case spv::OpTerminateInvocation:
      s.alive &= ~lanes;
      leaveFunction(s, lanes, waitingAt);
      break;
    default:  // OpReturn, OpUnreachable
      leaveFunction(s, lanes, waitingAt);
      break;
  }
}

void runBody(ExecState& s, const Instruction* in, const Instruction* end) {
  if (!s.hook) {
    for (; in != end; ++in) in->handler(s, *in);
    return;
  }
  for (; in != end && !s.failed; ++in) {
    s.hook->beforeInstruction(s, *in, s.callDepth);
    in->handler(s, *in);
    s.hook->afterInstruction(s, *in, s.callDepth);
  }
}

}  // namespace

void executeFunction(ExecState& s, uint32_t functionIndex, LaneMask lanes) {
  const Module& m = *s.module;
  const Function& f = m.functions[functionIndex];
  const LaneMask callerRunning = s.running, callerActive = s.active;
  uint32_t waitingAt[kLanes];
  for (uint32_t l = 0; l < kLanes; ++l) waitingAt[l] = laneIn(lanes, l) ? 0 : kExit;
  s.running = lanes;
  ++s.callDepth;
  while (s.running && !s.failed) {
    uint32_t next = kExit;
    for (uint32_t l = 0; l < kLanes; ++l)
      if (laneIn(s.running, l)) next = std::min(next, waitingAt[l]);
    LaneMask mask = 0;
    for (uint32_t l = 0; l < kLanes; ++l)
      if (waitingAt[l] == next) mask |= 1u << l;
    mask &= s.running;
    if (next >= f.blockCount || !mask) {
      s.fail("internal error: a branch left the function's blocks", 0);
      break;
    }
    const Block& block = m.blocks[f.firstBlock + next];
    const Instruction* first = m.instructions.data() + block.firstInstruction;
    const Instruction* terminator = first + block.instructionCount - 1;
    s.executed += block.instructionCount;
    if (s.executed > s.budget) {
      s.fail("the shader ran past its budget of " + std::to_string(s.budget) +
                 " instructions per invocation (an endless loop?)",
             terminator->sourceLine);
      break;
    }
    s.setActive(mask);
    runBody(s, first, terminator);
    if (s.failed) break;
    runTerminator(s, *terminator, f, waitingAt);
  }
  --s.callDepth;
  s.running = callerRunning & s.alive;
  s.setActive(callerActive & s.alive);
}

}  // namespace pipette::interp
