// Test support for the debugger's engine side: GLSL compiled by the frontend unoptimized (as a
// debug session compiles it) and decoded, look-ups into its debug side table, a recorded run
// with the checks every recording must pass, and small values to compute with.
#pragma once
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/debug/debug_info.hpp"
#include "interpreter/debug/recording.hpp"
#include "tests/interpreter/helpers/glsl_program.hpp"

namespace pipette::test {

struct DebugProgram : GlslProgram {
  const interp::debug::DebugInfo& info() const { return *module->debugInfo; }
};

// Compiles (unoptimized) and decodes; a failure is a test failure (and a null module).
DebugProgram compileForDebug(const std::string& source,
                             frontend::ShaderStage stage = frontend::ShaderStage::Fragment,
                             const std::string& path = "t.frag");

// The variables called `name`, in the side table's order.
std::vector<const interp::debug::Variable*> variablesNamed(const interp::debug::DebugInfo& info,
                                                           std::string_view name);
// The source line number (1-based) of a Module::lines index.
uint32_t lineNumber(const interp::Module& m, uint32_t lineIndex);

// Runs `runner` (its inputs set, at most one batch of invocations) with a TraceRecorder on
// `lane`, and checks what every recording must satisfy: the run succeeded, the recorded
// changes add up to the registers' final words, and each output's final value is the one
// the runner read out of the batch (exactness by construction).
interp::debug::Recording recordRun(const DebugProgram& p, interp::StageRunner& runner, uint32_t lane);

// Steps and changes as text, for readable expectations.
std::string stepText(const interp::debug::LaneRecording& r, uint32_t step);  // "12 Statement d0"
std::string changeText(const interp::debug::LaneRecording& r, const interp::debug::Change& c);
std::vector<std::string> changesAt(const interp::debug::LaneRecording& r, uint32_t step);
// Every change of the run, in order, skipping the compiler's temporaries.
std::vector<std::string> allChanges(const interp::debug::LaneRecording& r);
// The first Statement step on source line `line`, or steps.size().
uint32_t firstStepAt(const interp::debug::LaneRecording& r, uint32_t line);
int32_t variableIndex(const interp::debug::DebugInfo& info, std::string_view name);

// Float words, and a struct Light { vec3 position; float power; } to compute with.
std::vector<uint32_t> floatWords(std::initializer_list<float> values);
interp::debug::GlslType lightStructType();

}  // namespace pipette::test
