// The runner on hand-written .shader_test files whose results are known (cases/), on piglit's
// semantics written inline (probe tolerances, relative probes, #version insertion, diagnostics
// on file lines), and the expectations comparison used by the conformance test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/shader_test/expectations.hpp"
#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::shader_test {
namespace {

std::string casePath(const std::string& name) {
  return std::string(PIPETTE_SOURCE_DIR) + "/tests/pipeline/shader_test/cases/" + name + ".shader_test";
}

TEST(ShaderTestRunner, PassingFilePasses) {
  TestResult r = runShaderTestFile(casePath("pass-green"));
  EXPECT_EQ(r.status, TestStatus::Pass) << r.message;
  EXPECT_TRUE(r.failures.empty());
}

TEST(ShaderTestRunner, FailedProbeNamesItsLineExpectedAndObserved) {
  TestResult r = runShaderTestFile(casePath("fail-probe"));
  ASSERT_EQ(r.status, TestStatus::Fail);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0], "line 21: probe at (5, 5) expected 1 0 0 1, observed 0 1 0 1");
}

TEST(ShaderTestRunner, UnmetRequirementSkipsWithTheReason) {
  TestResult r = runShaderTestFile(casePath("skip-extension"));
  EXPECT_EQ(r.status, TestStatus::Skip);
  EXPECT_NE(r.message.find("GL_ARB_pipette_imaginary"), std::string::npos) << r.message;
}

TEST(ShaderTestRunner, EsAboveThreeZeroSkipsWithItsReason) {
  TestResult r = runShaderTestFile(casePath("skip-es-3.1"));
  EXPECT_EQ(r.status, TestStatus::Skip);
  EXPECT_NE(r.message.find("requires OpenGL ES >= 3.1; Pipette offers OpenGL ES 3.0"), std::string::npos) << r.message;
}

TEST(ShaderTestRunner, CompileErrorIsAnErrorOnTheFileLine) {
  TestResult r = runShaderTestFile(casePath("compile-error"));
  EXPECT_EQ(r.status, TestStatus::Error);
  EXPECT_NE(r.message.find("compile-error.shader_test:12:"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("undeclared_name"), std::string::npos) << r.message;
}

TEST(ShaderTestRunner, UnknownCommandIsAnErrorNamingItsLine) {
  TestResult r = runShaderTestFile(casePath("unknown-command"));
  EXPECT_EQ(r.status, TestStatus::Error);
  EXPECT_NE(r.message.find(":14:"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("frobnicate"), std::string::npos) << r.message;
}

TEST(ShaderTestRunner, FixedFunctionStateTexturesAndClipPlanes) {
  TestResult r = runShaderTestFile(casePath("legacy-state"));
  EXPECT_EQ(r.status, TestStatus::Pass) << r.message;
}

TEST(ShaderTestRunner, VertexDataFlatShadingAndWindowSize) {
  RunOptions options;
  options.keepFramebuffer = true;
  TestResult r = runShaderTestFile(casePath("vertex-data-flat"), options);
  EXPECT_EQ(r.status, TestStatus::Pass) << r.message;
  ASSERT_TRUE(r.framebuffer);
  EXPECT_EQ(r.framebuffer->width(), 64u);
  EXPECT_EQ(r.framebuffer->height(), 32u);
}

// Every hand-written case whose first line says "# Passes" passes.
TEST(ShaderTestRunner, EveryCaseMarkedPassingPasses) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PIPETTE_SOURCE_DIR) + "/tests/pipeline/shader_test/cases")) {
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    if (first.rfind("# Passes", 0) != 0) continue;
    ++checked;
    TestResult r = runShaderTestFile(entry.path().string());
    EXPECT_EQ(r.status, TestStatus::Pass) << entry.path() << ": " << r.message;
  }
  EXPECT_GE(checked, 5);
}

