// The trace recorder on GLSL run by the engine: one step per executed statement with the
// changes it made (old and new values, member and element paths), calls and returns with
// their depth and parameters, discards, loops, switches, shadowed names, and the quad's lanes.
// Every run also checks (recordRun) that the record adds up to the registers and that the
// outputs' final values are the ones the batch computed.
#include <gtest/gtest.h>

#include <map>

#include "interpreter/debug/diagnoses.hpp"
#include "interpreter/debug/trace_recorder.hpp"
#include "tests/interpreter/debug/debug_fixture.hpp"

namespace pipette::test {
namespace {

using interp::debug::Recording;
using interp::debug::StepKind;

void setFloat(interp::StageRunner& runner, const char* name, uint32_t invocation, float value) {
  std::string error;
  ASSERT_TRUE(runner.setInput(name, invocation, std::span<const float>(&value, 1), &error)) << error;
}

// input = first + invocation for each invocation (by default the quad's four, x = 2, 3, 4, 5).
Recording recordWithX(const DebugProgram& p, uint32_t lane, uint32_t invocations = 4, float first = 2.0f,
                      const char* input = "x") {
  interp::StageRunner runner(p.module);
  runner.resize(invocations);
  for (uint32_t i = 0; i < invocations; ++i) setFloat(runner, input, i, first + float(i));
  return recordRun(p, runner, lane);
}

std::vector<std::string> stepTexts(const interp::debug::LaneRecording& r) {
  std::vector<std::string> out;
  for (uint32_t i = 0; i < r.steps.size(); ++i) out.push_back(stepText(r, i));
  return out;
}

// The probe from the issue: the branch, the OpKill, the store and the return all show.
const char* kProbe = R"(#version 330 core
in float x;
out vec4 color;
void main() {
  if (x < 5.0) discard;
  color = vec4(x, x, 0, 1);
}
)";

TEST(TraceRecorder, TheProbeShowsTheBranchTheKillTheStoreAndTheReturn) {
  DebugProgram p = compileForDebug(kProbe);
  ASSERT_TRUE(p.module);
  // x = 4, 5, 6, 7: lane 0 is discarded, lane 1 writes its color.
  Recording r = recordWithX(p, 1, 4, 4.0f);
  const auto& kept = r.lane();
  EXPECT_EQ(kept.lane, 1u);
  EXPECT_EQ(stepTexts(kept), (std::vector<std::string>{"4 Entry d0", "5 Statement d0", "6 Statement d0", "6 Return d0"}));
  ASSERT_FALSE(kept.branches.empty());
  EXPECT_FALSE(kept.branches[0].condition);
  EXPECT_EQ(changesAt(kept, 2), (std::vector<std::string>{"color: ? -> vec4(5.0, 5.0, 0.0, 1.0)"}));
  EXPECT_EQ(kept.outcome, interp::debug::Outcome::Returned);

  const auto& discarded = r.lanes[0];
  EXPECT_EQ(stepTexts(discarded), (std::vector<std::string>{"4 Entry d0", "5 Statement d0", "5 Discard d0"}));
  ASSERT_FALSE(discarded.branches.empty());
  EXPECT_TRUE(discarded.branches[0].condition);
  EXPECT_EQ(discarded.outcome, interp::debug::Outcome::Discarded);
  // The quad split at the condition: a divergence note names both ways.
  ASSERT_EQ(r.divergence.size(), 1u);
  const std::string note = describe(r, r.divergence[0]);
  EXPECT_NE(note.find("t.frag:5"), std::string::npos) << note;
  EXPECT_NE(note.find("lane 0 true; lanes 1, 2, 3 false"), std::string::npos) << note;
}

TEST(TraceRecorder, StraightLineCodeIsAStepPerStatementWithItsChange) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float a = x * 2.0;
  float b = a + 1.0;
  a = b * b;
  color = vec4(a, b, 0.0, 1.0);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0);  // x = 2
  const auto& l = r.lane();
  EXPECT_EQ(stepTexts(l), (std::vector<std::string>{"4 Entry d0", "5 Statement d0", "6 Statement d0",
                                                    "7 Statement d0", "8 Statement d0", "8 Return d0"}));
  EXPECT_EQ(changesAt(l, 1), (std::vector<std::string>{"a: ? -> 4.0"}));
  EXPECT_EQ(changesAt(l, 2), (std::vector<std::string>{"b: ? -> 5.0"}));
  EXPECT_EQ(changesAt(l, 3), (std::vector<std::string>{"a: 4.0 -> 25.0"}));
  // Values at a step are those before it runs.
  const int32_t a = variableIndex(l.debugInfo(), "a");
  EXPECT_EQ(interp::debug::formatValue(*l.valueAt(a, 3)), "4.0");
  EXPECT_EQ(interp::debug::formatValue(*l.valueAfter(a, 3)), "25.0");
  EXPECT_EQ(interp::debug::formatValue(l.finalValue(a)), "25.0");
  // Every line ran once.
  for (const auto& count : l.lineCounts()) EXPECT_EQ(count.count, 1u) << "line " << count.line;
  // A quad of which only two lanes were launched: the others are marked as never run.
  Recording half = recordWithX(p, 1, 2);
  EXPECT_EQ(half.lanes[3].outcome, interp::debug::Outcome::NotRun);
  EXPECT_TRUE(half.lanes[3].steps.empty());
  EXPECT_EQ(half.quadAt(1)[3].step, 0u);
}

