// The .shader_test format, tightened (issue #12 item 6): uniform lines with the wrong number of
// values, [vertex|fragment shader file] sections, probe failures in one form, and files that run
// or check nothing. Each through the runner as `pipette shader-test` runs it.
#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::shader_test {
namespace {

std::string casePath(const std::string& name) {
  return std::string(PIPETTE_SOURCE_DIR) + "/tests/pipeline/shader_test/cases/" + name;
}

const std::string kGreenTest =
    "[require]\nGLSL >= 1.30\n\n[vertex shader passthrough]\n\n[fragment shader]\n#version 130\n"
    "uniform vec4 tint;\nout vec4 color;\nvoid main() { color = tint; }\n\n[test]\n";

TEST(ShaderTestFormat, UniformLineWithTooFewOrTooManyValuesIsAnErrorWithItsLine) {
  TestResult few = runShaderTestText("few.shader_test", kGreenTest + "uniform vec4 tint 0 1 0\ndraw rect -1 -1 2 2\n");
  EXPECT_EQ(few.status, TestStatus::Error);
  EXPECT_EQ(few.message, "few.shader_test:13: error: uniform vec4 tint takes 4 values, and the line gives 3");
  TestResult many = runShaderTestText("many.shader_test", kGreenTest + "uniform vec4 tint 0 1 0 1 1\n");
  EXPECT_EQ(many.status, TestStatus::Error);
  EXPECT_EQ(many.message, "many.shader_test:13: error: uniform vec4 tint takes 4 values, and the line gives 5");
  TestResult matrix = runShaderTestText("m.shader_test", kGreenTest + "uniform mat2x3 m 1 2 3 4 5\n");
  EXPECT_NE(matrix.message.find("uniform mat2x3 m takes 6 values, and the line gives 5"), std::string::npos) << matrix.message;
  // The right count (a trailing comment is no value) passes.
  TestResult right = runShaderTestText(
      "ok.shader_test", kGreenTest + "uniform vec4 tint 0 1 0 1 # green\ndraw rect -1 -1 2 2\nprobe all rgba 0 1 0 1\n");
  EXPECT_EQ(right.status, TestStatus::Pass) << right.message;
}

// piglit's own files (suiteA has two) give a vec4 three values and pass under shader_runner:
// with piglit's leniency the line is taken, the missing component 0, with a warning.
TEST(ShaderTestFormat, PiglitLeniencyTakesAShortUniformLineWithAWarning) {
  RunOptions lenient;
  lenient.allowUnchecked = true;
  TestResult r = runShaderTestText("few.shader_test", kGreenTest + "uniform vec4 tint 0 1 0\ndraw rect -1 -1 2 2\nprobe all rgba 0 1 0 0\n",
                                   lenient);
  EXPECT_EQ(r.status, TestStatus::Pass) << r.message;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "line 13: uniform vec4 tint takes 4 values, and the line gives 3 (as piglit does, a missing "
                           "component is 0 and an extra one is ignored)");
}

TEST(ShaderTestFormat, ShaderFileSectionsLoadTheFileBesideTheTest) {
  TestResult r = runShaderTestFile(casePath("shader-files/uses-files.shader_test"));
  EXPECT_EQ(r.status, TestStatus::Pass) << r.message << r.diagnostics;
  // A compile error in it names that file and its own line (the missing ';' of line 5).
  TestResult broken = runShaderTestFile(casePath("shader-files/broken-file.shader_test"));
  EXPECT_EQ(broken.status, TestStatus::Error);
  EXPECT_NE(broken.message.find("shader-files/broken.frag:"), std::string::npos) << broken.message;
  EXPECT_EQ(broken.message.find("broken-file.shader_test:"), std::string::npos) << broken.message;
}

