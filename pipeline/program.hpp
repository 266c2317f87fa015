// A linked vertex + fragment shader pair: both compiled by the frontend, link-checked, and
// decoded by the interpreter. Every failure on the way (compile, link, a refused opcode)
// becomes diagnostics naming the student's file and line.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/glsl_compiler.hpp"
#include "frontend/stage_linker.hpp"
#include "interpreter/module.hpp"

namespace pipette::pipeline {

struct ShaderProgram {
  frontend::CompiledShader vertexShader, fragmentShader;
  std::shared_ptr<const interp::Module> vertex, fragment;
  frontend::LinkResult link;
};

struct ProgramResult {
  std::optional<ShaderProgram> program;
  std::vector<frontend::Diagnostic> diagnostics;  // warnings too, when the program built
  bool ok() const { return program.has_value(); }
};

// Decodes one compiled stage into `out`; a module the interpreter refuses (an opcode or
// capability Pipette does not implement) becomes a diagnostic at the refused instruction's line.
bool decodeShader(const frontend::CompiledShader& shader, std::shared_ptr<const interp::Module>& out,
                  std::vector<frontend::Diagnostic>& diagnostics);

ProgramResult buildProgram(const frontend::ShaderSource& vertex, const frontend::ShaderSource& fragment,
                           const frontend::CompileOptions& options = {});

}  // namespace pipette::pipeline