// Single-pixel probes compare floats with tolerance 0.01: 0.5 is stored as 128/255 = 0.50196.
TEST(ShaderTestRunner, PixelProbeToleranceIsPiglits) {
  const std::string base = R"([require]
GLSL >= 1.10
[vertex shader passthrough]
[fragment shader]
void main() { gl_FragColor = vec4(0.5); }
[test]
draw rect -1 -1 2 2
)";
  EXPECT_EQ(runShaderTestText("t", base + "probe rgba 0 0 0.495 0.495 0.495 0.495\n").status, TestStatus::Pass);
  EXPECT_EQ(runShaderTestText("t", base + "probe rgba 0 0 0.49 0.5 0.5 0.5\n").status, TestStatus::Fail);
  EXPECT_EQ(runShaderTestText("t", base + "tolerance 0.02 0.02 0.02 0.02\nprobe rgba 0 0 0.49 0.5 0.5 0.5\n").status,
            TestStatus::Pass);
  // Rect probes compare bytes: expected 0.5 -> 127 (truncated), tolerance ceil(2.55) = 3.
  EXPECT_EQ(runShaderTestText("t", base + "probe all rgba 0.5 0.5 0.5 0.5\n").status, TestStatus::Pass);
  EXPECT_EQ(runShaderTestText("t", base + "probe all rgba 0.49 0.5 0.5 0.5\n").status, TestStatus::Fail);
}

TEST(ShaderTestRunner, VersionComesFromTheRequirementWhenTheSourceHasNone) {
  // `in`/`out` are GLSL 1.30 keywords: without the inserted #version 130 this would not compile.
  TestResult r = runShaderTestText("t", R"([require]
GLSL >= 1.30
[vertex shader]
in vec4 piglit_vertex;
out float v;
void main() { gl_Position = piglit_vertex; v = 1.0; }
[fragment shader]
in float v;
void main() { gl_FragColor = vec4(0.0, v, 0.0, 1.0); }
[test]
draw rect -1 -1 2 2
probe all rgba 0.0 1.0 0.0 1.0
)");
  EXPECT_EQ(r.status, TestStatus::Pass) << r.message << r.diagnostics;
}

TEST(ShaderTestRunner, RuntimeBudgetIsAnErrorNotAHang) {
  RunOptions options;
  options.instructionBudget = 10000;
  TestResult r = runShaderTestText("t", R"([require]
GLSL >= 1.10
[vertex shader passthrough]
[fragment shader]
uniform int n;
void main() { float x = 0.0; for (int i = 0; i < n; ++i) x += 1.0; gl_FragColor = vec4(x); }
[test]
uniform int n 100000000
draw rect -1 -1 2 2
)", options);
  EXPECT_EQ(r.status, TestStatus::Error);
  EXPECT_FALSE(r.failures.empty());
}

TEST(ShaderTestRunner, MissingUniformFailsAsInShaderRunner) {
  TestResult r = runShaderTestText("t", R"([require]
GLSL >= 1.10
[vertex shader passthrough]
[fragment shader]
void main() { gl_FragColor = vec4(1.0); }
[test]
uniform float nothing 1.0
)");
  EXPECT_EQ(r.status, TestStatus::Fail);
  EXPECT_NE(r.message.find("nothing"), std::string::npos) << r.message;
}

TEST(Expectations, UnexpectedFailuresAndPassesAreBothReported) {
  const std::string path = ::testing::TempDir() + "/expectations.txt";
  std::ofstream(path) << "# comment\na.shader_test\tfail\tknown bug\nb.shader_test\tskip\tno extension\n";
  std::string error;
  std::optional<Expectations> e = readExpectations(path, &error);
  ASSERT_TRUE(e) << error;
  std::vector<TestResult> results(3);
  results[0].status = TestStatus::Pass;   // a: listed as fail -> unexpected pass
  results[1].status = TestStatus::Skip;   // b: as expected
  results[2].status = TestStatus::Error;  // c: not listed -> unexpected error
  std::vector<std::string> u = compareWithExpectations(*e, {"a.shader_test", "b.shader_test", "c.shader_test"}, results);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].rfind("unexpected pass: a.shader_test", 0), 0u) << u[0];
  EXPECT_EQ(u[1].rfind("unexpected error: c.shader_test", 0), 0u) << u[1];
}

TEST(Expectations, EveryLineNeedsAReason) {
  const std::string path = ::testing::TempDir() + "/bad-expectations.txt";
  std::ofstream(path) << "a.shader_test\tfail\t\n";
  std::string error;
  EXPECT_FALSE(readExpectations(path, &error));
  EXPECT_NE(error.find("reason"), std::string::npos);
}

}  // namespace
}  // namespace pipette::shader_test
