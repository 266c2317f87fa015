// The trace recorder: a DebugHook that records one chosen lane's whole execution (and, for a
// fragment batch, the other three lanes of its 2x2 quad, lanes 0 1 / 2 3) into a Recording.
//
// Design note: the debugger's engine side (docs/debugging.md, "How the debugger works inside").
// The engine runs the batch exactly as the renderer does; the executor tells a hook of every
// instruction, edge, call and return (hook.hpp). The decoder leaves a side table with the
// Module (debug_info.hpp): variables, GLSL types (glsl_type.hpp), registers, scopes, each
// instruction's operands and memory access, the line table. This recorder reads the register
// file around each instruction and writes the steps and changes (recording.hpp) that the front
// ends browse, with the diagnoses (diagnoses.hpp). Values print as GLSL and JSON
// (glsl_value.hpp); expressions run as SPIR-V on the engine (expression.hpp).
//
// Use: decode the unoptimized module; attach the recorder to the one batch that holds the
// chosen invocation (batch.setDebugHook(&recorder)) and run it as the renderer does; then
// take the Recording and browse it. The recorder keeps the first run it sees and ignores later
// ones. It only reads the register file, so what it records as the final values are the words
// the batch wrote.
#pragma once
#include <cstdint>
#include <memory>
#include <utility>

#include "interpreter/debug/hook.hpp"
#include "interpreter/debug/recording.hpp"

namespace pipette::interp::debug {

class TraceRecorder : public DebugHook {
 public:
  TraceRecorder(std::shared_ptr<const Module> module, uint32_t lane);
  ~TraceRecorder() override;

  // After the run; `result` is what Batch::run returned (a failed run is kept as far as it got).
  Recording finish(const RunResult& result);

  void beforeInstruction(const ExecState& s, const Instruction& in, uint32_t depth) override;
  void afterInstruction(const ExecState& s, const Instruction& in, uint32_t depth) override;
  void onCall(const ExecState& s, uint32_t function, LaneMask lanes, uint32_t depth) override;
  void onReturn(const ExecState& s, uint32_t function, uint32_t depth) override;
  void onEdge(const ExecState& s, uint32_t function, uint32_t from, uint32_t to, LaneMask lanes) override;

 private:
  struct LaneState;
  void beginRun(const ExecState& s);
  void endRun(const ExecState& s);
  void beginStep(LaneState& l, const ExecState& s, StepKind kind, uint32_t instruction, uint32_t line);
  void maybeBeginStep(LaneState& l, const ExecState& s, const Instruction& in, uint32_t instruction);
  void prepareWrite(LaneState& l, const ExecState& s, uint32_t instruction);
  void recordWrite(LaneState& l, const ExecState& s);
  void checkRead(LaneState& l, const ExecState& s, uint32_t instruction);
  const Variable* accessed(const ExecState& s, const LaneState& l, const MemoryAccess& access, uint32_t* word) const;
  std::pair<uint32_t, uint32_t> viewOf(const LaneState& l, uint32_t storage, uint32_t word, uint32_t words) const;
  void checkNan(LaneState& l, const ExecState& s, const Instruction& in, uint32_t instruction);
  void noteBranch(const ExecState& s, const Instruction& in, uint32_t instruction);
  void noteDerivative(const ExecState& s, const Instruction& in, uint32_t instruction);
  void snapshot(const ExecState& s, LaneState& l, std::vector<uint32_t>& out) const;
  bool active(const ExecState& s, const LaneState& l) const;

  std::shared_ptr<const Module> module_;
  const DebugInfo& info_;
  Recording recording_;
  std::vector<std::unique_ptr<LaneState>> lanes_;
  uint64_t clock_ = 0;
  bool started_ = false, ended_ = false;
};

}  // namespace pipette::interp::debug
