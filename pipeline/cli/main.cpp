// Entry point of the `pipette` tool: routes `pipette <command> ...` to its command.
#include <cstdio>
#include <cstring>
#include <string>

#include "pipeline/cli/commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(const pipette::cli::Args&);
  const char* summary;
};

const Command kCommands[] = {
    {"compile", pipette::cli::runCompile, "compile GLSL to SPIR-V; print diagnostics, disassembly, reflection"},
    {"render", pipette::cli::runRender, "render shaders to a PNG: the demo, VERT FRAG, a fragment-only shader, a scene"},
    {"shader-test", pipette::cli::runShaderTest, "run piglit .shader_test files; pass/fail/skip per file"},
};

void printUsage(FILE* out) {
  std::fprintf(out, "usage: pipette <command> [options]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
  std::fprintf(out, "\n`pipette <command> --help` describes a command.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return 2;
  }
  std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(stdout);
    return 0;
  }
  pipette::cli::Args args(argv + 2, argv + argc);
  for (const Command& c : kCommands)
    if (name == c.name) return c.run(args);
  std::fprintf(stderr, "pipette: unknown command '%s'\n\n", name.c_str());
  printUsage(stderr);
  return 2;
}