TEST(TraceRecorder, LoopsWithBreakAndContinueStepEachIterationAndKeepHistory) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float sum = 0.0;
  for (int i = 0; i < 10; ++i) {
    if (i == 1) continue;
    if (i == 4) break;
    sum += float(i);
  }
  color = vec4(sum);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0);
  const auto& l = r.lane();
  const int32_t sum = variableIndex(l.debugInfo(), "sum");
  std::vector<std::string> values;
  for (const auto& h : l.history(sum)) values.push_back(interp::debug::formatValue(h.value));
  EXPECT_EQ(values, (std::vector<std::string>{"0.0", "0.0", "2.0", "5.0"}));  // = 0, += 0, += 2, += 3
  std::map<uint32_t, uint32_t> counts;
  for (const auto& c : l.lineCounts()) counts[c.line] = c.count;
  EXPECT_EQ(counts[7], 5u);  // i = 0..4
  EXPECT_EQ(counts[8], 4u);  // not for i = 1
  EXPECT_EQ(counts[9], 3u);  // i = 0, 2, 3
  EXPECT_EQ(counts[11], 1u);
  // History entries point at the steps of line 9.
  for (size_t i = 1; i < l.history(sum).size(); ++i)
    EXPECT_EQ(lineNumber(*p.module, l.steps[l.history(sum)[i].step].line), 9u);
}

TEST(TraceRecorder, SwitchWithFallThroughVisitsTheCasesInOrder) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float acc = 0.0;
  switch (int(x)) {
    case 2: acc += 1.0;
    case 3: acc += 2.0; break;
    default: acc = 5.0;
  }
  color = vec4(acc);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0);  // x = 2: case 2, falls into case 3
  EXPECT_EQ(allChanges(r.lane()), (std::vector<std::string>{"acc: ? -> 0.0", "acc: 0.0 -> 1.0", "acc: 1.0 -> 3.0",
                                                            "color: ? -> vec4(3.0, 3.0, 3.0, 3.0)"}));
  ASSERT_FALSE(r.lane().branches.empty());
  EXPECT_EQ(r.lane().branches[0].selector, 2u);
  const auto& other = r.lanes[2];  // x = 4: default
  EXPECT_EQ(allChanges(other), (std::vector<std::string>{"acc: ? -> 0.0", "acc: 0.0 -> 5.0",
                                                         "color: ? -> vec4(5.0, 5.0, 5.0, 5.0)"}));
  ASSERT_FALSE(r.divergence.empty());
  EXPECT_NE(describe(r, r.divergence[0]).find("switch"), std::string::npos);
}

