// The debugger's only entry into the engine (design decision 5): the executor checks one
// pointer per instruction and, when a hook is set, calls it before the instruction runs.
#pragma once
#include <cstdint>

#include "interpreter/lanes.hpp"

namespace pipette::interp {

class ExecState;
struct Instruction;

class DebugHook {
 public:
  virtual ~DebugHook() = default;
  // Before `in` runs for the lanes in `activeMask`. `depth` is the call depth (0 = entry point).
  virtual void beforeInstruction(const ExecState& state, const Instruction& in, uint32_t depth) = 0;
  // After `in` ran: its result register now holds the new value for the active lanes.
  virtual void afterInstruction(const ExecState& state, const Instruction& in, uint32_t depth) = 0;
};

}  // namespace pipette::interp
