// `pipette debug` end to end, as a student drives it: scripted REPL sessions (--script, and
// the same commands piped to standard input) on tests/pipeline/cli/debug/loop.frag, whose
// values the tests compute on the host: breakpoints (conditional ones in a loop), stepping in,
// over and out, back and reverse-continue, history across loop iterations, the quad's lanes,
// the diagnoses, --trace, and the errors a student meets (exit 1; 2 for a bad command line).
#include <gtest/gtest.h>

#include <bit>
#include <fstream>

#include <nlohmann/json.hpp>

#include "interpreter/debug/glsl_value.hpp"
#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

constexpr const char* kLoop = "tests/pipeline/cli/debug/loop.frag --size 16x16";

// A float as the debugger prints it (GLSL's spelling: 0.5, 1.0, 0.34375).
std::string glsl(float f) {
  return interp::debug::formatScalar(interp::ScalarKind::Float, std::bit_cast<uint32_t>(f));
}

// What loop.frag computes at PNG pixel (x, y) of its 16x16 image: gl_FragCoord is the pixel's
// centre with y counted up from the bottom.
struct LoopPixel {
  float fragX, fragY;
  float sumAfter[4];  // sum after each iteration
  float shade;
};
LoopPixel loopAt(uint32_t x, uint32_t y) {
  LoopPixel p{};
  p.fragX = float(x) + 0.5f;
  p.fragY = float(16 - 1 - y) + 0.5f;
  float sum = 0.0f;
  for (int i = 0; i < 4; ++i) p.sumAfter[i] = sum += float(i) * 0.5f;
  p.shade = sum / 3.0f * (p.fragX / 16.0f);
  return p;
}

CliRun debugScript(const std::string& args, const std::string& script, const std::string& name) {
  std::string path = writeTemp(name + ".gdb", script);
  return runPipette("debug " + args + " --script " + path);
}

CliRun debugStdin(const std::string& args, const std::string& script, const std::string& name) {
  std::string path = writeTemp(name + ".in", script);
  return runPipette("debug " + args + " < " + path);
}

#define EXPECT_HAS(out, text) EXPECT_NE((out).find(text), std::string::npos) << "no '" << (text) << "' in:\n" << (out)

TEST(DebugCommand, IntroducesThePixelAndItsFragments) {
  CliRun r = debugScript(std::string(kLoop) + " --pixel 5,3", "quit\n", "intro");
  ASSERT_EQ(r.status, 0) << r.out;
  LoopPixel p = loopAt(5, 3);
  EXPECT_HAS(r.out, "pixel 5,3 of the 16x16 image");
  EXPECT_HAS(r.out, "gl_FragCoord.xy = vec2(" + glsl(p.fragX) + ", " + glsl(p.fragY) + ")");
  EXPECT_HAS(r.out, "1 fragment reached it");
  EXPECT_HAS(r.out, "passed, wrote the final colour");
  EXPECT_HAS(r.out, "debugging fragment 0 (the one you see)");
  EXPECT_HAS(r.out, "main() at ");
  EXPECT_EQ(r.out.find("(pipette)"), std::string::npos) << "a script prints no prompt:\n" << r.out;
}

TEST(DebugCommand, ConditionalBreakpointInALoop) {
  CliRun r = debugScript(std::string(kLoop) + " --pixel 5,3", "break 14 if i == 2\ncontinue\nprint i\nprint sum\n",
                         "conditional");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_HAS(r.out, "Breakpoint 1 at ");
  EXPECT_HAS(r.out, ":14 if i == 2");
  EXPECT_HAS(r.out, "Breakpoint 1, main() at ");
  EXPECT_HAS(r.out, "=> 14      sum += weight(float(i));");
  EXPECT_HAS(r.out, "i = 2\n");
  EXPECT_HAS(r.out, "sum = " + glsl(loopAt(5, 3).sumAfter[1]) + "\n");
}

