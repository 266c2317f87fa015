// Preamble functions for the legacy texture lookups (texture2D, shadow2DProj, ...) for shaders
// that also use `texture` as an identifier (legal before GLSL 1.30 and in GLSL ES 1.00): the
// usual `#define texture2D texture` would then call the student's variable, so the lookups
// become functions defined before `texture` is renamed.
#pragma once
#include <string>
#include <string_view>

namespace pipette::frontend {

// Overloads of `pipette_<name>` that call the core lookup; empty for a name that is not a
// legacy texture function.
std::string legacyTextureWrappers(std::string_view name);

}  // namespace pipette::frontend
