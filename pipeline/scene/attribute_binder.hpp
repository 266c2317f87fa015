// Which mesh stream feeds which vertex shader input: by name first (aPosition, a_position,
// inPosition, position, vPosition..., legacy gl_Vertex/gl_Normal/gl_Color/gl_MultiTexCoord0),
// then by an explicit layout(location = 0..4) in the lecture's order (position, normal,
// colour, texcoord, tangent). Inputs nothing feeds read GL's default (0, 0, 0, 1) and are
// reported as warnings.
#pragma once
#include <string_view>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/glsl_compiler.hpp"
#include "pipeline/assets/mesh.hpp"
#include "pipeline/renderer.hpp"

namespace pipette::pipeline {

enum class MeshAttribute : uint8_t { Position, Normal, Color, TexCoord, Tangent, None };

const char* meshAttributeName(MeshAttribute attribute);  // "position", "normal", ...

// The attribute a name means ("a_texcoord" -> TexCoord), or None.
MeshAttribute attributeForName(std::string_view name);

// The stream each user input of `vertexShader` gets from `mesh`; warnings (with the
// declaration's line) for inputs left unfed.
std::vector<AttributeStream> bindMeshAttributes(const frontend::CompiledShader& vertexShader, const Mesh& mesh,
                                                std::vector<frontend::Diagnostic>& diagnostics);

}  // namespace pipette::pipeline
