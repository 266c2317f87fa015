// `pipette compile` end to end: exit codes, diagnostics on stderr, --disasm, --reflect,
// --stage, link errors across two files, unreadable files.
#include <gtest/gtest.h>

#include <string>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

CliRun run(const std::string& args, bool stderrOnly = false) { return runPipette("compile " + args, stderrOnly); }

TEST(CompileCommand, GoodPairSaysOk) {
  CliRun r = run("shaders/examples/phong.vert shaders/examples/phong.frag");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "ok\n");
}

TEST(CompileCommand, ErrorsGoToStderrWithExit1) {
  std::string path = writeTemp("bad.frag", "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec3(1.0);\n}\n");
  CliRun r = run(path, true);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad.frag:4:5: error: '=': cannot convert from 'vec3' to 'vec4'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  c = vec3(1.0);\n    ^\n"), std::string::npos) << r.out;
}

TEST(CompileCommand, LinkErrorNamesBothFiles) {
  std::string vs = writeTemp("link.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
  std::string fs = writeTemp("link.frag", "#version 330 core\nin vec3 vColor;\nout vec4 c;\nvoid main() { c = vec4(vColor, 1.0); }\n");
  CliRun r = run(vs + " " + fs);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("link.frag:2:9: error: 'vColor' is not written by the vertex shader"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("link.vert:2:6: note:"), std::string::npos) << r.out;
}

TEST(CompileCommand, DisasmAndReflect) {
  CliRun d = run("shaders/examples/lambert.frag --disasm");
  EXPECT_EQ(d.status, 0);
  EXPECT_NE(d.out.find("OpEntryPoint Fragment %main \"main\""), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("OpLine"), std::string::npos);
  CliRun r = run("shaders/examples/lambert.vert shaders/examples/lambert.frag --reflect");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("vec3 aPosition  location 0 explicit"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("uniform block gl_DefaultUniformBlock  set 0 binding 0"), std::string::npos);
  EXPECT_NE(r.out.find("vNormal (location"), std::string::npos);
}

// A stage the file name does not tell and no --stage is a mistake on the command line (exit 2).
TEST(CompileCommand, StageFromOptionOrExtension) {
  std::string glsl = writeTemp("shader.glsl", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  expectUsageError("compile " + glsl, "shader.glsl: cannot tell the shader stage from the file name; use --stage vert or --stage frag");
  EXPECT_EQ(run(glsl + " --stage frag").status, 0);
  EXPECT_EQ(run(glsl + " --stage=frag --optimize").status, 0);
  expectUsageError("compile " + glsl + " --stage geometry", "pipette compile: --stage takes 'vert' or 'frag', not 'geometry'");
}

// An unreadable file is an error in the user's files (1); every mistake in the line is 2.
TEST(CompileCommand, UnreadableFileAndBadUsage) {
  CliRun r = run("no/such/file.frag");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no/such/file.frag: error: cannot read the file"), std::string::npos) << r.out;
  expectUsageError("compile", "give one shader, or a vertex and a fragment shader");
  expectUsageError("compile a.vert b.frag c.frag", "(got 3 files)");
  expectUsageError("compile --frobnicate shaders/examples/phong.frag", "pipette compile: unknown option '--frobnicate'");
  expectUsageError("compile --reflekt shaders/examples/phong.frag", "unknown option '--reflekt'; did you mean '--reflect'?");
  CliRun help = run("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* option : {"--stage", "--disasm", "--reflect", "--optimize"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option << " not in the help:\n" << help.out;
  expectUsageError("compile shaders/examples/phong.frag shaders/examples/flat.frag", "are both fragment shaders");
}

}  // namespace
}  // namespace pipette::cli::test
