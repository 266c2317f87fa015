// Test support: GLSL compiled by the frontend (as glslang emits it, or after spirv-opt's
// performance passes) and decoded by the interpreter, run without the pipeline; and shaders
// more than one test runs.
#pragma once
#include <memory>
#include <string>

#include "frontend/glsl_compiler.hpp"
#include "frontend/uniform_data.hpp"
#include "interpreter/module.hpp"
#include "interpreter/stage_runner.hpp"

namespace pipette::test {

struct GlslProgram {
  frontend::CompiledShader compiled;
  std::shared_ptr<const interp::Module> module;
};

// Compiles and decodes; a failure is a test failure (and a null module). The path defaults to
// t.vert or t.frag.
GlslProgram compileGlsl(const std::string& source, frontend::ShaderStage stage, bool optimize,
                        const std::string& path = "");

void bindUniforms(interp::StageRunner& runner, const frontend::UniformData& data);

// Control flow that diverges per invocation (float input vX, output fragColor): a loop with
// break and continue whose trip count depends on the input, a switch with fall-through, an
// early return from a function with out and inout parameters, and discard (for vX = 13).
extern const char* const kControlFlowShader;

// vX < 5 writes fragColor = (1, 2, 3, 4) and returns from main early; the others write
// (vX, vX, 0, 1) after the if.
extern const char* const kEarlyReturnShader;

}  // namespace pipette::test
