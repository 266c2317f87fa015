// Preamble functions for the legacy texture lookups (texture2D, shadow2DProj, ...) for shaders
// that also use `texture` as an identifier (legal before GLSL 1.30 and in GLSL ES 1.00): the
// usual `#define texture2D texture` would then call the student's variable, so the lookups
// become functions defined before `texture` is renamed.
#pragma once
#include <string>
#include <string_view>

namespace pipette::frontend {

// Overloads of `pipette_<name>` that call the core lookup; empty for a name that is not a
// legacy texture function. With `depthModeArgument` a shadow lookup's overloads take a last
// `int mode` (a DepthModeCode) that decides how the comparison result fills the vec4.
std::string legacyTextureWrappers(std::string_view name, bool depthModeArgument = false);

}  // namespace pipette::frontend
