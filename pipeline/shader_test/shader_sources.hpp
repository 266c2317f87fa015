// The vertex and fragment shader text a .shader_test file compiles to, as piglit's
// shader_runner builds it: `#version` inserted from `GLSL >=` when a section has none,
// several sections of one stage joined into one unit, the passthrough vertex shader, and a
// fixed-function equivalent for a stage the file leaves out. Lines map back to the file.
#pragma once
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/shader_source.hpp"
#include "pipeline/shader_test/shader_test_file.hpp"

namespace pipette::shader_test {

struct StageSource {
  frontend::ShaderSource source;
  bool generated = false;  // Pipette wrote it (fixed function); no file lines
  // Line `unitLine` of the unit and the following ones come from file line `fileLine` on.
  struct Span {
    int unitLine = 1;
    int fileLine = 0;
    std::string file;  // a [... shader file]'s file; empty: the .shader_test itself
  };
  std::vector<Span> spans;
  int fileLineOf(int unitLine) const;
  const std::string& fileOf(int unitLine, const std::string& testPath) const;
};

struct ProgramSources {
  StageSource vertex, fragment;
};

ProgramSources assembleSources(const ShaderTestFile& file);

// Diagnostics of a unit renamed to the .shader_test file and its line numbers.
void mapDiagnostics(const StageSource& stage, const std::string& testPath,
                    std::vector<frontend::Diagnostic>& diagnostics);

}  // namespace pipette::shader_test
