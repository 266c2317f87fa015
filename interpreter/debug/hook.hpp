// The debugger's only entry into the engine (design decision 5). The executor checks one
// pointer per block: with no hook it runs the block's instructions and terminator as in render
// mode; with a hook set it reports every instruction (terminators included), every block
// entry and branch edge, and every function entry and exit to the hook.
#pragma once
#include <cstdint>

#include "interpreter/lanes.hpp"

namespace pipette::interp {

class ExecState;
struct Instruction;

// Call depth: 0 is the entry point, 1 a function it calls, and so on. Blocks are numbered
// within their function (Function::firstBlock + block indexes Module::blocks).
class DebugHook {
 public:
  virtual ~DebugHook() = default;
  // Before `in` runs for the lanes in state.active. Terminators (OpBranch, OpReturn, OpKill,
  // ...) are reported too; for OpKill and OpTerminateInvocation the active lanes are the ones
  // being discarded.
  virtual void beforeInstruction(const ExecState& state, const Instruction& in, uint32_t depth) = 0;
  // After `in` ran: its result register now holds the new value for the active lanes. After a
  // terminator the lanes have moved along their edges (onEdge came first).
  virtual void afterInstruction(const ExecState& state, const Instruction& in, uint32_t depth) = 0;

  // `lanes` enter function `function` (its parameters are already bound). The entry point is
  // entered at depth 0 once per run, after the inputs, uniforms and resets are in place.
  virtual void onCall(const ExecState&, uint32_t function, LaneMask lanes, uint32_t depth) {}
  // Every lane that entered `function` has left it (returned or been discarded). Not called
  // when the run stops on its instruction budget.
  virtual void onReturn(const ExecState&, uint32_t function, uint32_t depth) {}
  // `lanes` start running block `block` of `function`; state.active == lanes.
  virtual void onBlockEnter(const ExecState&, uint32_t function, uint32_t block, LaneMask lanes,
                            uint32_t depth) {}
  // `lanes` take the edge from block `from` to block `to` (a back edge when to <= from); the
  // edge's phi copies have been made.
  virtual void onEdge(const ExecState&, uint32_t function, uint32_t from, uint32_t to,
                      LaneMask lanes) {}
  // `lanes` were discarded (OpKill, OpTerminateInvocation) in `function`.
  virtual void onKill(const ExecState&, uint32_t function, LaneMask lanes) {}
};

}  // namespace pipette::interp
