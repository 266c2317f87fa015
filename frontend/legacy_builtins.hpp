// The contract for legacy (compatibility-profile) GLSL names: each gl_ name the SPIR-V back
// end refuses becomes an ordinary variable named "pipette_" + the name without "gl_", or a macro.
#pragma once
#include <span>
#include <string>
#include <string_view>

#include "frontend/shader_source.hpp"

namespace pipette::frontend {

// What the lowered name is in one stage.
enum class LegacyRole {
  None,      // not available in this stage (glslang reports the name as undeclared)
  Input,     // `in` variable, location auto-assigned (the pipeline binds it by name)
  Output,    // `out` variable, location auto-assigned unless `location` is set
  Uniform,   // loose uniform: a member of gl_DefaultUniformBlock
  Struct,    // a struct type other entries use (gl_LightSourceParameters)
  Constant,  // `#define gl_MaxLights 8`
  Function,  // a macro onto a core function (texture2D -> texture, ftransform())
};

struct LegacyBuiltin {
  std::string_view glName;       // "gl_Vertex"
  std::string_view loweredName;  // "pipette_Vertex"; for Function/Constant the replacement text
  LegacyRole vertexRole;
  LegacyRole fragmentRole;
  std::string_view type;         // GLSL type of the variable ("vec4"), or the struct body
  int arraySize = 0;             // 0: not an array
  int location = -1;             // fixed location (gl_FragColor, gl_FragData: 0); -1 = auto
  std::string_view needs = {};     // other glNames this one needs, space separated
};

// Every lowered name, in the order the preamble declares them (struct types first).
std::span<const LegacyBuiltin> legacyBuiltins();

// nullptr when the name is not a lowered legacy name.
const LegacyBuiltin* findLegacyBuiltin(std::string_view glName);
const LegacyBuiltin* findLegacyByLoweredName(std::string_view loweredName);

LegacyRole legacyRole(const LegacyBuiltin& builtin, ShaderStage stage);

// The name a student wrote for a SPIR-V name: "pipette_LightSource[1].position" ->
// "gl_LightSource[1].position"; names that are not lowered legacy names come back unchanged.
std::string legacyDisplayName(std::string_view spirvName);

}  // namespace pipette::frontend