const char* kCalls = R"(#version 330 core
in float x;
out vec4 color;
float scale(float a, out float b, inout float c) {
  b = a * 2.0;
  c += b;
  return a + c;
}
void main() {
  float q;
  float r = 1.0;
  float s = scale(x, q, r);
  color = vec4(q, r, s, 0.0);
}
)";

TEST(TraceRecorder, CallsWithOutAndInoutParameters) {
  DebugProgram p = compileForDebug(kCalls);
  ASSERT_TRUE(p.module);
  Recording rec = recordWithX(p, 0);  // x = 2
  const auto& l = rec.lane();
  EXPECT_EQ(stepTexts(l), (std::vector<std::string>{"9 Entry d0", "11 Statement d0", "12 Statement d0", "4 Entry d1",
                                                    "5 Statement d1", "6 Statement d1", "7 Statement d1",
                                                    "7 Return d1", "12 Statement d0", "13 Statement d0",
                                                    "13 Return d0"}));
  // In the callee the writes are named by its parameters; back in main, by main's variables.
  EXPECT_EQ(changesAt(l, 4), (std::vector<std::string>{"b: ? -> 4.0"}));
  EXPECT_EQ(changesAt(l, 5), (std::vector<std::string>{"c: 1.0 -> 5.0"}));
  EXPECT_EQ(changesAt(l, 8), (std::vector<std::string>{"q: ? -> 4.0", "r: 1.0 -> 5.0", "s: ? -> 7.0"}));
  ASSERT_TRUE(l.returnValue(l.steps[7]));
  EXPECT_EQ(interp::debug::formatValue(*l.returnValue(l.steps[7])), "7.0");
  // Inside the callee: its parameters' values through their pointers, and the backtrace.
  const auto& info = l.debugInfo();
  const int32_t c = variableIndex(info, "c"), a = variableIndex(info, "a");
  EXPECT_EQ(interp::debug::formatValue(*l.valueAt(a, 4)), "2.0");
  EXPECT_EQ(interp::debug::formatValue(*l.valueAt(c, 6)), "5.0");
  EXPECT_FALSE(l.valueAt(c, 9).has_value());  // not in a call of scale any more
  auto bt = l.backtrace(6);
  ASSERT_EQ(bt.size(), 2u);
  EXPECT_EQ(info.functions[bt[0].function].name, "scale");
  EXPECT_EQ(lineNumber(*p.module, bt[0].line), 7u);
  EXPECT_EQ(info.functions[bt[1].function].name, "main");
  EXPECT_EQ(lineNumber(*p.module, bt[1].line), 12u);
  std::vector<std::string> history;
  for (const auto& h : l.history(c)) history.push_back(interp::debug::formatValue(h.value));
  EXPECT_EQ(history, (std::vector<std::string>{"5.0"}));
}

TEST(TraceRecorder, StructAndArrayLocalsAreChangedByMemberAndElement) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
struct Light { vec3 position; float power; };
void main() {
  Light light;
  light.position = vec3(x, 0.0, 1.0);
  light.power = 2.0;
  float w[3];
  w[1] = x;
  w[int(x) - 2] = 7.0;
  light.position.y = 0.5;
  color = vec4(light.position * light.power, w[1]);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0);  // x = 2
  EXPECT_EQ(allChanges(r.lane()), (std::vector<std::string>{
                                      "light.position: ? -> vec3(2.0, 0.0, 1.0)", "light.power: ? -> 2.0",
                                      "w[1]: ? -> 2.0", "w[0]: ? -> 7.0", "light.position.y: 0.0 -> 0.5",
                                      "color: ? -> vec4(4.0, 1.0, 2.0, 2.0)"}));
  const auto& l = r.lane();
  const int32_t light = variableIndex(l.debugInfo(), "light");
  EXPECT_EQ(interp::debug::formatValue(l.finalValue(light)), "Light(position: vec3(2.0, 0.5, 1.0), power: 2.0)");
}

