// DebugSession over real captures: stepping forwards and backwards over the same steps,
// conditional breakpoints both ways, gdb's breakpoint moving, history across loop iterations,
// stepping over and out of calls, the quad's lanes, and Shadertoy's shifted lines.
#include "debugger_fixture.hpp"

namespace pipette::debugger::testing {
namespace {

const std::string kLoop =
    "#version 330 core\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  float acc = 0.0;\n"
    "  for (int i = 0; i < 10; ++i) {\n"
    "    acc += float(i) * 0.5;\n"
    "  }\n"
    "\n"
    "  fragColor = vec4(acc / 32.0, 0.0, 0.0, 1.0);\n"
    "}\n";

DebugSession loopSession() { return DebugSession(capturePixel(fragmentScene(kLoop), 5, 5)); }

float asFloat(const interp::debug::Evaluation& e) {
  EXPECT_TRUE(e.ok) << e.error;
  return e.ok ? std::bit_cast<float>(e.value.words.at(0)) : NAN;
}

TEST(DebugSession, StepsForwardAndBackOverTheSameSteps) {
  DebugSession s = loopSession();
  EXPECT_EQ(s.location().function, "main");
  std::vector<uint32_t> forward;
  while (!s.atEnd()) {
    forward.push_back(s.location().line);
    s.stepIn();
  }
  ASSERT_GT(forward.size(), 20u);  // ten iterations of line 6 alone
  EXPECT_EQ(std::count(forward.begin(), forward.end(), 6u), 10);
  std::vector<uint32_t> backward;
  StopEvent e;
  do {
    e = s.stepBack();
    backward.push_back(s.location().line);
  } while (e.reason != StopReason::Start);
  std::reverse(backward.begin(), backward.end());
  EXPECT_EQ(backward, forward);
  EXPECT_EQ(s.location().text, s.sourceLines(s.location().file).at(s.location().line - 1));
}

TEST(DebugSession, ConditionalBreakpointBothWays) {
  DebugSession s = loopSession();
  Breakpoint b = s.addBreakpoint("6", "i == 3");
  ASSERT_TRUE(b.bound) << b.message;
  EXPECT_EQ(b.hits, 10u);
  StopEvent e = s.continueForward();
  ASSERT_EQ(e.reason, StopReason::Breakpoint) << e.conditionError;
  EXPECT_EQ(e.breakpoints, std::vector<uint32_t>{b.id});
  EXPECT_EQ(s.location().line, 6u);
  EXPECT_FLOAT_EQ(asFloat(s.evaluate("acc")), 0.0f + 0.5f + 1.0f);  // before this iteration's add
  const uint32_t hit = s.step();
  EXPECT_EQ(s.continueForward().reason, StopReason::End);
  EXPECT_EQ(s.reverseContinue().reason, StopReason::Breakpoint);
  EXPECT_EQ(s.step(), hit);
  EXPECT_EQ(s.reverseContinue().reason, StopReason::Start);
  EXPECT_EQ(s.step(), 0u);
}

TEST(DebugSession, BreakpointMovesToTheNextLineWithCode) {
  DebugSession s = loopSession();
  Breakpoint b = s.addBreakpoint("zoo.frag:8");  // the empty line
  ASSERT_TRUE(b.bound) << b.message;
  EXPECT_EQ(b.line, 9u);
  EXPECT_EQ(s.continueForward().reason, StopReason::Breakpoint);
  EXPECT_EQ(s.location().line, 9u);
  EXPECT_FALSE(s.addBreakpoint("nofile.frag:3").bound);
  EXPECT_FALSE(s.addBreakpoint("x").bound);
  EXPECT_TRUE(s.deleteBreakpoint(b.id));
  EXPECT_FALSE(s.deleteBreakpoint(b.id));
}

TEST(DebugSession, HistoryAcrossLoopIterations) {
  DebugSession s = loopSession();
  std::string error;
  std::vector<HistoryItem> h = s.history("acc", &error);
  ASSERT_EQ(h.size(), 11u) << error;  // the initialisation and ten additions
  float acc = 0.0f;
  for (uint32_t k = 1; k < h.size(); ++k) {
    acc += float(k - 1) * 0.5f;
    EXPECT_EQ(h[k].line, 6u);
    EXPECT_EQ(h[k].iteration, k);
    EXPECT_FLOAT_EQ(std::bit_cast<float>(h[k].value.words[0]), acc);
  }
  EXPECT_TRUE(s.history("nothing", &error).empty());
  EXPECT_FALSE(error.empty());
}

TEST(DebugSession, StepOverAndOutOfCalls) {
  const std::string fs =
      "#version 330 core\n"
      "out vec4 fragColor;\n"
      "float square(float x) {\n"
      "  float y = x * x;\n"
      "  return y;\n"
      "}\n"
      "void main() {\n"
      "  float a = square(gl_FragCoord.x);\n"
      "  float b = a + 1.0;\n"
      "  fragColor = vec4(b / 300.0);\n"
      "}\n";
  DebugSession s(capturePixel(fragmentScene(fs), 3, 3));
  ASSERT_TRUE(s.addBreakpoint("8").bound);
  ASSERT_EQ(s.continueForward().reason, StopReason::Breakpoint);
  DebugSession over = s;
  over.stepOver();
  EXPECT_EQ(over.location().depth, 0u);
  EXPECT_GE(over.location().line, 8u);
  while (s.location().function != "square") s.stepIn();
  EXPECT_EQ(s.backtrace().size(), 2u);
  EXPECT_EQ(s.backtrace()[1].function, "main");
  EXPECT_EQ(s.backtrace()[1].line, 8u);
  s.stepOut();
  EXPECT_EQ(s.location().function, "main");
  while (s.location().line != 9) s.stepIn();
  EXPECT_FLOAT_EQ(asFloat(s.evaluate("a")), 3.5f * 3.5f);
  bool sawLocal = false;
  for (const NamedValue& v : s.scope(ScopeKind::Locals)) sawLocal |= v.name == "a";
  EXPECT_TRUE(sawLocal);
}

TEST(DebugSession, LanesOfTheQuad) {
  DebugSession s = loopSession();
  ASSERT_EQ(s.laneCount(), 4u);
  std::vector<QuadLaneInfo> q = s.quad();
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(std::count_if(q.begin(), q.end(), [](const QuadLaneInfo& l) { return l.current; }), 1);
  // Pixel (5, 5) of a 16x16 image is window (5, 10): lane 1 of its quad.
  EXPECT_TRUE(q[1].current);
  EXPECT_EQ(q[0].fragCoord.x, 4.5f);
  std::string error;
  while (s.location().line != 6) s.stepIn();
  const uint32_t before = s.step();
  ASSERT_TRUE(s.selectLane(0, &error)) << error;
  EXPECT_EQ(s.lane(), 0u);
  EXPECT_EQ(s.recording().lane % 4, 0u);  // the quad's lower-left pixel
  EXPECT_TRUE(s.quad()[0].current);
  EXPECT_EQ(s.location().line, 6u);  // the lanes run together: the same statement
  EXPECT_EQ(s.step(), before);
  EXPECT_FLOAT_EQ(asFloat(s.evaluate("acc")), 0.0f);
  EXPECT_FALSE(s.selectLane(7, &error));
}

TEST(DebugSession, ShadertoyLinesAreTheStudents) {
  const std::string fs =
      "// a Shadertoy shader\n"
      "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
      "  vec2 uv = fragCoord / iResolution.xy;\n"
      "  fragColor = vec4(uv, 0.5, 1.0);\n"
      "}\n";
  DebugSession s(capturePixel(fragmentScene(fs, 16, 16, "toy.frag"), 2, 2));
  Breakpoint b = s.addBreakpoint("3");
  ASSERT_TRUE(b.bound) << b.message;
  EXPECT_EQ(b.line, 3u);
  ASSERT_EQ(s.continueForward().reason, StopReason::Breakpoint);
  EXPECT_EQ(s.location().line, 3u);
  EXPECT_EQ(s.location().text, "  vec2 uv = fragCoord / iResolution.xy;");
  EXPECT_EQ(s.sourceLines(s.location().file).size(), 5u);
}

}  // namespace
}  // namespace pipette::debugger::testing
