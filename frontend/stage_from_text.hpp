// The stage of a shader whose file name does not tell it (shader.glsl): what the code uses
// that only one stage has. A Shadertoy mainImage, gl_FragColor, gl_FragCoord or discard is a
// fragment shader; gl_Position, an `attribute` or ftransform() a vertex shader.
#pragma once
#include <optional>
#include <string_view>

#include "frontend/shader_source.hpp"

namespace pipette::frontend {

// The stage the text's code (comments aside) belongs to, or nullopt when it uses nothing
// stage-specific or things of both stages.
std::optional<ShaderStage> stageFromText(std::string_view text);

}  // namespace pipette::frontend
