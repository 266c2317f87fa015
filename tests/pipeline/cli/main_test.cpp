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
  CliRun r = runPipette("rendr shaders/examples/phong.vert shaders/examples/phong.frag");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("pipette: unknown command 'rendr'; did you mean 'render'?"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("compile render shader-test"), std::string::npos) << r.out;
  CliRun far = runPipette("paint");
  EXPECT_EQ(far.status, 2);
  EXPECT_NE(far.out.find("unknown command 'paint'\n"), std::string::npos) << "no suggestion that far off:\n" << far.out;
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
  CliRun none = runPipette("shader-test");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.out.find("pipette shader-test: give .shader_test files, or --list FILE"), std::string::npos) << none.out;
  CliRun jobs = runPipette("shader-test --jobs many x.shader_test");
  EXPECT_EQ(jobs.status, 2);
  EXPECT_NE(jobs.out.find("--jobs takes a whole number from 1 to 256 (got 'many')"), std::string::npos) << jobs.out;
  CliRun list = runPipette("shader-test --list no/such/list.txt");
  EXPECT_EQ(list.status, 2);
  EXPECT_NE(list.out.find("cannot read list 'no/such/list.txt'"), std::string::npos) << list.out;
  CliRun misspelt = runPipette("shader-test --verbsoe x.shader_test");
  EXPECT_EQ(misspelt.status, 2);
  EXPECT_NE(misspelt.out.find("did you mean '--verbose'?"), std::string::npos) << misspelt.out;
}

}  // namespace
}  // namespace pipette::cli::test
