// The table of modern built-in uniform names (lecture, glslViewer, Shadertoy, LearnOpenGL
// spellings) and the fitting of a value to the type the student declared. Legacy gl_ state
// lives in legacy_uniforms.cpp.
#include "pipeline/scene/uniform_feeder.hpp"

#include <charconv>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace pipette::pipeline {

namespace fe = pipette::frontend;

BuiltinValue scalarValue(float value) {
  BuiltinValue v;
  v.shape = BuiltinValue::Shape::Scalar;
  v.scalar = value;
  return v;
}

BuiltinValue vectorValue(glm::vec4 value, int naturalSize) {
  BuiltinValue v;
  v.shape = BuiltinValue::Shape::Vector;
  v.vector = value;
  v.vectorSize = naturalSize;
  return v;
}

BuiltinValue matrixValue(const glm::mat4& value) {
  BuiltinValue v;
  v.shape = BuiltinValue::Shape::Matrix;
  v.matrix = value;
  return v;
}

glm::vec3 lightColor(const FrameUniforms& f, size_t i) { return i < f.lights.size() ? f.lights[i].color : glm::vec3(0.0f); }

glm::vec3 lightPositionWorld(const FrameUniforms& f, size_t i) {
  if (i >= f.lights.size()) return f.cameraTarget + glm::vec3(0, 0, 10);
  const Light& l = f.lights[i];
  return l.kind == LightKind::Point ? l.position : f.cameraTarget + 10.0f * glm::normalize(l.direction);
}

glm::vec3 lightDirectionView(const FrameUniforms& f, size_t i) {
  glm::vec3 world{0, 0, 1};
  if (i < f.lights.size()) {
    const Light& l = f.lights[i];
    // A point light's direction is taken from the object's origin (the model matrix's last
    // column), which is what a per-object "light direction" can mean.
    world = l.kind == LightKind::Point ? l.position - glm::vec3(f.model[3]) : l.direction;
  }
  // Directions transform by the view's rotation only (w = 0 drops the translation).
  glm::vec3 view = glm::vec3(f.view * glm::vec4(world, 0.0f));
  float length = glm::length(view);
  return length > 0.0f ? view / length : glm::vec3(0, 0, 1);
}

