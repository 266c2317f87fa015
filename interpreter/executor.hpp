// The executor: runs a function's blocks for a set of lanes in lockstep. Each lane waits at
// a block; the lowest-numbered waiting block (structured order) runs next for all lanes
// waiting there, so lanes that diverged meet again at the merge block.
#pragma once
#include "interpreter/decoder.hpp"
#include "interpreter/exec_state.hpp"

namespace pipette::interp {

// Runs function `functionIndex` for `lanes`; afterwards s.active is restored to the
// caller's lanes that are still alive.
void executeFunction(ExecState& s, uint32_t functionIndex, LaneMask lanes);

// OpFunctionCall (ops_control_flow.cpp).
void lowerFunctionCall(Decoder& d, const RawInstruction& ri, uint32_t callee);

}  // namespace pipette::interp
