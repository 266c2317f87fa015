// GL_CLAMP_VERTEX_COLOR, on by default in the compatibility profile: the legacy colour
// outputs gl_FrontColor, gl_BackColor, gl_FrontSecondaryColor and gl_BackSecondaryColor are
// clamped to [0, 1] after the vertex shader (GL 3.0 compatibility, section 2.19.6). Only
// compatibility shaders have those outputs, so the renderer applies it whenever they exist.
#pragma once
#include <cstdint>
#include <vector>

#include "pipeline/vertex_stage.hpp"

namespace pipette::pipeline {

void clampVertexColors(const VertexOutputLayout& layout, uint32_t vertexCount, std::vector<float>& records);

}  // namespace pipette::pipeline
