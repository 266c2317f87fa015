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

// Lanes waiting at each block of the running function are s.waiting[firstBlock + b]: GLSL
// has no recursion, so each function has at most one activation and its own slots.
struct Activation {
  const Function& f;
  LaneMask* waiting;
  uint32_t lowestTarget = ~0u;  // lowest block any edge of the current block went to
};

// The index of the activation's function (for the debug hook: render mode never needs it).
uint32_t functionOf(const ExecState& s, const Activation& a) {
  return static_cast<uint32_t>(&a.f - s.module->functions.data());
}

// Moves `lanes` along one edge (target, first phi copy, copy count) and makes its phi copies.
// kHooked: the run has a debug hook, which hears of the edge; render mode instantiates the
// version without, so its terminators are unchanged.
template <bool kHooked>
void takeEdge(ExecState& s, Activation& a, const uint32_t* edge, LaneMask lanes, uint32_t from) {
  if (!lanes) return;
  const Module& m = *s.module;
  for (uint32_t i = 0; i < edge[2]; ++i) {
    const PhiCopy& c = m.phiCopies[edge[1] + i];
    // Lanes outside this call never read its registers again: copy them all when every lane
    // still running takes this edge.
    copyMasked(s, c.dst, c.src, c.words, lanes == s.running ? kAllLanes : lanes);
  }
  a.waiting[edge[0]] |= lanes;
  a.lowestTarget = std::min(a.lowestTarget, edge[0]);
  if constexpr (kHooked) s.hook->onEdge(s, functionOf(s, a), from, edge[0], lanes);
}

// `block` is the terminator's block (the hook's edges start there).
template <bool kHooked>
void runTerminator(ExecState& s, Activation& a, const Instruction& t, uint32_t block) {
  const Module& m = *s.module;
  const LaneMask lanes = s.active;
  const uint32_t* edges = m.extra.data() + t.extra;
  switch (t.opcode) {
    case spv::OpBranch:
      takeEdge<kHooked>(s, a, edges, lanes, block);
      break;
    case spv::OpBranchConditional: {
      const uint32_t* cond = s.creg<uint32_t>(t.a);
      LaneMask taken = 0;
      for (uint32_t l = 0; l < kLanes; ++l) taken |= (cond[l] & 1u) << l;
      taken &= lanes;
      takeEdge<kHooked>(s, a, edges, taken, block);
      takeEdge<kHooked>(s, a, edges + 3, lanes & ~taken, block);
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
        takeEdge<kHooked>(s, a, e + 1, hit, block);
        remaining &= ~hit;
      }
      takeEdge<kHooked>(s, a, edges, remaining, block);  // default
      break;
    }
    case spv::OpReturnValue:
      copyMasked(s, a.f.returnReg, t.a, t.n, lanes);
      s.running &= ~lanes;
      break;
    case spv::OpKill:
    case spv::OpTerminateInvocation:
      s.alive &= ~lanes;
      s.running &= ~lanes;
      if constexpr (kHooked) s.hook->onKill(s, functionOf(s, a), lanes);
      break;
    default:  // OpReturn, OpUnreachable
      s.running &= ~lanes;
      break;
  }
}

// One block for the lanes in s.active, with the debug hook told of everything that happens
// (render mode runs the same without, in executeFunction). A function's entry block runs
// exactly once per call (SPIR-V forbids branches to it), which is where the hook hears of the
// call; the call is over when no lane of it is left running after a terminator.
[[gnu::noinline]] void runBlockHooked(ExecState& s, Activation& a, uint32_t block,
                                      const Instruction* in, const Instruction* terminator) {
  DebugHook& hook = *s.hook;
  const uint32_t depth = s.callDepth, function = functionOf(s, a);
  if (block == 0) hook.onCall(s, function, s.active, depth);
  hook.onBlockEnter(s, function, block, s.active, depth);
  for (; in != terminator && !s.failed; ++in) {
    hook.beforeInstruction(s, *in, depth);
    in->handler(s, *in);
    hook.afterInstruction(s, *in, depth);
  }
  if (s.failed) return;
  a.lowestTarget = ~0u;
  hook.beforeInstruction(s, *terminator, depth);
  runTerminator<true>(s, a, *terminator, block);
  hook.afterInstruction(s, *terminator, depth);
  if (!s.running) hook.onReturn(s, function, depth);
}

}  // namespace

void executeFunction(ExecState& s, uint32_t functionIndex, LaneMask lanes) {
  const Module& m = *s.module;
  const Function& f = m.functions[functionIndex];
  const LaneMask callerRunning = s.running, callerActive = s.active;
  Activation a{f, s.waiting + f.firstBlock};
  std::fill(a.waiting, a.waiting + f.blockCount, LaneMask(0));
  a.waiting[0] = lanes;
  s.running = lanes;
  uint32_t next = 0;
  while (s.running && !s.failed) {
    // Lanes killed inside a callee still sit in their block's mask: they no longer run.
    LaneMask mask = a.waiting[next] & s.running;
    a.waiting[next] = 0;
    if (mask) {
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
      if (!s.hook) {
        for (const Instruction* in = first; in != terminator; ++in) in->handler(s, *in);
        if (s.failed) break;
        a.lowestTarget = ~0u;
        runTerminator<false>(s, a, *terminator, next);
      } else {
        runBlockHooked(s, a, next, first, terminator);
        if (s.failed) break;
      }
    }
    // The next block is the lowest one any lane waits at: a target of this block, or a block
    // after this one (every block before it was empty when it ran).
    uint32_t limit = std::min<uint32_t>(a.lowestTarget, f.blockCount);
    uint32_t b = next + 1;
    while (b < limit && !(a.waiting[b] & s.running)) ++b;
    next = b < limit ? b : a.lowestTarget;
    a.lowestTarget = ~0u;
    if (next >= f.blockCount) {
      if (s.running) s.fail("internal error: a branch left the function's blocks", 0);
      break;
    }
  }
  s.running = callerRunning & s.alive;
  s.setActive(callerActive & s.alive);
}

}  // namespace pipette::interp