TEST(TraceRecorder, ShadowedNamesResolveToTheInnerScopeWhileInside) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float t = 1.0;
  if (x > 0.0) {
    float t = 2.0;
    color = vec4(t);
  }
  color += vec4(t);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0);
  const auto& l = r.lane();
  const auto& info = l.debugInfo();
  const uint32_t inside = firstStepAt(l, 8), after = firstStepAt(l, 10);
  ASSERT_LT(after, l.steps.size());
  const int32_t innerT = l.resolveName("t", inside), outerT = l.resolveName("t", after);
  ASSERT_GE(innerT, 0);
  ASSERT_GE(outerT, 0);
  EXPECT_NE(innerT, outerT);
  EXPECT_EQ(lineNumber(*p.module, info.variables[innerT].declarationLine), 7u);
  EXPECT_EQ(lineNumber(*p.module, info.variables[outerT].declarationLine), 5u);
  EXPECT_EQ(interp::debug::formatValue(*l.valueAt(innerT, inside)), "2.0");
  EXPECT_EQ(l.resolveName("t@5", inside), outerT);
  // Inside, both are listed and the outer one is marked shadowed; after, only the outer one.
  auto scope = l.variablesInScope(inside);
  int ts = 0;
  for (const auto& sv : scope)
    if (info.variables[sv.variable].name == "t") {
      ++ts;
      EXPECT_EQ(sv.shadowed, int32_t(sv.variable) == outerT);
    }
  EXPECT_EQ(ts, 2);
  ts = 0;
  for (const auto& sv : l.variablesInScope(after)) ts += info.variables[sv.variable].name == "t";
  EXPECT_EQ(ts, 1);
  EXPECT_EQ(interp::debug::formatValue(l.finalValue(variableIndex(info, "color"))), "vec4(3.0, 3.0, 3.0, 3.0)");
}

// The first NaN is found where it was made, with the operands that made it.
TEST(TraceRecorder, TheFirstNanIsTracedToItsExpression) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  vec3 v = vec3(x - 2.0);
  vec3 n = normalize(v);
  float k = n.x * 2.0;
  color = vec4(n, k);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0);  // x = 2: v = vec3(0)
  const auto& l = r.lane();
  ASSERT_FALSE(l.nanOrigins.empty());
  const auto& first = l.nanOrigins[0];
  EXPECT_EQ(first.operation, "normalize");
  EXPECT_EQ(lineNumber(*p.module, p.module->instructions[first.instruction].sourceLine), 6u);
  ASSERT_EQ(first.operands.size(), 1u);
  EXPECT_EQ(first.operands[0].label, "v");
  EXPECT_EQ(describe(l, first), "t.frag:6: normalize(v) made vec3(nan, nan, nan) from v = vec3(0.0, 0.0, 0.0)");
  EXPECT_EQ(l.nanOrigins.size(), 1u);  // n.x * 2.0 only passes it on
  EXPECT_TRUE(r.lanes[1].nanOrigins.empty());  // x = 3 is fine
}

TEST(TraceRecorder, ReadsOfVariablesNeverWrittenAreReported) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float unset;
  vec3 part;
  part.x = x;
  float fine = x;
  color = vec4(part, unset + fine);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0);
  const auto& l = r.lane();
  std::vector<std::string> reads;
  for (const auto& u : l.unsetReads) reads.push_back(describe(l, u));
  EXPECT_EQ(reads, (std::vector<std::string>{
                       "t.frag:9: part.yz is read before anything was written to it (its value is undefined)",
                       "t.frag:9: unset is read before anything was written to it (its value is undefined)"}));
}

