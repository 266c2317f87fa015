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
// A colour the renderer wrote: the vec4 and the PNG's bytes an image viewer shows,
// "vec4(0.34509805, 0.2509804, 0.78039217, 1.0) (88, 64, 199, 255 in the PNG)".
std::string formatColor(const glm::vec4& c);

}  // namespace pipette::debugger::repl
