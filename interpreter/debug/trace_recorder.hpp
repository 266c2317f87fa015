// The trace recorder: a DebugHook that records one chosen lane's whole execution (and, for a
// fragment batch, the other three lanes of its 2x2 quad, lanes 0 1 / 2 3) into a Recording.
//
// Use: decode the unoptimized module; attach the recorder to the one batch that holds the
// chosen invocation (batch.setDebugHook(&recorder)) and run it as the renderer does; then
// take the Recording and browse it. The recorder keeps the first run it sees and ignores later
// ones. The engine is the same as in render mode (decision 5): the recorder only reads the
// register file, before and after each instruction, so what it records as the final values
// are the words the batch wrote.
#pragma once
#include <cstdint>
#include <memory>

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
