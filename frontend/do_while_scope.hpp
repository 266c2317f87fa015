// The scope of a do-while body that is a single declaration (`do int i = f(); while (i < 3);`):
// GLSL 4.60 6.3 (and every earlier version) ends the body's scope before `while`, so the test
// sees the enclosing `i`; glslang 12 keeps one scope from `do` to the end of the test, so it
// sees the body's. Braces around such a body give it the scope the spec says, and change
// nothing else. They are written into the text glslang reads on the same lines.
#pragma once
#include <span>
#include <vector>

#include "frontend/glsl_tokens.hpp"
#include "frontend/source_insertion.hpp"

namespace pipette::frontend {

// `{` before and `}` after each do-while body that is one simple statement (no braces, no
// nested control flow, no preprocessor line inside); a compound body already has its scope.
std::vector<SourceInsertion> scopeDoWhileBodies(std::span<const GlslToken> tokens);

}  // namespace pipette::frontend