TEST(ShaderTestFormat, ShaderFileThatCannotBeReadIsAnErrorWithItsLine) {
  const std::string dir = casePath("shader-files/");
  TestResult missing = runShaderTestText(dir + "t.shader_test", "[vertex shader passthrough]\n[fragment shader file]\n"
                                                               "\nno-such.frag\n[test]\nprobe all rgba 0 1 0 1\n");
  EXPECT_EQ(missing.status, TestStatus::Error);
  EXPECT_NE(missing.message.find("t.shader_test:4: error: cannot read the shader file"), std::string::npos) << missing.message;
  TestResult none = runShaderTestText(dir + "t.shader_test", "[fragment shader file]\n[test]\nprobe all rgba 0 1 0 1\n");
  EXPECT_NE(none.message.find("t.shader_test:1: error: [fragment shader file] names no file"), std::string::npos)
      << none.message;
  TestResult outside = runShaderTestText(dir + "t.shader_test", "[vertex shader file]\n../../CMakeLists.txt\n");
  EXPECT_EQ(outside.status, TestStatus::Error);
  EXPECT_NE(outside.message.find("t.shader_test:2: error: the shader file '../../CMakeLists.txt' must be a path inside"),
            std::string::npos)
      << outside.message;
}

TEST(ShaderTestFormat, EmptyFileAndOneThatChecksNothingAreErrors) {
  for (const char* text : {"", "# only a comment\n", "[require]\nGLSL >= 1.10\n"}) {
    TestResult r = runShaderTestText("empty.shader_test", text);
    EXPECT_EQ(r.status, TestStatus::Error) << text;
    EXPECT_NE(r.message.find("nothing to run"), std::string::npos) << r.message;
  }
  // A file that draws but checks nothing is an error; with piglit's semantics, a pass and a warning.
  const std::string drawsOnly = kGreenTest + "uniform vec4 tint 0 1 0 1\ndraw rect -1 -1 2 2\n";
  TestResult unchecked = runShaderTestText("draws.shader_test", drawsOnly);
  EXPECT_EQ(unchecked.status, TestStatus::Error);
  EXPECT_NE(unchecked.message.find("nothing in [test] checks the result"), std::string::npos) << unchecked.message;
  RunOptions piglit;
  piglit.allowUnchecked = true;
  TestResult allowed = runShaderTestText("draws.shader_test", drawsOnly, piglit);
  EXPECT_EQ(allowed.status, TestStatus::Pass) << allowed.message;
  ASSERT_EQ(allowed.warnings.size(), 1u);
  EXPECT_NE(allowed.warnings[0].find("nothing in [test] checks the result"), std::string::npos);
  TestResult checked = runShaderTestText("link.shader_test", kGreenTest + "link success\n");
  EXPECT_TRUE(checked.warnings.empty());
}

TEST(ShaderTestFormat, ProbeFailuresUseTheFilesFormForEveryKindOfProbe) {
  const std::string test = kGreenTest + "uniform vec4 tint 0 1 0 1\ndraw rect -1 -1 2 2\n"
                                        "probe rgba 5 5 1 0 0 1\nprobe rect rgb 0 0 2 2 1 0 0\nprobe all rgba 0.5 0.5 0 1\n";
  TestResult r = runShaderTestText("probes.shader_test", test);
  ASSERT_EQ(r.status, TestStatus::Fail);
  ASSERT_EQ(r.failures.size(), 3u);
  EXPECT_EQ(r.failures[0], "line 15: probe at (5, 5): expected (1, 0, 0, 1), observed (0, 1, 0, 1)");
  EXPECT_EQ(r.failures[1], "line 16: probe at (0, 0): expected (1, 0, 0), observed (0, 1, 0)");
  EXPECT_EQ(r.failures[2], "line 17: probe at (0, 0): expected (0.5, 0.5, 0, 1), observed (0, 1, 0, 1)");
  for (const std::string& f : r.failures) EXPECT_EQ(f.find("probes.shader_test"), std::string::npos) << f;
}

TEST(ShaderTestFormat, TheDocsWorkedExamplePasses) {
  TestResult r = runShaderTestFile(std::string(PIPETTE_SOURCE_DIR) + "/shaders/examples/blinn_phong_sphere.shader_test");
  EXPECT_EQ(r.status, TestStatus::Pass) << r.message << "\n" << r.diagnostics;
  EXPECT_TRUE(r.warnings.empty());
}

}  // namespace
}  // namespace pipette::shader_test
