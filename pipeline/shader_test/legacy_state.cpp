// Fixed-function matrices as the GL 2.1 specification builds them (section 2.11.2) and the
// derived state of section 2.20 (GLSL 1.20 section 7.5): normal matrix = inverse transpose of
// the modelview's upper 3x3, products of light and material defaults.
#include "pipeline/shader_test/legacy_state.hpp"

#include <set>
#include <string>
#include <vector>

#include "frontend/legacy_builtins.hpp"

namespace pipette::shader_test {

// A block and the names it declares (display names: gl_...), looked up once per write.
struct LegacyUniformTarget {
  frontend::UniformData& data;
  std::set<std::string> names;
};

namespace {

using Target = LegacyUniformTarget;

// Sets `name` (a lowered pipette_ name) when the block declares it; values column-major.
void put(Target& t, const std::string& name, const std::vector<float>& values) {
  std::string display = frontend::legacyDisplayName(name);
  if (t.names.count(display)) t.data.set(display, values);
}

std::vector<float> flatten(const glm::dmat4& m) {
  std::vector<float> v;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) v.push_back(static_cast<float>(m[c][r]));
  return v;
}

std::vector<float> flatten(const glm::vec4& a) { return {a.x, a.y, a.z, a.w}; }

// name, name + "Inverse", "Transpose", "InverseTranspose", as GLSL 1.20 declares them.
void putMatrixFamily(Target& data, const std::string& base, const glm::dmat4& m) {
  put(data, base, flatten(m));
  put(data, base + "Inverse", flatten(glm::inverse(m)));
  put(data, base + "Transpose", flatten(glm::transpose(m)));
  put(data, base + "InverseTranspose", flatten(glm::transpose(glm::inverse(m))));
}

}  // namespace

void LegacyState::ortho(double l, double r, double b, double t, double n, double f) {
  glm::dmat4 m(1.0);
  m[0][0] = 2.0 / (r - l);
  m[1][1] = 2.0 / (t - b);
  m[2][2] = -2.0 / (f - n);
  m[3][0] = -(r + l) / (r - l);
  m[3][1] = -(t + b) / (t - b);
  m[3][2] = -(f + n) / (f - n);
  projection_ = m;
  modelView_ = glm::dmat4(1.0);
}

void LegacyState::frustum(double l, double r, double b, double t, double n, double f) {
  glm::dmat4 m(0.0);
  m[0][0] = 2.0 * n / (r - l);
  m[1][1] = 2.0 * n / (t - b);
  m[2][0] = (r + l) / (r - l);
  m[2][1] = (t + b) / (t - b);
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1.0;
  m[3][2] = -2.0 * f * n / (f - n);
  projection_ = m;
  modelView_ = glm::dmat4(1.0);
}

void LegacyState::setClipPlane(int index, const glm::dvec4& plane) {
  if (index < 0 || index >= 8) return;
  // A plane p transforms as a row vector: p_eye = p * inverse(M).
  clipPlanes_[size_t(index)] = plane * glm::inverse(modelView_);
}

void LegacyState::enableClipPlane(int index, bool on) {
  if (index < 0 || index >= 8) return;
  if (on) clipEnabled_ |= uint8_t(1u << index);
  else clipEnabled_ &= uint8_t(~(1u << index));
}

std::array<glm::vec4, 8> LegacyState::eyeClipPlanes() const {
  std::array<glm::vec4, 8> out;
  for (size_t i = 0; i < 8; ++i) out[i] = glm::vec4(clipPlanes_[i]);
  return out;
}

void LegacyState::writeUniforms(frontend::UniformData& data) const {
  LegacyUniformTarget t{data, {}};
  for (const std::string& n : data.names())
    if (n.starts_with("gl_")) t.names.insert(n);
  if (t.names.empty()) return;
  writeMatrices(t);
  writeLighting(t);
  writeMisc(t);
}

void LegacyState::writeMatrices(LegacyUniformTarget& data) const {
  putMatrixFamily(data, "pipette_ModelViewMatrix", modelView_);
  putMatrixFamily(data, "pipette_ProjectionMatrix", projection_);
  putMatrixFamily(data, "pipette_ModelViewProjectionMatrix", projection_ * modelView_);
  std::vector<float> identities, textureMatrices;
  for (int i = 0; i < 8; ++i) {
    std::vector<float> m = flatten(glm::dmat4(1.0));
    identities.insert(identities.end(), m.begin(), m.end());
  }
  for (const char* suffix : {"", "Inverse", "Transpose", "InverseTranspose"})
    put(data, std::string("pipette_TextureMatrix") + suffix, identities);
  glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(modelView_)));
  std::vector<float> n;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) n.push_back(static_cast<float>(normal[c][r]));
  put(data, "pipette_NormalMatrix", n);
  put(data, "pipette_NormalScale", {1.0f});
  std::vector<float> planes;
  for (const glm::vec4& p : eyeClipPlanes()) {
    std::vector<float> v = flatten(p);
    planes.insert(planes.end(), v.begin(), v.end());
  }
  put(data, "pipette_ClipPlane", planes);
}