namespace {

using Produce = BuiltinValue (*)(const FrameUniforms&);

struct Entry {
  std::vector<std::string_view> names;
  const char* type;
  const char* value;
  Produce produce;
};

glm::mat4 modelView(const FrameUniforms& f) { return f.view * f.model; }
// Normals are covectors: they transform by the inverse transpose so they stay perpendicular
// to surfaces that a non-uniform scale stretches. Only the upper 3x3 matters for a mat3.
glm::mat4 normalMatrix(const FrameUniforms& f) { return glm::transpose(glm::inverse(modelView(f))); }
BuiltinValue point(glm::vec3 p) { return vectorValue(glm::vec4(p, 1.0f), 3); }
BuiltinValue direction(glm::vec3 d) { return vectorValue(glm::vec4(d, 0.0f), 3); }
BuiltinValue colour(glm::vec3 c) { return vectorValue(glm::vec4(c, 1.0f), 3); }

const std::vector<Entry>& modernTable() {
  static const std::vector<Entry> table = {
      {{"uModel", "uModelMatrix", "u_model", "u_modelMatrix", "model", "modelMatrix"}, "mat4", "model (object to world)",
       [](const FrameUniforms& f) { return matrixValue(f.model); }},
      {{"uView", "uViewMatrix", "u_view", "u_viewMatrix", "view", "viewMatrix"}, "mat4", "view (world to camera)",
       [](const FrameUniforms& f) { return matrixValue(f.view); }},
      {{"uProjection", "uProjectionMatrix", "uProj", "u_projection", "u_projectionMatrix", "projection",
        "projectionMatrix", "proj"}, "mat4", "projection (camera to clip)",
       [](const FrameUniforms& f) { return matrixValue(f.projection); }},
      {{"uModelView", "uModelViewMatrix", "uMV", "u_modelView", "u_modelViewMatrix", "modelView", "modelViewMatrix"},
       "mat4", "view * model", [](const FrameUniforms& f) { return matrixValue(modelView(f)); }},
      {{"uViewProjection", "uViewProjectionMatrix", "uVP", "u_viewProjectionMatrix", "viewProjection",
        "viewProjectionMatrix"}, "mat4", "projection * view",
       [](const FrameUniforms& f) { return matrixValue(f.projection * f.view); }},
      {{"uModelViewProjection", "uModelViewProjectionMatrix", "uMVP", "u_modelViewProjectionMatrix", "u_mvp", "u_MVP",
        "mvp", "MVP", "modelViewProjection", "modelViewProjectionMatrix"}, "mat4", "projection * view * model",
       [](const FrameUniforms& f) { return matrixValue(f.projection * modelView(f)); }},
      {{"uNormalMatrix", "u_normalMatrix", "normalMatrix"}, "mat3 or mat4",
       "transpose(inverse(view * model)): normals to view space", [](const FrameUniforms& f) { return matrixValue(normalMatrix(f)); }},
      {{"uModelInverse", "uInverseModel"}, "mat4", "inverse(model)",
       [](const FrameUniforms& f) { return matrixValue(glm::inverse(f.model)); }},
      {{"uViewInverse", "uInverseView", "u_viewInverse"}, "mat4", "inverse(view)",
       [](const FrameUniforms& f) { return matrixValue(glm::inverse(f.view)); }},
      {{"uProjectionInverse", "uInverseProjection", "u_projectionInverse"}, "mat4", "inverse(projection)",
       [](const FrameUniforms& f) { return matrixValue(glm::inverse(f.projection)); }},
      {{"uLightDir", "uLightDirection", "u_lightDir", "u_lightDirection", "lightDir", "lightDirection"}, "vec3",
       "unit vector TOWARD light 0, view space", [](const FrameUniforms& f) { return direction(lightDirectionView(f, 0)); }},
      {{"uLightDirWorld", "uLightDirectionWorld"}, "vec3", "unit vector toward light 0, world space",
       [](const FrameUniforms& f) {
         glm::vec3 d = glm::vec3(glm::inverse(f.view) * glm::vec4(lightDirectionView(f, 0), 0.0f));
         return direction(glm::normalize(d));
       }},
      {{"uLightPos", "uLightPosition", "u_light", "u_lightPos", "u_lightPosition", "lightPos", "lightPosition"}, "vec3",
       "light 0's position, world space (directional: 10 units from the camera target toward it)",
       [](const FrameUniforms& f) { return point(lightPositionWorld(f, 0)); }},
      {{"uLightPosView", "uLightPositionView"}, "vec3", "light 0's position, view space",
       [](const FrameUniforms& f) { return point(glm::vec3(f.view * glm::vec4(lightPositionWorld(f, 0), 1.0f))); }},
      {{"uLightColor", "uLightColour", "u_lightColor", "lightColor", "lightColour"}, "vec3", "light 0's colour",
       [](const FrameUniforms& f) { return colour(lightColor(f, 0)); }},
      {{"uAmbient", "uAmbientColor", "uAmbientLight", "u_ambient", "ambient", "ambientColor"}, "vec3",
       "ambient light colour", [](const FrameUniforms& f) { return colour(f.ambient); }},
      {{"uCameraPos", "uCameraPosition", "uEyePos", "uEyePosition", "uEye", "uViewPos", "uViewPosition", "u_camera",
        "u_cameraPosition", "u_eye", "cameraPos", "cameraPosition", "eyePos", "eyePosition", "viewPos", "viewPosition"},
       "vec3", "camera position, world space", [](const FrameUniforms& f) { return point(f.cameraPosition); }},
      {{"uObjectColor", "uObjectColour", "uColor", "uColour", "uDiffuseColor", "uAlbedo", "uBaseColor", "u_color",
        "u_objectColor", "objectColor", "objectColour"}, "vec3 or vec4", "the object's colour (alpha 1)",
       [](const FrameUniforms& f) { return colour(f.objectColor); }},
      {{"uShininess", "u_shininess", "shininess", "uSpecularPower", "uSpecularExponent"}, "float",
       "Blinn-Phong exponent", [](const FrameUniforms& f) { return scalarValue(f.shininess); }},
      {{"uTime", "u_time", "iTime", "time", "iGlobalTime", "uGlobalTime"}, "float", "seconds (--time, default 0)",
       [](const FrameUniforms& f) { return scalarValue(f.time); }},
      {{"iFrame", "uFrame", "u_frame", "frame"}, "int or float", "frame number (0)",
       [](const FrameUniforms& f) { return scalarValue(float(f.frame)); }},
      {{"iTimeDelta", "u_delta", "uDeltaTime", "u_timeDelta"}, "float", "1/60",
       [](const FrameUniforms&) { return scalarValue(1.0f / 60.0f); }},
      {{"iFrameRate", "u_frameRate"}, "float", "60", [](const FrameUniforms&) { return scalarValue(60.0f); }},
      {{"uResolution", "u_resolution", "iResolution", "resolution", "uScreenSize", "u_screenSize"}, "vec2 or vec3",
       "viewport size in pixels (z = 1, the pixel aspect)",
       [](const FrameUniforms& f) { return vectorValue(glm::vec4(f.resolution, 1.0f, 0.0f), 2); }},
      {{"uMouse", "u_mouse", "mouse"}, "vec2", "mouse in pixels (--mouse, default the centre)",
       [](const FrameUniforms& f) { return vectorValue(glm::vec4(f.mouse, 0.0f, 0.0f), 2); }},
      {{"iMouse"}, "vec4", "(mouse.xy, 0, 0) with --mouse, else all 0 (Shadertoy before a click)",
       [](const FrameUniforms& f) { return vectorValue(glm::vec4(f.mouseGiven ? f.mouse : glm::vec2(0), 0, 0), 4); }},
      {{"iDate"}, "vec4", "(0, 0, 0, time): fixed, so renders repeat",
       [](const FrameUniforms& f) { return vectorValue(glm::vec4(0, 0, 0, f.time), 4); }},
      {{"iSampleRate"}, "float", "44100", [](const FrameUniforms&) { return scalarValue(44100.0f); }},
      {{"uNear", "u_near", "uNearPlane", "u_cameraNearClip"}, "float", "near plane distance",
       [](const FrameUniforms& f) { return scalarValue(f.nearPlane); }},
      {{"uFar", "u_far", "uFarPlane", "u_cameraFarClip"}, "float", "far plane distance",
       [](const FrameUniforms& f) { return scalarValue(f.farPlane); }},
      {{"uLightCount", "uNumLights", "u_numLights", "numLights", "lightCount"}, "int", "number of lights",
       [](const FrameUniforms& f) { return scalarValue(float(f.lights.size())); }},
  };
  return table;
}

const std::unordered_map<std::string_view, const Entry*>& modernIndex() {
  static const auto index = [] {
    std::unordered_map<std::string_view, const Entry*> m;
    for (const Entry& e : modernTable())
      for (std::string_view n : e.names) m.emplace(n, &e);
    return m;
  }();
  return index;
}

// "uLights[2].color" -> light 2's colour; arrays of light structs in the usual spellings.
std::optional<BuiltinValue> lightArrayValue(std::string_view name, const FrameUniforms& f) {
  size_t open = name.find('['), close = name.find("].");
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) return std::nullopt;
  std::string_view base = name.substr(0, open), member = name.substr(close + 2);
  if (base != "uLights" && base != "u_lights" && base != "lights" && base != "uLight" && base != "light")
    return std::nullopt;
  size_t i = 0;
  auto [end, ec] = std::from_chars(name.data() + open + 1, name.data() + close, i);
  if (ec != std::errc() || end != name.data() + close) return std::nullopt;
  if (member == "direction" || member == "dir") return direction(lightDirectionView(f, i));
  if (member == "position" || member == "pos") return point(lightPositionWorld(f, i));
  if (member == "color" || member == "colour" || member == "diffuse") return colour(lightColor(f, i));
  return std::nullopt;
}

