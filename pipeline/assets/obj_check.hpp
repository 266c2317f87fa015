// The strict reading of an OBJ file's numbers that tinyobjloader does not do: it reads a word
// that is not a number as 0 and a missing coordinate as 0, which would be a silently wrong mesh.
// checkObjText names the file and line of the first such mistake (throws MeshError).
#pragma once
#include <string>

namespace pipette::pipeline {

// Every `v`, `vt` and `vn` line holds finite numbers, as many as the keyword needs, and every
// `f` line at least three corners written as v, v/t, v//n or v/t/n with non-zero whole numbers.
void checkObjText(const std::string& path, const std::string& text);

}  // namespace pipette::pipeline
