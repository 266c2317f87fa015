// Unsized uniform arrays with an initializer (`uniform float a[] = float[](0.0, 1.0, 2.0);`):
// GLSL 1.20 4.1.9 sizes the array from the initializer, but glslang's SPIR-V path drops uniform
// initializers before sizing, leaving the array unsized (`a.length()` is then an error). The
// frontend writes the size into the empty brackets of the text glslang reads; no line changes,
// and diagnostics take their columns from the student's own text.
#pragma once
#include <span>
#include <vector>

#include "frontend/glsl_tokens.hpp"
#include "frontend/source_insertion.hpp"

namespace pipette::frontend {

// For each unsized array in a `uniform` declaration whose initializer is an array constructor
// (`T[](...)` or `T[N](...)`): the element count (N, or the constructor's argument count) to
// insert between the declaration's brackets. Declarations of any other shape get nothing.
std::vector<SourceInsertion> sizeUnsizedUniformArrays(std::span<const GlslToken> tokens);

}  // namespace pipette::frontend