// The components a uniform of `u`'s type takes from `v`, column by column; empty when the
// declared type does not fit (a float declared for a matrix, an array for a single value...).
std::vector<float> fitValue(const BuiltinValue& v, const fe::UniformVariable& u, std::string& expected) {
  using Shape = BuiltinValue::Shape;
  int rows = u.componentCount, columns = u.columns;
  std::vector<float> out;
  bool numeric = u.scalarKind == fe::ScalarKind::Float || u.scalarKind == fe::ScalarKind::Int ||
                 u.scalarKind == fe::ScalarKind::Uint || u.scalarKind == fe::ScalarKind::Bool;
  if (v.shape == Shape::Matrix) {
    expected = "a square matrix (mat2, mat3, mat4)" + std::string(v.matrixArray.empty() ? "" : " array");
    size_t count = v.matrixArray.empty() ? 1 : v.matrixArray.size();
    bool arrayFits = v.matrixArray.empty() ? u.arraySize == 0 : u.arraySize > 0 && size_t(u.arraySize) <= count;
    if (u.scalarKind != fe::ScalarKind::Float || columns != rows || columns < 2 || !arrayFits) return {};
    for (size_t e = 0; e < (u.arraySize ? size_t(u.arraySize) : 1); ++e) {
      const glm::mat4& m = v.matrixArray.empty() ? v.matrix : v.matrixArray[e];
      // The upper-left block: mat3(m) in GLSL, which is what a mat3 model-view or normal
      // matrix is (the translation column does not act on directions).
      for (int c = 0; c < columns; ++c)
        for (int r = 0; r < rows; ++r) out.push_back(m[c][r]);
    }
    return out;
  }
  if (v.shape == Shape::Vector) {
    expected = v.vectorSize == 2 ? "vec2, vec3 or vec4" : v.vectorSize == 3 ? "vec3 or vec4" : "vec4";
    size_t count = v.vectorArray.empty() ? 1 : v.vectorArray.size();
    bool arrayFits = v.vectorArray.empty() ? u.arraySize == 0 : u.arraySize > 0 && size_t(u.arraySize) <= count;
    if (!numeric || columns != 1 || rows < std::min(v.vectorSize, 3) || !arrayFits) return {};
    for (size_t e = 0; e < (u.arraySize ? size_t(u.arraySize) : 1); ++e)
      for (int r = 0; r < rows; ++r) out.push_back(v.vectorArray.empty() ? v.vector[r] : v.vectorArray[e][r]);
    return out;
  }
  expected = "float or int";
  if (!numeric || columns != 1 || rows != 1 || u.arraySize != 0) return {};
  return {v.scalar};
}

