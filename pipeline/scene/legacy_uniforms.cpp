// Legacy (GLSL 1.10-1.20) fixed-function state as pipette feeds it: the gl_ matrices, light
// sources, material, light products, point and fog parameters. Values follow the GL 2.1
// specification's definitions (eye-space light positions, half vectors, products), with
// pipette's light in slot 0 and the GL defaults elsewhere.
#include <charconv>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "pipeline/scene/uniform_feeder.hpp"

namespace pipette::pipeline {

namespace {

// The four matrix families and their derived forms (GL 2.1 section 7.5 of GLSL 1.20).
std::optional<glm::mat4> legacyMatrix(std::string_view name, const FrameUniforms& f) {
  glm::mat4 base;
  std::string_view rest;
  auto take = [&](std::string_view prefix, const glm::mat4& m) {
    if (!name.starts_with(prefix)) return false;
    base = m, rest = name.substr(prefix.size());
    return true;
  };
  glm::mat4 mv = f.view * f.model;
  // Longest prefix first: gl_ModelViewProjectionMatrix starts with gl_ModelView.
  if (!take("gl_ModelViewProjectionMatrix", f.projection * mv) && !take("gl_ModelViewMatrix", mv) &&
      !take("gl_ProjectionMatrix", f.projection))
    return std::nullopt;
  if (rest.empty()) return base;
  if (rest == "Inverse") return glm::inverse(base);
  if (rest == "Transpose") return glm::transpose(base);
  if (rest == "InverseTranspose") return glm::transpose(glm::inverse(base));
  return std::nullopt;
}

struct Indexed {
  std::string_view base, member;
  size_t index = 0;
  bool indexed = false;
};

// "gl_LightSource[2].position" -> {gl_LightSource, 2, position}; "gl_Fog.color" -> {gl_Fog, color}.
Indexed splitName(std::string_view name) {
  Indexed out;
  size_t dot = name.find('.');
  std::string_view head = name.substr(0, dot);
  out.member = dot == std::string_view::npos ? std::string_view{} : name.substr(dot + 1);
  size_t open = head.find('[');
  out.base = head.substr(0, open);
  if (open != std::string_view::npos && head.back() == ']') {
    auto [end, ec] = std::from_chars(head.data() + open + 1, head.data() + head.size() - 1, out.index);
    out.indexed = ec == std::errc() && end == head.data() + head.size() - 1;
  }
  return out;
}

BuiltinValue vec4Of(glm::vec4 v) { return vectorValue(v, 4); }

// gl_LightSource[i]: pipette's lights, then GL's defaults for lights that are off (black,
// at (0, 0, 1, 0), no spot, no attenuation). Positions are eye space: directional lights
// have w = 0 and point TOWARD the light.
std::optional<BuiltinValue> lightSource(size_t i, std::string_view member, const FrameUniforms& f) {
  bool on = i < f.lights.size();
  glm::vec4 colour = glm::vec4(lightColor(f, i), 1.0f);
  glm::vec4 position{0, 0, 1, 0};
  if (on && f.lights[i].kind == LightKind::Point) position = f.view * glm::vec4(f.lights[i].position, 1.0f);
  else if (on) position = glm::vec4(lightDirectionView(f, i), 0.0f);
  if (member == "ambient") return vec4Of({0, 0, 0, 1});
  if (member == "diffuse" || member == "specular") return vec4Of(colour);
  if (member == "position") return vec4Of(position);
  // The half vector GL precomputes for an infinite viewer: normalize(L + (0, 0, 1)).
  if (member == "halfVector") return vec4Of(glm::vec4(glm::normalize(glm::vec3(position) + glm::vec3(0, 0, 1)), 0));
  if (member == "spotDirection") return vectorValue({0, 0, -1, 0}, 3);
  if (member == "spotExponent") return scalarValue(0.0f);
  if (member == "spotCutoff") return scalarValue(180.0f);
  if (member == "spotCosCutoff") return scalarValue(-1.0f);
  if (member == "constantAttenuation") return scalarValue(1.0f);
  if (member == "linearAttenuation" || member == "quadraticAttenuation") return scalarValue(0.0f);
  return std::nullopt;
}

// gl_FrontMaterial / gl_BackMaterial: the object's colour as ambient and diffuse reflectance,
// a white specular (GL's default is black, which would hide every highlight).
std::optional<BuiltinValue> material(std::string_view member, const FrameUniforms& f) {
  glm::vec4 c(f.objectColor, 1.0f);
  if (member == "emission") return vec4Of({0, 0, 0, 1});
  if (member == "ambient" || member == "diffuse") return vec4Of(c);
  if (member == "specular") return vec4Of({1, 1, 1, 1});
  if (member == "shininess") return scalarValue(f.shininess);
  return std::nullopt;
}

// The products GL precomputes: scene colour = emission + ambient_material * ambient_model;
// light products = material * light, per term.
std::optional<BuiltinValue> products(const Indexed& n, const FrameUniforms& f) {
  glm::vec4 c(f.objectColor, 1.0f);
  if (n.base == "gl_FrontLightModelProduct" || n.base == "gl_BackLightModelProduct")
    return n.member == "sceneColor" ? std::optional(vec4Of(glm::vec4(f.objectColor * f.ambient, 1.0f))) : std::nullopt;
  glm::vec4 light(lightColor(f, n.index), 1.0f);
  if (n.member == "ambient") return vec4Of({0, 0, 0, 1});
  if (n.member == "diffuse") return vec4Of(c * light);
  if (n.member == "specular") return vec4Of(light);
  return std::nullopt;
}

std::optional<BuiltinValue> parameters(const Indexed& n, const FrameUniforms& f) {
  if (n.base == "gl_LightModel" && n.member == "ambient") return vec4Of(glm::vec4(f.ambient, 1.0f));
  if (n.base == "gl_Point") {
    if (n.member == "size" || n.member == "fadeThresholdSize" || n.member == "distanceConstantAttenuation")
      return scalarValue(1.0f);
    if (n.member == "sizeMax") return scalarValue(64.0f);
    if (!n.member.empty()) return scalarValue(0.0f);
  }
  if (n.base == "gl_Fog") {  // GL's defaults: black, density 1, linear from 0 to 1
    if (n.member == "color") return vec4Of({0, 0, 0, 0});
    if (n.member == "start") return scalarValue(0.0f);
    if (n.member == "density" || n.member == "end" || n.member == "scale") return scalarValue(1.0f);
  }
  return std::nullopt;
}

BuiltinValue vectorArray(glm::vec4 value) {
  BuiltinValue v = vectorValue(value, 4);
  v.vectorArray.assign(8, value);
  return v;
}

}  // namespace

std::optional<BuiltinValue> legacyUniformValue(std::string_view name, const FrameUniforms& f) {
  if (auto m = legacyMatrix(name, f)) return matrixValue(*m);
  if (name == "gl_NormalMatrix") return matrixValue(glm::transpose(glm::inverse(f.view * f.model)));
  if (name == "gl_NormalScale") return scalarValue(1.0f);
  if (name.starts_with("gl_TextureMatrix")) {  // every form of the identity is the identity
    BuiltinValue v = matrixValue(glm::mat4(1.0f));
    v.matrixArray.assign(8, glm::mat4(1.0f));
    return v;
  }
  Indexed n = splitName(name);
  if (n.base == "gl_LightSource" && n.indexed) return lightSource(n.index, n.member, f);
  if (n.base == "gl_FrontMaterial" || n.base == "gl_BackMaterial") return material(n.member, f);
  if (n.base.ends_with("LightModelProduct") || n.base.ends_with("LightProduct")) return products(n, f);
  // Arrays of vec4 planes: texture-coordinate generation planes as GL initialises them.
  if (n.base == "gl_ClipPlane" || n.base == "gl_TextureEnvColor") return vectorArray({0, 0, 0, 0});
  if (n.base.starts_with("gl_EyePlane") || n.base.starts_with("gl_ObjectPlane")) {
    char axis = n.base.back();
    return vectorArray(axis == 'S' ? glm::vec4(1, 0, 0, 0) : axis == 'T' ? glm::vec4(0, 1, 0, 0) : glm::vec4(0));
  }
  return parameters(n, f);
}

std::vector<BuiltinUniformDoc> legacyUniformDocs() {
  return {
      {"gl_ModelViewMatrix, gl_ProjectionMatrix, gl_ModelViewProjectionMatrix (and their Inverse, Transpose, "
       "InverseTranspose)", "mat4", "as uModelView, uProjection, uModelViewProjection"},
      {"gl_NormalMatrix", "mat3", "as uNormalMatrix"},
      {"gl_NormalScale", "float", "1"},
      {"gl_TextureMatrix[i] (and Inverse, Transpose, InverseTranspose)", "mat4[8]", "identity"},
      {"gl_LightSource[i].position", "vec4", "eye space: (direction toward the light, 0), or (position, 1) for a point light; "
       "(0, 0, 1, 0) for lights the scene lacks"},
      {"gl_LightSource[i].diffuse, .specular", "vec4", "(light colour, 1); black for lights the scene lacks"},
      {"gl_LightSource[i].ambient", "vec4", "(0, 0, 0, 1) (the ambient is in gl_LightModel)"},
      {"gl_LightSource[i].halfVector", "vec4", "(normalize(L + (0, 0, 1)), 0)"},
      {"gl_LightSource[i].spot*, *Attenuation", "float/vec3", "GL defaults: no spot cone (cutoff 180), attenuation 1, 0, 0"},
      {"gl_LightModel.ambient", "vec4", "(ambient, 1)"},
      {"gl_FrontMaterial / gl_BackMaterial .ambient, .diffuse", "vec4", "(object colour, 1)"},
      {"gl_FrontMaterial / gl_BackMaterial .specular, .emission, .shininess", "vec4/float",
       "(1, 1, 1, 1), (0, 0, 0, 1), the shininess"},
      {"gl_FrontLightModelProduct.sceneColor", "vec4", "(object colour * ambient, 1)"},
      {"gl_FrontLightProduct[i] .ambient, .diffuse, .specular", "vec4",
       "(0, 0, 0, 1), object colour * light colour, light colour"},
      {"gl_Point.*, gl_Fog.*", "float/vec4", "GL defaults (size 1; fog black, density 1, start 0, end 1)"},
      {"gl_ClipPlane[i], gl_TextureEnvColor[i], gl_EyePlane*/gl_ObjectPlane*[i]", "vec4[8]",
       "0; S planes (1, 0, 0, 0), T planes (0, 1, 0, 0), as GL initialises them"},
  };
}

}  // namespace pipette::pipeline
