// DebugSession: the cursor over a Capture's Recording that the terminal REPL and the DAP server
// share. The run is over before the session starts (design decision 5), so every command is a
// look-up: stepping in, over and out, continuing to a breakpoint, stepping back and reverse
// continue all move the cursor over the recorded steps, exactly. Breakpoints bind as gdb
// binds them (to the next line with code); a condition is a GLSL expression evaluated at each
// hit with the values of that moment.
//
// Positions: the cursor is a step index of the current lane's recording, 0 .. steps.size();
// steps.size() means the invocation has ended ("the end"). A stopped debugger shows the
// values when the current step begins (before its changes).
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/debug/expression.hpp"
#include "pipeline/debugger/capture.hpp"

namespace pipette::debugger {

enum class StopReason : uint8_t {
  Entry,       // the session starts: the first step of main
  Step,        // a step command finished
  Breakpoint,  // a breakpoint (its condition true) stopped a continue / reverse-continue
  End,         // ran off the end: the invocation returned, was discarded, or failed
  Start,       // stepped or continued backwards to the first step
};

struct StopEvent {
  StopReason reason = StopReason::Step;
  std::vector<uint32_t> breakpoints;  // ids of the breakpoints hit (Breakpoint)
  std::string conditionError;         // a condition that could not be evaluated stops too; why
};

struct Location {
  bool atEnd = false;     // past the last step
  uint32_t step = 0;      // index into the lane's steps
  uint32_t file = 0;      // Module::sourceFiles index
  std::string path;       // the student's file
  uint32_t line = 0;      // 1-based line in the student's file (0: unknown)
  std::string function;   // GLSL name
  uint32_t depth = 0;     // call depth, 0 = main
  std::string text;       // the source line's text
  interp::debug::StepKind kind = interp::debug::StepKind::Statement;
};

struct Breakpoint {
  uint32_t id = 0;            // 1, 2, ... as gdb numbers them
  std::string requested;      // as typed: "14", "main.frag:14"
  bool bound = false;         // false: no line with code at or after it
  uint32_t file = 0, line = 0;  // where it binds (the next line with code)
  std::string condition;      // GLSL expression; empty: unconditional
  uint32_t hits = 0;          // times the recorded run passes it (steps at the line)
  std::string message;        // why it is not bound, or "moved from line 12 to 14"
};

struct FrameInfo {
  uint32_t level = 0;       // 0 innermost
  std::string function;
  std::string path;
  uint32_t file = 0, line = 0;  // the line the frame is at (for callers: the call's line)
  uint32_t step = 0;        // the step whose values the frame shows
};

enum class ScopeKind : uint8_t { Locals, Inputs, Uniforms, Outputs };

struct HistoryItem {
  uint32_t step = 0;
  std::string path;        // the student's file
  uint32_t line = 0;
  std::string part;        // the part written: "", ".y", "[2]"
  interp::debug::Value value;  // the whole variable after the change
  uint32_t iteration = 0;  // how many times that line had run by then (1-based)
};

// One lane of the 2x2 quad at the current moment (`info quad`).
struct QuadLaneInfo {
  uint32_t index = 0;      // 0..3 (index into Recording::lanes)
  bool current = false;    // the lane the session follows
  bool helper = false;     // outside the primitive (runs for derivatives only)
  bool discarded = false;
  bool together = false;   // running the same instruction as the current lane
  bool notRun = false;
  std::string location;    // "main.frag:14" of its step then, or "not started" / "ended"
  glm::vec4 fragCoord{0.0f};
};

class DebugSession {
 public:
  explicit DebugSession(std::shared_ptr<const Capture> capture);
  const Capture& capture() const { return *capture_; }
  const interp::debug::LaneRecording& recording() const;  // the current lane's

  // --- Where we are ---
  uint32_t step() const { return step_; }
  bool atEnd() const;
  Location location() const { return locationOf(step_); }
  Location locationOf(uint32_t step) const;
  // Every line of a file (Module::sourceFiles index) as the student wrote it, for `list`.
  std::vector<std::string> sourceLines(uint32_t file) const;
  // How the run ended: "returned", "discarded at main.frag:9", "failed: ..." .
  std::string outcome() const;

  // --- Moving (each returns why it stopped) ---
  StopEvent stepIn();          // the next step, entering calls
  StopEvent stepOver();        // the next step at this depth or shallower
  StopEvent stepOut();         // the first step after the current function returns
  StopEvent continueForward(); // to the next breakpoint hit whose condition holds, or the end
  StopEvent stepBack();        // the previous step (entering calls backwards, like reverse-step)
  StopEvent reverseContinue(); // back to the previous breakpoint hit, or the first step
  void restart();              // to the first step (StopReason::Entry)
  void goTo(uint32_t step);    // any step (clamped to the end)

  // --- Breakpoints ---
  // "LINE" or "FILE:LINE"; the file defaults to the current (or the only) file. A condition
  // is checked now for syntax and names where possible; errors come back in `message`.
  Breakpoint addBreakpoint(std::string_view where, std::string condition = "");
  bool deleteBreakpoint(uint32_t id);
  void deleteAllBreakpoints();
  const std::vector<Breakpoint>& breakpoints() const { return breakpoints_; }

  // --- Looking ---
  std::vector<FrameInfo> backtrace() const;
  // Variables of a scope with their values at the current step (Locals: of frame `frame`,
  // parameters first, then locals in scope, shadowed ones named t@LINE; Outputs: their
  // values now, with `defined` false for words not yet written).
  std::vector<NamedValue> scope(ScopeKind kind, uint32_t frame = 0) const;
  // A GLSL expression with the values at the current step of frame `frame`.
  interp::debug::Evaluation evaluate(std::string_view expression, uint32_t frame = 0) const;
  // Every value variable `name` took (in scope here, or any variable of that name), in order.
  std::vector<HistoryItem> history(std::string_view name, std::string* error = nullptr) const;

  // --- The quad ---
  uint32_t laneCount() const;   // 4 for fragments, 1 for vertices
  uint32_t lane() const { return lane_; }
  // Follows lane `lane` (0..3) from now on, at the step it was at when the current lane was
  // at the current step; false with `error` when it cannot.
  bool selectLane(uint32_t lane, std::string* error = nullptr);
  std::vector<QuadLaneInfo> quad() const;

  // --- Diagnoses, as text ---
  std::vector<std::string> nanDiagnoses() const;        // first NaN/Inf origin first
  std::vector<std::string> unsetReadDiagnoses() const;
  std::vector<std::string> divergenceDiagnoses() const; // includes derivative notes
  std::vector<std::string> diagnoses() const;           // all of the above, in that order
  // Execution count of each line of the current lane (sorted by file and line).
  std::vector<interp::debug::LineCount> lineCounts() const;

 private:
  std::map<uint32_t, std::vector<uint32_t>> breakpointSteps() const;
  bool breakpointHit(uint32_t step, const std::vector<uint32_t>& ids, StopEvent& event) const;
  void bindAt(Breakpoint& b, uint32_t file, uint32_t line);
  uint32_t frameStep(uint32_t frame) const;  // the step whose values frame `frame` shows
  std::shared_ptr<const Capture> capture_;
  uint32_t lane_ = 0;   // index into Recording::lanes
  uint32_t step_ = 0;
  std::vector<Breakpoint> breakpoints_;
  uint32_t nextBreakpointId_ = 1;
};

}  // namespace pipette::debugger