TEST(DebugCommand, HistoryOfALoopAccumulator) {
  CliRun r = debugScript(std::string(kLoop) + " --pixel 5,3", "history sum\n", "history");
  ASSERT_EQ(r.status, 0) << r.out;
  LoopPixel p = loopAt(5, 3);
  EXPECT_HAS(r.out, "sum took 5 values");
  size_t at = r.out.find("sum = 0.0");  // line 12's initial value
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NE(r.out.rfind(":12", at), std::string::npos) << r.out;
  for (float v : p.sumAfter) {  // then each iteration's, in order, at line 14
    size_t next = r.out.find("sum = " + glsl(v) + "\n", at + 1);
    ASSERT_NE(next, std::string::npos) << glsl(v) << " after offset " << at << " in:\n" << r.out;
    EXPECT_NE(r.out.substr(at, next - at).find(":14"), std::string::npos) << r.out;
    at = next;
  }
}

TEST(DebugCommand, BackAndReverseContinue) {
  LoopPixel p = loopAt(5, 3);
  CliRun r = debugScript(std::string(kLoop) + " --pixel 5,3",
                         "break 18\n"
                         "continue\n"
                         "print shade\n"
                         "back\n"
                         "continue\n"
                         "continue\n"
                         "print fragColor\n"
                         "break 14 if i == 3\n"
                         "reverse-continue\n"
                         "reverse-continue\n"
                         "print i\n"
                         "print sum\n"
                         "run\n",
                         "reverse");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_HAS(r.out, "Breakpoint 1, main() at ");
  EXPECT_HAS(r.out, "shade = " + glsl(p.shade) + "\n");
  EXPECT_HAS(r.out, "=> 17    float shade");  // back from 18
  EXPECT_HAS(r.out, "the invocation has ended (returned)");
  EXPECT_HAS(r.out, "fragColor = vec4(" + glsl(p.shade) + ", 0.25, " + glsl(p.fragY / 16.0f) + ", 1.0)");
  // Backwards from the end: line 18 first, then the last time line 14 ran with i == 3.
  size_t second = r.out.find("Breakpoint 2 at ");
  ASSERT_NE(second, std::string::npos) << r.out;
  size_t back18 = r.out.find("Breakpoint 1, main() at ", second);
  size_t back14 = r.out.find("Breakpoint 2, main() at ", second);
  ASSERT_NE(back18, std::string::npos) << r.out;
  ASSERT_NE(back14, std::string::npos) << r.out;
  EXPECT_LT(back18, back14);
  EXPECT_HAS(r.out.substr(back14), "i = 3\n");
  EXPECT_HAS(r.out.substr(back14), "sum = " + glsl(p.sumAfter[2]) + "\n");
}

TEST(DebugCommand, StepIntoACallFinishAndBacktrace) {
  CliRun r = debugScript(std::string(kLoop) + " --pixel 5,3",
                         "break 7\ncontinue\nbt\ninfo locals\nfinish\nbt\n", "finish");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_HAS(r.out, "Breakpoint 1, weight() at ");
  EXPECT_HAS(r.out, "#0  weight() at ");
  EXPECT_HAS(r.out, "#1  main() at ");
  EXPECT_HAS(r.out, "float k = 0.0\n");
  size_t finished = r.out.rfind("#0  main() at ");
  ASSERT_NE(finished, std::string::npos) << "after finish, main is the innermost frame:\n" << r.out;
  EXPECT_HAS(r.out.substr(finished), ":14\n");
}

TEST(DebugCommand, StdinSessionPrintsWhatTheScriptPrints) {
  const std::string commands = "break 14 if i == 1\nc\np sum\nn\nn\ns\ninfo locals\nhistory i\nlist\nlist\nq\n";
  CliRun script = debugScript(std::string(kLoop) + " --pixel 5,3", commands, "same");
  CliRun piped = debugStdin(std::string(kLoop) + " --pixel 5,3", commands, "same");
  ASSERT_EQ(script.status, 0) << script.out;
  EXPECT_EQ(piped.status, 0) << piped.out;
  EXPECT_EQ(script.out, piped.out);
  EXPECT_HAS(piped.out, "sum = " + glsl(loopAt(5, 3).sumAfter[0]) + "\n");
}

