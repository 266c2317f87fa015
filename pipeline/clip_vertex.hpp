// Legacy user clip planes (glClipPlane + GL_CLIP_PLANEi) for vertex shaders that write
// gl_ClipVertex: the clip distance of plane i is dot(plane_i, gl_ClipVertex), both in eye
// coordinates. The renderer calls this between the vertex stage and the clipper.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "pipeline/state.hpp"
#include "pipeline/vertex_stage.hpp"

namespace pipette::pipeline {

// When planes are enabled and the shader does not write gl_ClipDistance, rewrites the records
// with kMaxClipDistances clip distances after the position (shifting every varying offset in
// `layout`), measured from gl_ClipVertex ("pipette_ClipVertex") or else gl_Position.
bool applyClipVertex(const std::array<glm::vec4, kMaxClipDistances>& planes, uint8_t enabledPlanes,
                     bool writesClipDistance, uint32_t vertexCount, VertexOutputLayout& layout, std::vector<float>& records);

}  // namespace pipette::pipeline
