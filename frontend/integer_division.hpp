// `float ambient = 1/2;`: a division of two integer literals is an integer division, which
// truncates (1/2 is 0), and only its result becomes a float. It compiles everywhere the int
// converts (desktop GLSL 1.20 on, and in any constructor such as vec3(1/3)), and the picture is
// silently wrong, so it gets a warning. The tokens find the divisions; glslang's AST, where the
// folded constant keeps the location of the division's left operand, tells whether the result
// is used as a float.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/source_insertion.hpp"
#include "frontend/source_text.hpp"

namespace glslang {
class TIntermediate;
}

namespace pipette::frontend {

// `insertions` are the edits of the text glslang parsed (they move columns on their lines).
std::vector<Diagnostic> findTruncatingDivisions(const glslang::TIntermediate& intermediate, const SourceText& text,
                                                std::span<const SourceInsertion> insertions, const std::string& path);

}  // namespace pipette::frontend
