// The record of one invocation's whole execution (design decision 5), filled by the
// TraceRecorder (trace_recorder.hpp) while the engine runs the batch, then browsed by the
// debugger's front ends: a step per executed statement with the changes it made (old and new
// value of each variable it wrote), the calls, the branches taken, and the diagnoses. Stepping
// backwards, value history and conditional breakpoints are look-ups here.
//
// Time. Every instruction the batch executes ticks one clock shared by all recorded lanes; a
// step begins at the tick of its first instruction and a change happens at the tick of the
// instruction that made it. The value of a variable "at step k" is its value when step k
// begins (before step k's own changes), as a debugger stopped on a line shows it. The clock
// also lines the quad's four lanes up against each other (`info quad`, `lane N`).
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/batch.hpp"
#include "interpreter/debug/debug_info.hpp"
#include "interpreter/debug/glsl_value.hpp"

namespace pipette::interp::debug {

enum class StepKind : uint8_t {
  Statement,  // a statement starts (a new line, a loop's next iteration, back from a call)
  Entry,      // a function is entered (at its definition line); its changes bind parameters
  Return,     // the function returns (OpReturn / OpReturnValue)
  Discard,    // the invocation is discarded (OpKill): nothing follows
  Demote,     // demoted to a helper invocation: it runs on, its outputs no longer count
};

struct Step {
  StepKind kind = StepKind::Statement;
  uint32_t line = 0;         // Module::lines index (0: no line information)
  uint32_t function = 0;     // Module::functions index
  uint32_t block = 0;        // function-relative block of its first instruction (for scopes)
  uint32_t depth = 0;        // call depth, 0 = entry point
  uint32_t frame = 0;        // index into LaneRecording::frames: the call it runs in
  uint32_t instruction = 0;  // its first instruction, Module::instructions index
  uint64_t time = 0;         // the clock when it began
  uint32_t firstChange = 0, changeCount = 0;  // into LaneRecording::changes
  uint8_t lanesTogether = 0; // bit i: recorded lane i ran this step's first instruction too
  // Return steps of a function with a result: the value returned (LaneRecording::words).
  uint32_t returnValue = ~0u;
};

// One write to (part of) a variable.
struct Change {
  uint32_t variable = 0;  // the variable as the code names it (a parameter written through its pointer)
  uint32_t storage = 0;   // the variable whose words changed (the caller's argument copy, then)
  uint32_t offset = 0, words = 0;  // the changed words within `storage`
  uint32_t viewOffset = 0;         // the same words' offset within `variable`
  std::string path;                // within `variable`: "", ".position", "[2]", ".y"
  const GlslType* type = nullptr;  // of that part
  uint32_t before = 0, after = 0;  // LaneRecording::words index, `words` each
  uint64_t time = 0;
  bool wasDefined = false;  // the words held a value the program had written (or was given)
};

// One activation of a function (GLSL has no recursion: at most one per function at a time).
struct CallFrame {
  uint32_t function = 0;
  uint32_t depth = 0;
  uint32_t parent = ~0u;     // the caller's frame; ~0u for the entry point
  uint32_t callStep = ~0u;   // the caller's step that made the call
  uint32_t entryStep = 0, exitStep = ~0u;
  // What each pointer parameter points to during this call.
  struct Alias { uint32_t parameter, storage, offset; };
  std::vector<Alias> aliases;
};

// A conditional branch or switch the lane took.
struct BranchTaken {
  uint32_t step = 0, instruction = 0;
  uint32_t target = 0;      // function-relative block
  bool condition = false;   // OpBranchConditional: the condition's value
  uint32_t selector = 0;    // OpSwitch: the selector's value
};

// Diagnoses (see diagnoses.hpp for their text).
struct NanOrigin {  // the first instruction whose result held a NaN or an infinity made of finite operands
  uint32_t step = 0, instruction = ~0u;  // instruction ~0u: the value came in (input, uniform)
  uint32_t variable = ~0u;               // for a value that came in: which
  std::string operation;                 // "normalize", "/", "texture"
  bool infix = false;
  struct Operand { std::string label; Value value; };  // label: the variable loaded, if one
  std::vector<Operand> operands;
  Value result;
};
struct UnsetRead {  // a read of words no instruction had written
  uint32_t step = 0, instruction = 0;
  uint32_t variable = 0;
  std::string path;  // the unwritten part
};
struct DerivativeNote {  // a derivative (or implicit-LOD sample) while quad lanes were elsewhere
  uint32_t step = 0, instruction = 0;
  uint8_t missingLanes = 0;  // bit i: recorded lane i did not run it
};
struct LineCount { uint32_t file, line, count; };

// How a lane's run ended. NotRun: the batch did not launch it (a quad at the edge of a
// StageRunner's invocations; the renderer launches whole quads, helpers included).
enum class Outcome : uint8_t { Running, Returned, Discarded, Failed, NotRun };

struct HistoryEntry {  // one value a variable took
  uint32_t step;       // the step whose change set it
  uint32_t change;     // LaneRecording::changes index
  Value value;         // the whole variable after the change
};

struct ScopedVariable {
  uint32_t variable;
  bool shadowed;  // another variable of the same name, in an inner scope, is the one the name means
};

struct FrameView { uint32_t frame, function, line, depth; };  // backtrace entry, innermost first

class LaneRecording {
 public:
  uint32_t lane = 0;      // lane in the batch
  bool helper = false;    // a helper invocation (outside the primitive; runs for derivatives)
  Outcome outcome = Outcome::Running;
  std::vector<Step> steps;
  std::vector<Change> changes;
  std::vector<uint32_t> words;  // values of changes and returns
  std::vector<CallFrame> frames;
  std::vector<BranchTaken> branches;
  std::vector<NanOrigin> nanOrigins;   // in the order they happened; the first is the first NaN
  std::vector<UnsetRead> unsetReads;   // first read of each variable's unwritten words
  std::vector<DerivativeNote> derivativeNotes;
  std::vector<uint32_t> inconsistent;  // variables whose recorded end value differs from the
                                       // registers (a Pipette bug; tests require none)

