// The uniforms `pipette render` fills by itself: every name a student is likely to declare for
// the model/view/projection/normal matrices, the light, the camera, time, resolution and mouse,
// in the lecture's style (uModelView), glslViewer's (u_modelViewProjectionMatrix), Shadertoy's
// (iResolution) and legacy GL's (gl_ModelViewProjectionMatrix). The values fit the declared
// type where that is unambiguous (a mat3 normal matrix or a mat4 one; vec2 or vec3 resolution).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "frontend/reflection.hpp"
#include "frontend/uniform_data.hpp"
#include "pipeline/scene/scene.hpp"

namespace pipette::pipeline {

// Everything the built-in values of one draw are computed from. Positions and light
// directions are in world space here; the feeder moves them to view space where the name
// says so.
struct FrameUniforms {
  glm::mat4 model{1.0f}, view{1.0f}, projection{1.0f};
  glm::vec3 cameraPosition{0.0f}, cameraTarget{0.0f};
  float nearPlane = 0.1f, farPlane = 100.0f;
  std::vector<Light> lights;
  glm::vec3 ambient{0.1f};
  glm::vec3 objectColor{1.0f};
  float shininess = 32.0f;
  float time = 0.0f;
  int32_t frame = 0;
  glm::vec2 resolution{1.0f};  // of the viewport being drawn, in pixels
  glm::vec2 mouse{0.0f};       // pixels from the bottom-left
  bool mouseGiven = false;     // set by the user (Shadertoy's iMouse stays 0 otherwise)
};

// A built-in value before it is fitted to the declared type.
struct BuiltinValue {
  enum class Shape : uint8_t { Scalar, Vector, Matrix } shape = Shape::Scalar;
  float scalar = 0.0f;
  glm::vec4 vector{0.0f};  // vec3 quantities carry w = 1 (points, colours) or 0 (directions)
  int vectorSize = 4;      // the natural size; smaller declarations take the first components
  glm::mat4 matrix{1.0f};
  std::vector<glm::mat4> matrixArray;  // gl_TextureMatrix[8] and the like
  std::vector<glm::vec4> vectorArray;  // gl_ClipPlane[8] and the like
};

// What happened to each uniform of a block.
struct FeedReport {
  std::vector<std::string> fed;                 // display names
  std::vector<const frontend::UniformVariable*> unknown;
  struct Mismatch {
    const frontend::UniformVariable* uniform;
    std::string expected;                       // "mat4 or mat3", "float or int", ...
  };
  std::vector<Mismatch> wrongType;
};

// The value pipette gives the uniform called `name` (a display name: gl_ names for legacy
// built-ins, "uLights[1].color" for struct members), or nullopt when it does not know the name.
std::optional<BuiltinValue> builtinUniformValue(std::string_view name, const FrameUniforms& frame);

// Fills every uniform of `data` (the block whose leaves are `uniforms`, from the stage's
// reflection) that has a built-in value of a fitting type.
FeedReport feedUniforms(frontend::UniformData& data, const std::vector<frontend::UniformVariable>& uniforms,
                        const FrameUniforms& frame);

// The documentation of the table, one row per group of aliases (README, --list-uniforms).
struct BuiltinUniformDoc {
  std::string names;  // "uModelView, uModelViewMatrix, ..."
  std::string type;   // "mat4"
  std::string value;  // "view * model"
};
std::vector<BuiltinUniformDoc> builtinUniformDocs();

// Legacy fixed-function state (legacy_uniforms.cpp): gl_LightSource[i].*, gl_FrontMaterial.*,
// gl_TextureMatrix... by their gl_ display names; nullopt for other names.
std::optional<BuiltinValue> legacyUniformValue(std::string_view name, const FrameUniforms& frame);
std::vector<BuiltinUniformDoc> legacyUniformDocs();

// Helpers shared by the two tables.
BuiltinValue scalarValue(float value);
BuiltinValue vectorValue(glm::vec4 value, int naturalSize);
BuiltinValue matrixValue(const glm::mat4& value);
// Toward light i in view space (unit); its colour; its world position (directional lights:
// 10 units from the camera target toward the light).
glm::vec3 lightDirectionView(const FrameUniforms& frame, size_t i);
glm::vec3 lightColor(const FrameUniforms& frame, size_t i);
glm::vec3 lightPositionWorld(const FrameUniforms& frame, size_t i);

}  // namespace pipette::pipeline
