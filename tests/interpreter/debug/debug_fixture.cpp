// Test support: GLSL -> unoptimized SPIR-V -> Module with its debug side table.
#include "tests/interpreter/debug/debug_fixture.hpp"

#include <gtest/gtest.h>

#include <bit>

#include "interpreter/debug/trace_recorder.hpp"

namespace pipette::test {

DebugProgram compileForDebug(const std::string& source, frontend::ShaderStage stage, const std::string& path) {
  DebugProgram p;
  static_cast<GlslProgram&>(p) = compileGlsl(source, stage, false, path);
  return p;
}

std::vector<const interp::debug::Variable*> variablesNamed(const interp::debug::DebugInfo& info,
                                                           std::string_view name) {
  std::vector<const interp::debug::Variable*> found;
  for (const interp::debug::Variable& v : info.variables)
    if (v.name == name) found.push_back(&v);
  return found;
}

uint32_t lineNumber(const interp::Module& m, uint32_t lineIndex) {
  return lineIndex < m.lines.size() ? m.lines[lineIndex].line : 0;
}

interp::debug::Recording recordRun(const DebugProgram& p, interp::StageRunner& runner, uint32_t lane) {
  using namespace interp::debug;
  TraceRecorder recorder(p.module, lane);
  runner.setDebugHook(&recorder);
  interp::RunResult result = runner.run();
  runner.setDebugHook(nullptr);
  EXPECT_TRUE(result.ok) << result.error;
  Recording r = recorder.finish(result);
  const interp::Module& m = runner.module();
  for (const LaneRecording& l : r.lanes) {
    EXPECT_TRUE(l.inconsistent.empty()) << "lane " << l.lane << ": " << l.inconsistent.size()
                                        << " variables end with values the record does not explain, first "
                                        << m.debugInfo->variables[l.inconsistent.empty() ? 0 : l.inconsistent[0]].name;
    EXPECT_EQ(l.outcome == Outcome::NotRun, l.lane >= runner.invocations()) << "lane " << l.lane;
    if (l.outcome != Outcome::Returned) continue;
    for (uint32_t v = 0; v < m.debugInfo->variables.size(); ++v) {
      const Variable& var = m.debugInfo->variables[v];
      if (var.role != VariableRole::Output) continue;
      const interp::InterfaceVariable* out = nullptr;
      for (const interp::InterfaceVariable& iv : m.outputs)
        if (iv.memoryOffset == var.reg) out = &iv;
      if (!out) continue;
      EXPECT_EQ(l.finalValue(v).words, runner.outputWords(*out, l.lane)) << var.name << " of lane " << l.lane;
    }
  }
  return r;
}

std::string stepText(const interp::debug::LaneRecording& r, uint32_t step) {
  static const char* const kKinds[] = {"Statement", "Entry", "Return", "Discard", "Demote"};
  const interp::debug::Step& s = r.steps[step];
  return std::to_string(lineNumber(r.module(), s.line)) + " " + kKinds[int(s.kind)] + " d" + std::to_string(s.depth);
}

std::string changeText(const interp::debug::LaneRecording& r, const interp::debug::Change& c) {
  using namespace interp::debug;
  const Variable& v = r.debugInfo().variables[c.variable];
  return v.name + c.path + ": " + (c.wasDefined ? formatValue(r.changeBefore(c)) : "?") + " -> " +
         formatValue(r.changeAfter(c));
}

std::vector<std::string> changesAt(const interp::debug::LaneRecording& r, uint32_t step) {
  std::vector<std::string> out;
  const interp::debug::Step& s = r.steps[step];
  for (uint32_t i = s.firstChange; i < s.firstChange + s.changeCount; ++i)
    if (!r.debugInfo().variables[r.changes[i].variable].temporary) out.push_back(changeText(r, r.changes[i]));
  return out;
}

std::vector<std::string> allChanges(const interp::debug::LaneRecording& r) {
  std::vector<std::string> out;
  for (uint32_t s = 0; s < r.steps.size(); ++s)
    for (const std::string& c : changesAt(r, s)) out.push_back(c);
  return out;
}

uint32_t firstStepAt(const interp::debug::LaneRecording& r, uint32_t line) {
  for (uint32_t i = 0; i < r.steps.size(); ++i)
    if (r.steps[i].kind == interp::debug::StepKind::Statement && lineNumber(r.module(), r.steps[i].line) == line)
      return i;
  return uint32_t(r.steps.size());
}

int32_t variableIndex(const interp::debug::DebugInfo& info, std::string_view name) {
  for (uint32_t i = 0; i < info.variables.size(); ++i)
    if (info.variables[i].name == name) return int32_t(i);
  return -1;
}

std::vector<uint32_t> floatWords(std::initializer_list<float> values) {
  std::vector<uint32_t> words;
  for (float f : values) words.push_back(std::bit_cast<uint32_t>(f));
  return words;
}

interp::debug::GlslType lightStructType() {
  using interp::debug::GlslType;
  GlslType t;
  t.kind = GlslType::Kind::Struct;
  t.name = "Light";
  t.members = {GlslType::vectorOf(interp::ScalarKind::Float, 3), GlslType::scalarOf(interp::ScalarKind::Float)};
  t.memberNames = {"position", "power"};
  t.memberOffsets = {0, 3};
  t.words = 4;
  t.count = 2;
  return t;
}

}  // namespace pipette::test