  // Values. Nullopt for a pointer parameter outside a call of its function.
  std::optional<Value> valueAt(uint32_t variable, uint32_t step) const;      // when the step begins
  std::optional<Value> valueAfter(uint32_t variable, uint32_t step) const;   // when it has ended
  std::optional<Value> valueAtTime(uint32_t variable, uint64_t time) const;
  Value finalValue(uint32_t variable) const;  // at the end of the run: the registers' words
  std::vector<HistoryEntry> history(uint32_t variable) const;
  Value changeBefore(const Change& c) const;
  Value changeAfter(const Change& c) const;
  std::optional<Value> returnValue(const Step& s) const;

  // Names. Every variable visible at the step (not the compiler's), shadowed ones marked;
  // the variable `name` means there ("t", or "t@19" for the t declared on line 19), or -1.
  std::vector<ScopedVariable> variablesInScope(uint32_t step) const;
  int32_t resolveName(std::string_view name, uint32_t step) const;

  std::vector<FrameView> backtrace(uint32_t step) const;
  std::vector<uint32_t> stepsAtLine(uint32_t file, uint32_t line) const;  // Statement steps
  std::vector<LineCount> lineCounts() const;  // Statement steps per line, sorted by file and line
  // The last step begun at or before `time` (steps.size() if none).
  uint32_t stepAtTime(uint64_t time) const;

  const Module& module() const { return *module_; }
  const DebugInfo& debugInfo() const { return *module_->debugInfo; }

 private:
  friend class TraceRecorder;
  std::vector<uint32_t> storageWords(uint32_t storage, uint64_t time) const;
  std::optional<Value> viewAt(uint32_t variable, uint32_t frame, uint64_t time) const;
  const CallFrame::Alias* aliasOf(uint32_t variable, uint32_t frame) const;
  const Module* module_ = nullptr;
  std::vector<uint32_t> initial_, initialOffset_;   // every variable's words when the run began
  std::vector<uint32_t> final_;                     // and when it ended (if it did)
  std::vector<std::vector<uint32_t>> changesOf_;    // per storage variable: its change indices
};

// Which step each recorded lane was at when the chosen lane began a step.
struct QuadLane {
  uint32_t recorded;   // index into Recording::lanes
  uint32_t lane;       // in the batch
  bool helper;
  uint32_t step;       // its own step at that time (steps.size(): not started)
  bool together;       // running the same instruction as the chosen lane then
  bool discarded;      // discarded by then
};

// A conditional branch at which the quad's running lanes went different ways.
struct DivergenceNote {
  uint32_t step = 0;        // the chosen lane's step then
  uint32_t instruction = 0; // the branch
  std::vector<int32_t> targets;  // per recorded lane: the block it went to, -1 if not there
  std::vector<int32_t> values;   // per recorded lane: the condition (0/1) or selector
};

class Recording {
 public:
  std::shared_ptr<const Module> module;
  uint32_t chosen = 0;                // index into lanes of the lane asked for
  std::vector<LaneRecording> lanes;   // the chosen lane's 2x2 quad in lane order (fragments),
                                      // or the one lane (vertices)
  std::vector<DivergenceNote> divergence;
  RunResult result;                   // how the run ended (a budget overrun names its line)

  const LaneRecording& lane() const { return lanes[chosen]; }
  std::vector<QuadLane> quadAt(uint32_t step) const;  // `step` of the chosen lane
};

}  // namespace pipette::interp::debug