// Lanes 0..3 of a quad run with x = 2, 3, 4, 5; lane 3 is recorded, the quad's others too.
TEST(TraceRecorder, TheQuadsOtherLanesAreRecordedOnTheSameClock) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float y = x * 10.0;
  if (x > 3.5) {
    y = y + 1.0;
  }
  color = vec4(y);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 3);
  ASSERT_EQ(r.lanes.size(), 4u);
  EXPECT_EQ(r.chosen, 3u);
  const auto& l = r.lane();
  const uint32_t inside = firstStepAt(l, 7);
  ASSERT_LT(inside, l.steps.size());
  auto quad = r.quadAt(inside);
  ASSERT_EQ(quad.size(), 4u);
  EXPECT_FALSE(quad[0].together);  // x = 2, 3 skip the if
  EXPECT_FALSE(quad[1].together);
  EXPECT_TRUE(quad[2].together);
  EXPECT_TRUE(quad[3].together);
  const int32_t y = variableIndex(l.debugInfo(), "y");
  EXPECT_EQ(interp::debug::formatValue(*r.lanes[0].valueAtTime(y, l.steps[inside].time)), "20.0");
  EXPECT_EQ(interp::debug::formatValue(*r.lanes[2].valueAtTime(y, l.steps[inside].time)), "40.0");
  EXPECT_EQ(interp::debug::formatValue(r.lanes[2].finalValue(y)), "41.0");
  ASSERT_EQ(r.divergence.size(), 1u);
  EXPECT_EQ(r.divergence[0].targets[0], r.divergence[0].targets[1]);
  EXPECT_NE(r.divergence[0].targets[0], r.divergence[0].targets[3]);
}

// A derivative taken where only half the quad runs: the difference reads the other lanes'
// values from before they went elsewhere, and the recording says so.
TEST(TraceRecorder, DerivativesWithQuadLanesElsewhereAreNoted) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float y = x * x;
  float d = 0.0;
  if (x > 3.5) d = dFdx(y);
  color = vec4(d);
}
)");
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 2);  // x = 2, 3, 4, 5: lanes 2 and 3 take the derivative
  const auto& l = r.lane();
  ASSERT_EQ(l.derivativeNotes.size(), 1u);
  EXPECT_EQ(l.derivativeNotes[0].missingLanes, 0x3u);
  const std::string note = describe(l, l.derivativeNotes[0]);
  EXPECT_NE(note.find("t.frag:7: dFdx ran while lanes 0, 1 of the quad did not"), std::string::npos) << note;
  EXPECT_TRUE(r.lanes[0].derivativeNotes.empty());
  // With the whole quad running it, no note.
  Recording all = recordWithX(p, 2, 4, 10.0f);
  EXPECT_TRUE(all.lane().derivativeNotes.empty());
}

// A runaway loop stops at the instruction budget; the record keeps what ran, and says so.
TEST(TraceRecorder, ARunawayLoopIsKeptUpToTheBudget) {
  DebugProgram p = compileForDebug(R"(#version 330 core
in float x;
out vec4 color;
void main() {
  float y = 0.0;
  while (x > 0.0) {
    y += 1.0;
  }
  color = vec4(y);
}
)");
  ASSERT_TRUE(p.module);
  interp::StageRunner runner(p.module);
  runner.resize(4);
  runner.setInstructionBudget(2000);
  for (uint32_t i = 0; i < 4; ++i) setFloat(runner, "x", i, 1.0f);
  interp::debug::TraceRecorder recorder(p.module, 1);
  runner.setDebugHook(&recorder);
  interp::RunResult result = runner.run();
  ASSERT_FALSE(result.ok);
  Recording r = recorder.finish(result);
  EXPECT_EQ(r.lane().outcome, interp::debug::Outcome::Failed);
  EXPECT_FALSE(r.result.ok);
  std::map<uint32_t, uint32_t> counts;
  for (const auto& c : r.lane().lineCounts()) counts[c.line] = c.count;
  EXPECT_GT(counts[7], 100u);  // y += 1.0, until the budget ran out
  const int32_t y = variableIndex(r.lane().debugInfo(), "y");
  EXPECT_EQ(interp::debug::formatValue(r.lane().finalValue(y)),
            interp::debug::formatValue(*r.lane().valueAfter(y, uint32_t(r.lane().steps.size() - 1))));
}

