// Uniform initializers (`uniform float k = 2.0;`, GLSL 1.20 and later): the value a uniform
// holds until the application sets it. glslang's SPIR-V path drops them (loose uniforms become
// members of a block, which cannot carry initializers), so the frontend reads them from a
// second, OpenGL-mode parse of the same text, where glslang keeps the folded constant.
#pragma once
#include <string>
#include <vector>

#include "frontend/shader_source.hpp"

namespace pipette::frontend {

struct UniformInitializer {
  enum class Kind { Float, Int, Uint, Bool };
  std::string name;
  Kind kind = Kind::Float;
  std::vector<double> values;  // components in GLSL order (matrices column by column, arrays element by element)
};

// The initialized uniforms of `text` (already normalized: no BOM, LF line endings). Best effort:
// a text the OpenGL-mode parse rejects yields none (the real compile reports its errors).
std::vector<UniformInitializer> readUniformInitializers(const std::string& text, ShaderStage stage);

// glslang's warning for an initializer it drops; compileShader() removes it once honoured.
bool isDroppedInitializerWarning(const std::string& message);

}  // namespace pipette::frontend
