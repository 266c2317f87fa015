// What a stage writes, checked before it runs: a fragment shader that writes gl_FragColor (or
// gl_FragData) and its own outputs too is an error (GLSL 1.30 section 7.2; Mesa refuses it,
// glslang does not); a vertex shader that never writes gl_Position, or a fragment shader that
// writes no colour output, compiles everywhere but draws nothing meaningful, so it gets a warning
// with the line of `main` (or of the output declared and never written).
#pragma once
#include <string>
#include <vector>

#include "frontend/ast_facts.hpp"
#include "frontend/diagnostic.hpp"
#include "frontend/reflection.hpp"
#include "frontend/shader_source.hpp"
#include "frontend/source_text.hpp"

namespace pipette::frontend {

std::vector<Diagnostic> checkOutputWrites(const AstFacts& facts, const Reflection& reflection, ShaderStage stage,
                                          const SourceText& text, const std::string& path);

}  // namespace pipette::frontend
