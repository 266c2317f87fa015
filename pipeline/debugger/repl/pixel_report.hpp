// What the REPL says before its first prompt: which invocation is being debugged. For a
// pixel, its gl_FragCoord and every fragment that reached it in draw order (draw, primitive,
// depth, whether it passed the depth test or was discarded, which one wrote the final colour),
// the one being debugged marked; for a vertex, which vertex of which draw.
#pragma once
#include <string>

#include "pipeline/debugger/capture.hpp"

namespace pipette::debugger::repl {

std::string describeInvocation(const Capture& capture);
// The fragments' table alone (`info fragments`).
std::string describeFragments(const Capture& capture);
// "vec4(0.8, 0.2, 0.1, 1.0)", as GLSL writes it.
std::string formatVec4(const glm::vec4& v);

}  // namespace pipette::debugger::repl
