// The `pipette` tool's command line as a whole (main.cpp): the commands, the generated help,
// the closest name for a misspelt command, and exit status 2 for every mistake in the line.
#include <gtest/gtest.h>

#include <string>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

TEST(CommandLine, HelpListsEveryCommand) {
  for (const char* args : {"--help", "help", "-h"}) {
    CliRun r = runPipette(args);
    EXPECT_EQ(r.status, 0) << args;
    for (const char* command : {"compile", "render", "shader-test"})
      EXPECT_NE(r.out.find(std::string("  ") + command + " "), std::string::npos) << command << " not listed:\n" << r.out;
  }
}

TEST(CommandLine, NoCommandPrintsTheHelpAndExits2) {
  CliRun r = runPipette("");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("Commands:"), std::string::npos) << r.out;
}

TEST(CommandLine, MisspeltCommandGetsTheClosestOne) {
  expectUsageError("rendr shaders/examples/phong.vert shaders/examples/phong.frag",
                   "pipette: unknown command 'rendr'; did you mean 'render'?");
  expectUsageError("rendr", "(the commands: compile render debug dap shader-test grade;");
  expectUsageError("paint", "unknown command 'paint'\n");  // no suggestion that far off
  expectUsageError("--verbose render", "pipette: unknown option '--verbose'");
}

// `pipette help COMMAND` is `pipette COMMAND --help`: the command's forms and every option.
TEST(CommandLine, EachCommandHasGeneratedHelp) {
  CliRun render = runPipette("help render");
  EXPECT_EQ(render.status, 0);
  EXPECT_EQ(render.out, runPipette("render --help").out);
  for (const char* text : {"pipette render VERT FRAG", "Usage: pipette render", "--texture NAME=IMAGE[,OPTION...]",
                           "--dump-overdraw FILE", "Exit status:"})
    EXPECT_NE(render.out.find(text), std::string::npos) << text << " not in:\n" << render.out;
  CliRun shaderTest = runPipette("shader-test --help");
  EXPECT_EQ(shaderTest.status, 0);
  for (const char* text : {"--jobs N", "--expect FILE", "--piglit-root DIR"})
    EXPECT_NE(shaderTest.out.find(text), std::string::npos) << text << " not in:\n" << shaderTest.out;
}

TEST(CommandLine, ShaderTestUsageErrors) {
  expectUsageError("shader-test", "pipette shader-test: give .shader_test files, or --list FILE");
  expectUsageError("shader-test --jobs many x.shader_test", "--jobs takes a whole number from 1 to 256 (got 'many')");
  expectUsageError("shader-test --list no/such/list.txt", "cannot read list 'no/such/list.txt'");
  expectUsageError("shader-test --verbsoe x.shader_test", "did you mean '--verbose'?");
}

}  // namespace
}  // namespace pipette::cli::test