TEST(DebugCommand, QuadLanesAndSwitchingLane) {
  // Pixel 5,3 is window (5, 12): its quad starts at (4, 12); lanes 0 1 / 2 3, so it is lane 1.
  CliRun r = debugScript(std::string(kLoop) + " --pixel 5,3", "lane\ninfo quad\nlane 0\nprint gl_FragCoord.xy\n", "quad");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_HAS(r.out, "following lane 1 of 4");
  EXPECT_HAS(r.out, "=>    1  vec2(5.5, 12.5)");
  EXPECT_HAS(r.out, "      0  vec2(4.5, 12.5)");
  EXPECT_HAS(r.out, "      3  vec2(5.5, 13.5)");
  EXPECT_HAS(r.out, "now following lane 0");
  EXPECT_HAS(r.out, "gl_FragCoord.xy = vec2(4.5, 12.5)");
}

TEST(DebugCommand, DiagnosesNanAndUnsetReads) {
  CliRun r = debugScript("tests/pipeline/cli/debug/nan.frag --size 8x8 --pixel 2,2", "info nan\ninfo unset\ninfo counts\n",
                         "nan");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_HAS(r.out, "nan.frag:8: normalize(zero) made vec3(nan, nan, nan) from zero = vec3(0.0, 0.0, 0.0)");
  EXPECT_HAS(r.out, "nan.frag:10: unset");
  EXPECT_HAS(r.out, "times each line ran");
}

TEST(DebugCommand, ScriptMistakesAreNamedAndFailTheRun) {
  CliRun r = debugScript(std::string(kLoop) + " --pixel 5,3", "stpe\nprint nosuch\nbreak 99\ninfo locls\n", "mistakes");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_HAS(r.out, "unknown command 'stpe'; did you mean 'step'?");
  EXPECT_HAS(r.out, "nosuch");
  EXPECT_HAS(r.out, "no breakpoint set");
  EXPECT_HAS(r.out, "did you mean 'locals'?");
}

TEST(DebugCommand, PixelsThatCannotBeDebugged) {
  CliRun outside = runPipette("debug " + std::string(kLoop) + " --pixel 16,3 --script /dev/null");
  EXPECT_EQ(outside.status, 1) << outside.out;
  EXPECT_HAS(outside.out, "16x16");
  // The sphere leaves the corner to the background.
  CliRun empty = runPipette("debug shaders/examples/phong.vert shaders/examples/phong.frag --size 64x64 --pixel 0,0 --script /dev/null");
  EXPECT_EQ(empty.status, 1) << empty.out;
  EXPECT_HAS(empty.out, "no fragment reached pixel 0,0");
  EXPECT_HAS(empty.out, "background");
}

TEST(DebugCommand, CommandLineMistakesExitTwo) {
  expectUsageError("debug " + std::string(kLoop), "--pixel X,Y");
  expectUsageError("debug " + std::string(kLoop) + " --pixel 5", "--pixel takes X,Y");
  expectUsageError("debug " + std::string(kLoop) + " --pixel 5,3 --vertex 0", "not both");
}

TEST(DebugCommand, CompileErrorsNameFileLineAndColumn) {
  CliRun r = runPipette("debug tests/pipeline/cli/debug/broken.frag --pixel 1,1 --script /dev/null");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_HAS(r.out, "broken.frag:5:39: error: missing ';'");
}

TEST(DebugCommand, TraceHoldsTheOutputsTheRendererWrote) {
  std::string path = tempPath("loop_trace.json");
  CliRun r = runPipette("debug " + std::string(kLoop) + " --pixel 5,3 --trace " + path);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_HAS(r.out, "wrote " + path);
  nlohmann::json trace = nlohmann::json::parse(std::ifstream(path));
  LoopPixel p = loopAt(5, 3);
  EXPECT_EQ(trace["stage"], "fragment");
  const nlohmann::json& color = trace["outputs"]["fragColor"];
  ASSERT_TRUE(color.is_array()) << trace["outputs"].dump();
  EXPECT_EQ(color[0].get<float>(), p.shade);
  EXPECT_EQ(color[2].get<float>(), p.fragY / 16.0f);
}

}  // namespace
}  // namespace pipette::cli::test
