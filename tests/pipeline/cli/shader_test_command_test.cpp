// `pipette shader-test` as an instructor runs it: a failed file names itself once, with every
// failed probe in the file's form under it; a malformed line is an error naming file and line
// once; a file that checks nothing fails (passes with --allow-unchecked); the docs' example passes.
#include <gtest/gtest.h>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

const std::string kTest =
    "[require]\nGLSL >= 1.30\n\n[vertex shader passthrough]\n\n[fragment shader]\n#version 130\n"
    "uniform vec4 tint;\nout vec4 color;\nvoid main() { color = tint; }\n\n[test]\n";

size_t occurrences(const std::string& text, const std::string& word) {
  size_t n = 0;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(ShaderTestCommand, FailedProbesNameTheFileOnce) {
  std::string path = writeTemp("probes.shader_test", kTest + "uniform vec4 tint 0 1 0 1\ndraw rect -1 -1 2 2\n"
                                                            "probe rgba 5 5 1 0 0 1\nprobe rect rgb 0 0 2 2 1 0 0\n");
  CliRun r = runPipette("shader-test " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "fail: " + path + "\n"
                   "    line 15: probe at (5, 5): expected (1, 0, 0, 1), observed (0, 1, 0, 1)\n"
                   "    line 16: probe at (0, 0): expected (1, 0, 0), observed (0, 1, 0)\n"
                   "0 passed, 1 failed, 0 skipped\n");
}

TEST(ShaderTestCommand, MalformedUniformLineIsAnErrorNamingFileAndLineOnce) {
  std::string path = writeTemp("few.shader_test", kTest + "uniform vec4 tint 0 1 0\ndraw rect -1 -1 2 2\n");
  CliRun r = runPipette("shader-test " + path);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("error: " + path + ":13: uniform vec4 tint takes 4 values, and the line gives 3\n"), std::string::npos)
      << r.out;
  EXPECT_EQ(occurrences(r.out, path), 1u) << r.out;
}

TEST(ShaderTestCommand, EmptyAndUncheckedFilesFail) {
  std::string empty = writeTemp("empty.shader_test", "");
  CliRun e = runPipette("shader-test " + empty);
  EXPECT_EQ(e.status, 1);
  EXPECT_NE(e.out.find("error: " + empty + ": nothing to run"), std::string::npos) << e.out;
  std::string unchecked = writeTemp("unchecked.shader_test", kTest + "uniform vec4 tint 0 1 0 1\ndraw rect -1 -1 2 2\n");
  CliRun u = runPipette("shader-test " + unchecked);
  EXPECT_EQ(u.status, 1);
  EXPECT_NE(u.out.find("error: " + unchecked + ": nothing in [test] checks the result"), std::string::npos) << u.out;
  CliRun piglit = runPipette("shader-test --allow-unchecked " + unchecked);
  EXPECT_EQ(piglit.status, 0);
  EXPECT_NE(piglit.out.find("pass: " + unchecked + "\n    warning: nothing in [test] checks the result"),
            std::string::npos)
      << piglit.out;
}

TEST(ShaderTestCommand, WorkedExampleOfTheDocsPasses) {
  CliRun r = runPipette("shader-test shaders/examples/blinn_phong_sphere.shader_test");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "1 passed, 0 failed, 0 skipped\n");
}

}  // namespace
}  // namespace pipette::cli::test