// GL's initial lighting state (GL 2.1 table 6.9-6.11): light 0 white, the others black,
// material ambient 0.2 and diffuse 0.8, light model ambient 0.2.
void LegacyState::writeLighting(LegacyUniformTarget& data) const {
  const glm::vec4 black(0, 0, 0, 1), white(1.0f), matAmbient(0.2f, 0.2f, 0.2f, 1), matDiffuse(0.8f, 0.8f, 0.8f, 1);
  const glm::vec4 modelAmbient(0.2f, 0.2f, 0.2f, 1);
  for (int i = 0; i < 8; ++i) {
    const std::string l = "pipette_LightSource[" + std::to_string(i) + "].";
    const glm::vec4 colour = i == 0 ? white : black;
    put(data, l + "ambient", flatten(black));
    put(data, l + "diffuse", flatten(colour));
    put(data, l + "specular", flatten(colour));
    put(data, l + "position", {0, 0, 1, 0});
    put(data, l + "halfVector", {0, 0, 1, 0});
    put(data, l + "spotDirection", {0, 0, -1});
    put(data, l + "spotExponent", {0});
    put(data, l + "spotCutoff", {180});
    put(data, l + "spotCosCutoff", {-1});
    put(data, l + "constantAttenuation", {1});
    put(data, l + "linearAttenuation", {0});
    put(data, l + "quadraticAttenuation", {0});
    for (const char* side : {"pipette_FrontLightProduct[", "pipette_BackLightProduct["}) {
      const std::string p = side + std::to_string(i) + "].";
      put(data, p + "ambient", flatten(matAmbient * black));
      put(data, p + "diffuse", flatten(matDiffuse * colour));
      put(data, p + "specular", flatten(black * colour));
    }
  }
  for (const char* m : {"pipette_FrontMaterial.", "pipette_BackMaterial."}) {
    put(data, std::string(m) + "emission", flatten(black));
    put(data, std::string(m) + "ambient", flatten(matAmbient));
    put(data, std::string(m) + "diffuse", flatten(matDiffuse));
    put(data, std::string(m) + "specular", flatten(black));
    put(data, std::string(m) + "shininess", {0});
  }
  put(data, "pipette_LightModel.ambient", flatten(modelAmbient));
  const glm::vec4 scene = glm::vec4(glm::vec3(modelAmbient * matAmbient), matDiffuse.a);
  put(data, "pipette_FrontLightModelProduct.sceneColor", flatten(scene));
  put(data, "pipette_BackLightModelProduct.sceneColor", flatten(scene));
}

void LegacyState::writeMisc(LegacyUniformTarget& data) const {
  put(data, "pipette_DepthRange.near", {0});  // glDepthRange(0, 1)
  put(data, "pipette_DepthRange.far", {1});
  put(data, "pipette_DepthRange.diff", {1});
  put(data, "pipette_Point.size", {1});
  put(data, "pipette_Point.sizeMin", {0});
  put(data, "pipette_Point.sizeMax", {255});
  put(data, "pipette_Point.fadeThresholdSize", {1});
  put(data, "pipette_Point.distanceConstantAttenuation", {1});
  put(data, "pipette_Point.distanceLinearAttenuation", {0});
  put(data, "pipette_Point.distanceQuadraticAttenuation", {0});
  put(data, "pipette_Fog.color", {0, 0, 0, 0});
  put(data, "pipette_Fog.density", {1});
  put(data, "pipette_Fog.start", {0});
  put(data, "pipette_Fog.end", {1});
  put(data, "pipette_Fog.scale", {1});
  std::vector<float> s, t, zero;
  for (int i = 0; i < 8; ++i) {
    s.insert(s.end(), {1, 0, 0, 0});
    t.insert(t.end(), {0, 1, 0, 0});
    zero.insert(zero.end(), {0, 0, 0, 0});
  }
  for (const char* kind : {"pipette_EyePlane", "pipette_ObjectPlane"}) {
    put(data, std::string(kind) + "S", s);
    put(data, std::string(kind) + "T", t);
    put(data, std::string(kind) + "R", zero);
    put(data, std::string(kind) + "Q", zero);
  }
  put(data, "pipette_TextureEnvColor", zero);
}

}  // namespace pipette::shader_test