bool writeFitted(fe::UniformData& data, const fe::UniformVariable& u, const std::vector<float>& values) {
  if (u.scalarKind == fe::ScalarKind::Float) return data.set(u.name, std::span<const float>(values));
  std::vector<int32_t> ints;
  for (float x : values) ints.push_back(int32_t(std::lround(x)));
  return data.set(u.name, std::span<const int32_t>(ints));
}

}  // namespace

std::optional<BuiltinValue> builtinUniformValue(std::string_view name, const FrameUniforms& frame) {
  auto& index = modernIndex();
  if (auto it = index.find(name); it != index.end()) return it->second->produce(frame);
  if (name.starts_with("gl_")) return legacyUniformValue(name, frame);
  return lightArrayValue(name, frame);
}

std::vector<BuiltinUniformDoc> builtinUniformDocs() {
  std::vector<BuiltinUniformDoc> docs;
  for (const Entry& e : modernTable()) {
    std::string names;
    for (std::string_view n : e.names) names += (names.empty() ? "" : ", ") + std::string(n);
    docs.push_back({names, e.type, e.value});
  }
  docs.push_back({"uLights[i].direction / .dir, .position / .pos, .color / .colour / .diffuse (also u_lights, "
                  "lights, uLight, light)", "vec3", "light i as above (direction view space, position world space)"});
  return docs;
}

FeedReport feedUniforms(fe::UniformData& data, const std::vector<fe::UniformVariable>& uniforms,
                        const FrameUniforms& frame) {
  FeedReport report;
  for (const fe::UniformVariable& u : uniforms) {
    if (u.scalarKind == fe::ScalarKind::Opaque) continue;  // samplers are bound, not fed
    std::optional<BuiltinValue> value = builtinUniformValue(u.displayName, frame);
    if (!value && u.name != u.displayName) value = builtinUniformValue(u.name, frame);
    if (!value) {
      report.unknown.push_back(&u);
      continue;
    }
    std::string expected;
    std::vector<float> values = fitValue(*value, u, expected);
    if (values.empty() || !writeFitted(data, u, values)) {
      report.wrongType.push_back({&u, expected});
      continue;
    }
    report.fed.push_back(u.displayName);
  }
  return report;
}

}  // namespace pipette::pipeline
