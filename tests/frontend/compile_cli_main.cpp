// A stand-alone `pipette compile` for the frontend's CLI tests: the same runCompile the tool
// routes to, linked against the frontend only.
#include "pipeline/cli/commands.hpp"

int main(int argc, char** argv) {
  pipette::cli::Args args(argv + 1, argv + argc);
  return pipette::cli::runCompile(args);
}