// The vertex stage records just the one lane, with its built-in outputs.
TEST(TraceRecorder, AVertexIsOneLaneWithItsBuiltInOutputs) {
  DebugProgram p = compileForDebug(R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform float uScale;
out vec3 vColor;
void main() {
  vec3 p = aPosition * 2.0;
  gl_Position = vec4(p, 1.0);
  vColor = p;
}
)", frontend::ShaderStage::Vertex, "t.vert");
  ASSERT_TRUE(p.module);
  interp::StageRunner runner(p.module);
  runner.resize(3);
  for (uint32_t i = 0; i < 3; ++i) {
    const float pos[3] = {float(i), 1.0f, -1.0f};
    ASSERT_TRUE(runner.setInput("aPosition", i, pos));
  }
  Recording r = recordRun(p, runner, 2);
  ASSERT_EQ(r.lanes.size(), 1u);
  EXPECT_EQ(r.lane().lane, 2u);
  EXPECT_EQ(allChanges(r.lane()), (std::vector<std::string>{"p: ? -> vec3(4.0, 2.0, -2.0)",
                                                            "gl_Position: ? -> vec4(4.0, 2.0, -2.0, 1.0)",
                                                            "vColor: ? -> vec3(4.0, 2.0, -2.0)"}));
}

// Exactness by construction, lane by lane: kControlFlowShader (a loop with break and continue
// whose trip count depends on the input, a switch with fall-through, an early return from a
// function with out parameters, discard) recorded for each lane of a batch; recordRun checks
// that the record adds up to the registers and that each output's final value is what the
// batch wrote.
TEST(TraceRecorder, EveryLanesRecordEndsWithWhatTheBatchWrote) {
  DebugProgram p = compileForDebug(kControlFlowShader);
  ASSERT_TRUE(p.module);
  for (uint32_t lane = 0; lane < interp::kLanes; ++lane) {
    Recording r = recordWithX(p, lane, interp::kLanes, -5.0f, "vX");
    const int n = int(lane) - 5;
    EXPECT_EQ(r.lane().outcome, n == 13 ? interp::debug::Outcome::Discarded : interp::debug::Outcome::Returned);
    if (n == 13 || n < 0) continue;
    // The loop's break test ran for i = 0..n.
    uint32_t conditions = 0;
    for (const auto& c : r.lane().lineCounts())
      if (c.line == 8) conditions = c.count;
    EXPECT_EQ(conditions, uint32_t(n) + 1) << "lane " << lane;
  }
}

// Lanes that return early from main keep their output while the others store theirs later.
TEST(TraceRecorder, AnEarlyReturnFromMainKeepsItsOutput) {
  DebugProgram p = compileForDebug(kEarlyReturnShader);
  ASSERT_TRUE(p.module);
  Recording r = recordWithX(p, 0, 4, 3.5f, "vX");  // vX = 3.5, 4.5 return early; 5.5, 6.5 do not
  const int32_t color = variableIndex(r.lane().debugInfo(), "fragColor");
  EXPECT_EQ(interp::debug::formatValue(r.lanes[0].finalValue(color)), "vec4(1.0, 2.0, 3.0, 4.0)");
  EXPECT_EQ(interp::debug::formatValue(r.lanes[3].finalValue(color)), "vec4(6.5, 6.5, 0.0, 1.0)");
  EXPECT_EQ(stepText(r.lanes[0], uint32_t(r.lanes[0].steps.size() - 1)), "7 Return d0");
}

}  // namespace
}  // namespace pipette::test
