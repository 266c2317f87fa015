// The first check of every shader: glslang's OpenGL parse of the student's text at its own
// #version and profile (none of the lowering's names or forced versions, no SPIR-V rules), so
// what that version forbids is an error (`float f = i;` in 1.10, `ftransform()` in 3.30 core)
// and glslang's warnings (`attribute` deprecated in 3.30 core) reach the student with their
// line. Only a shader that passes is lowered for SPIR-V. Where glslang's verdict differs from
// Mesa's, which is the reference (docs/glsl-versions.md), this check follows Mesa.
#pragma once
#include <span>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/shader_source.hpp"
#include "frontend/source_insertion.hpp"
#include "frontend/source_text.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

// Errors and warnings of the shader as written. `corrections` are the lowering's token rewrites
// that make glslang follow the specification (do-while scopes, float literals, unsized uniform
// arrays); they are applied here too, so both parses see the same program.
std::vector<Diagnostic> checkAsWritten(const ShaderSource& source, const SourceText& text,
                                       const VersionDirective& version, std::span<const SourceInsertion> corrections);

}  // namespace pipette::frontend
