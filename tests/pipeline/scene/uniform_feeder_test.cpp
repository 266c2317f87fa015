// The uniform feeder on real shaders: each naming convention (lecture, glslViewer, Shadertoy,
// legacy gl_) gets the values computed on the host with GLM, fitted to the declared type;
// unknown names and wrong types are reported. Also the attribute name rules.
#include <gtest/gtest.h>

#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "frontend/glsl_compiler.hpp"
#include "frontend/uniform_data.hpp"
#include "pipeline/scene/attribute_binder.hpp"
#include "pipeline/scene/uniform_feeder.hpp"

namespace pipette::pipeline {
namespace {

namespace fe = pipette::frontend;

fe::CompiledShader compileVertex(const std::string& text) {
  fe::CompiledShader s = fe::compileShader({"feeder.vert", text, fe::ShaderStage::Vertex});
  EXPECT_TRUE(s.ok) << fe::formatDiagnostics(s.diagnostics);
  return s;
}

// The components of `name` read back from the block's bytes, column by column.
std::vector<float> readBack(const fe::UniformData& data, const fe::Reflection& r, const std::string& name) {
  const fe::UniformVariable* u = r.findUniform(name);
  EXPECT_NE(u, nullptr) << name;
  if (!u) return {};
  std::vector<float> out;
  for (int c = 0; c < u->columns; ++c)
    for (int row = 0; row < u->componentCount; ++row) {
      uint32_t at = u->offset + (u->columns > 1 ? c * u->matrixStride : 0) + 4 * row;
      float v;
      std::memcpy(&v, data.bytes().data() + at, 4);
      out.push_back(v);
    }
  return out;
}

std::vector<float> columns(const glm::mat4& m, int n) {
  std::vector<float> out;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r) out.push_back(m[c][r]);
  return out;
}

void expectNear(const std::vector<float>& got, const std::vector<float>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-5f) << what << " component " << i;
}

FrameUniforms sampleFrame() {
  FrameUniforms f;
  f.model = glm::rotate(glm::translate(glm::mat4(1), {0.5f, -0.25f, 0.0f}), 0.4f, glm::vec3(0, 1, 0));
  f.model = glm::scale(f.model, {1.0f, 2.0f, 1.0f});  // non-uniform: the normal matrix is not mat3(modelView)
  f.view = glm::lookAt(glm::vec3(1, 2, 4), glm::vec3(0), glm::vec3(0, 1, 0));
  f.projection = glm::perspective(0.8f, 1.5f, 0.1f, 50.0f);
  f.cameraPosition = {1, 2, 4};
  f.lights = {Light{LightKind::Directional, {0, 0, 2}, {}, {0.9f, 0.8f, 0.7f}}};
  f.resolution = {640, 480};
  f.time = 2.5f;
  f.objectColor = {0.1f, 0.2f, 0.3f};
  f.shininess = 20.0f;
  return f;
}

TEST(UniformFeeder, LectureStyle) {
  fe::CompiledShader s = compileVertex(R"(#version 330 core
    layout(location = 0) in vec3 aPosition;
    uniform mat4 uModel, uView, uProjection, uModelView, uMVP;
    uniform mat3 uNormalMatrix;
    uniform vec3 uLightDir, uLightColor, uCameraPos, uObjectColor;
    uniform float uShininess, uTime;
    uniform vec2 uResolution;
    void main() {
      gl_Position = uMVP * uModel * uView * uProjection * uModelView * vec4(uNormalMatrix * aPosition, 1.0)
                    + vec4(uLightDir + uLightColor + uCameraPos + uObjectColor, uShininess + uTime + uResolution.x);
    })");
  fe::UniformData data(s.reflection);
  FrameUniforms f = sampleFrame();
  FeedReport report = feedUniforms(data, s.reflection.uniforms, f);
  EXPECT_TRUE(report.unknown.empty());
  EXPECT_TRUE(report.wrongType.empty());
  glm::mat4 mv = f.view * f.model;
  expectNear(readBack(data, s.reflection, "uModel"), columns(f.model, 4), "uModel");
  expectNear(readBack(data, s.reflection, "uModelView"), columns(mv, 4), "uModelView");
  expectNear(readBack(data, s.reflection, "uMVP"), columns(f.projection * mv, 4), "uMVP");
  expectNear(readBack(data, s.reflection, "uNormalMatrix"), columns(glm::transpose(glm::inverse(mv)), 3), "normal");
  glm::vec3 l = glm::normalize(glm::vec3(f.view * glm::vec4(0, 0, 1, 0)));
  expectNear(readBack(data, s.reflection, "uLightDir"), {l.x, l.y, l.z}, "uLightDir (view space)");
  expectNear(readBack(data, s.reflection, "uLightColor"), {0.9f, 0.8f, 0.7f}, "uLightColor");
  expectNear(readBack(data, s.reflection, "uCameraPos"), {1, 2, 4}, "uCameraPos");
  expectNear(readBack(data, s.reflection, "uObjectColor"), {0.1f, 0.2f, 0.3f}, "uObjectColor");
  expectNear(readBack(data, s.reflection, "uShininess"), {20}, "uShininess");
  expectNear(readBack(data, s.reflection, "uTime"), {2.5f}, "uTime");
  expectNear(readBack(data, s.reflection, "uResolution"), {640, 480}, "uResolution");
}

TEST(UniformFeeder, GlslViewerAndShadertoyStyle) {
  fe::CompiledShader s = compileVertex(R"(#version 330 core
    uniform mat4 u_modelViewProjectionMatrix, u_modelMatrix, u_viewMatrix, u_projectionMatrix;
    uniform mat4 u_normalMatrix;  // declared mat4: gets the 4x4 inverse transpose
    uniform vec3 u_light, u_lightColor, u_camera;
    uniform vec2 u_resolution, u_mouse;
    uniform float u_time;
    uniform vec3 iResolution;
    uniform vec4 iMouse;
    uniform int iFrame;
    void main() {
      gl_Position = u_modelViewProjectionMatrix * u_modelMatrix * u_viewMatrix * u_projectionMatrix
                    * u_normalMatrix * vec4(u_light + u_lightColor + u_camera + iResolution, u_time)
                    + vec4(u_resolution, u_mouse) + iMouse + float(iFrame);
    })");
  fe::UniformData data(s.reflection);
  FrameUniforms f = sampleFrame();
  FeedReport report = feedUniforms(data, s.reflection.uniforms, f);
  EXPECT_TRUE(report.unknown.empty());
  EXPECT_TRUE(report.wrongType.empty());
  glm::mat4 mv = f.view * f.model;
  expectNear(readBack(data, s.reflection, "u_modelViewProjectionMatrix"), columns(f.projection * mv, 4), "mvp");
  expectNear(readBack(data, s.reflection, "u_normalMatrix"), columns(glm::transpose(glm::inverse(mv)), 4), "normal4");
  expectNear(readBack(data, s.reflection, "u_camera"), {1, 2, 4}, "u_camera");
  expectNear(readBack(data, s.reflection, "u_resolution"), {640, 480}, "u_resolution");
  expectNear(readBack(data, s.reflection, "u_mouse"), {0, 0}, "u_mouse (FrameUniforms default)");
  expectNear(readBack(data, s.reflection, "iResolution"), {640, 480, 1}, "iResolution (z = pixel aspect)");
  expectNear(readBack(data, s.reflection, "iMouse"), {0, 0, 0, 0}, "iMouse before any click");
  expectNear(readBack(data, s.reflection, "u_time"), {2.5f}, "u_time");
  // A directional light's "position" is 10 units from the camera target toward it.
  expectNear(readBack(data, s.reflection, "u_light"), {0, 0, 10}, "u_light");
}

TEST(UniformFeeder, LegacyBuiltins) {
  fe::CompiledShader s = compileVertex(R"(#version 120
    void main() {
      vec3 n = gl_NormalMatrix * gl_Normal;
      gl_FrontColor = gl_FrontMaterial.diffuse * max(dot(n, gl_LightSource[0].position.xyz), 0.0)
                      * gl_LightSource[0].diffuse + gl_LightModel.ambient;
      gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex + gl_ModelViewMatrix * gl_Vertex
                    + gl_ProjectionMatrix * gl_Vertex;
    })");
  fe::UniformData data(s.reflection);
  FrameUniforms f = sampleFrame();
  FeedReport report = feedUniforms(data, s.reflection.uniforms, f);
  for (const fe::UniformVariable* u : report.unknown) ADD_FAILURE() << "not fed: " << u->displayName;
  EXPECT_TRUE(report.wrongType.empty());
  glm::mat4 mv = f.view * f.model;
  expectNear(readBack(data, s.reflection, "pipette_ModelViewProjectionMatrix"), columns(f.projection * mv, 4), "mvp");
  expectNear(readBack(data, s.reflection, "pipette_ModelViewMatrix"), columns(mv, 4), "mv");
  expectNear(readBack(data, s.reflection, "pipette_NormalMatrix"), columns(glm::transpose(glm::inverse(mv)), 3), "nm");
  glm::vec3 l = glm::normalize(glm::vec3(f.view * glm::vec4(0, 0, 1, 0)));
  expectNear(readBack(data, s.reflection, "pipette_LightSource[0].position"), {l.x, l.y, l.z, 0}, "eye-space light");
  expectNear(readBack(data, s.reflection, "pipette_LightSource[1].diffuse"), {0, 0, 0, 1}, "light 1 is off");
  expectNear(readBack(data, s.reflection, "pipette_FrontMaterial.diffuse"), {0.1f, 0.2f, 0.3f, 1}, "material");
}

TEST(UniformFeeder, ReportsUnknownNamesAndWrongTypes) {
  fe::CompiledShader s = compileVertex(R"(#version 330 core
    uniform vec3 uTint;       // nothing feeds it
    uniform vec3 uTime;       // fed as a float: a wrong type
    uniform mat3 uModelView;  // mat3 of a mat4 is fine
    void main() { gl_Position = vec4(uModelView * (uTint + uTime), 1.0); })");
  fe::UniformData data(s.reflection);
  FeedReport report = feedUniforms(data, s.reflection.uniforms, sampleFrame());
  ASSERT_EQ(report.unknown.size(), 1u);
  EXPECT_EQ(report.unknown[0]->displayName, "uTint");
  ASSERT_EQ(report.wrongType.size(), 1u);
  EXPECT_EQ(report.wrongType[0].uniform->displayName, "uTime");
  EXPECT_EQ(report.fed, std::vector<std::string>{"uModelView"});
}

TEST(UniformFeeder, LightArraysAndCount) {
  FrameUniforms f = sampleFrame();
  f.lights.push_back(Light{LightKind::Point, {}, {3, 4, 5}, {0.25f, 0.5f, 1.0f}});
  auto color = builtinUniformValue("uLights[1].color", f);
  ASSERT_TRUE(color);
  EXPECT_EQ(glm::vec3(color->vector), glm::vec3(0.25f, 0.5f, 1.0f));
  auto position = builtinUniformValue("lights[1].position", f);
  ASSERT_TRUE(position);
  EXPECT_EQ(glm::vec3(position->vector), glm::vec3(3, 4, 5));
  EXPECT_EQ(builtinUniformValue("uLightCount", f)->scalar, 2.0f);
  EXPECT_FALSE(builtinUniformValue("uLights[1].radius", f));
  EXPECT_FALSE(builtinUniformValue("uSomethingElse", f));
}

TEST(AttributeNames, EveryConvention) {
  for (const char* n : {"aPosition", "a_position", "inPosition", "in_position", "position", "aPos", "vPosition",
                        "vertexPosition", "pipette_Vertex"})
    EXPECT_EQ(attributeForName(n), MeshAttribute::Position) << n;
  for (const char* n : {"aNormal", "a_normal", "inNormal", "normal", "pipette_Normal"})
    EXPECT_EQ(attributeForName(n), MeshAttribute::Normal) << n;
  for (const char* n : {"aColor", "a_color", "aColour", "inColor", "color", "pipette_Color"})
    EXPECT_EQ(attributeForName(n), MeshAttribute::Color) << n;
  for (const char* n : {"aTexCoord", "a_texcoord", "aTexCoords", "aUV", "uv", "texcoord", "inTexCoord",
                        "pipette_MultiTexCoord0"})
    EXPECT_EQ(attributeForName(n), MeshAttribute::TexCoord) << n;
  EXPECT_EQ(attributeForName("aTangent"), MeshAttribute::Tangent);
  for (const char* n : {"aWeight", "a", "foo", "pipette_MultiTexCoord1"})
    EXPECT_EQ(attributeForName(n), MeshAttribute::None) << n;
}

TEST(AttributeBinding, ByNameThenExplicitLocationElseWarning) {
  fe::CompiledShader s = compileVertex(R"(#version 330 core
    in vec3 a_position;                     // by name
    layout(location = 3) in vec2 corner;    // by location: texcoord
    in float weight;                        // neither: a warning
    void main() { gl_Position = vec4(a_position + vec3(corner, weight), 1.0); })");
  Mesh mesh = makeCube();
  std::vector<fe::Diagnostic> diagnostics;
  std::vector<AttributeStream> streams = bindMeshAttributes(s, mesh, diagnostics);
  ASSERT_EQ(streams.size(), 2u);
  EXPECT_EQ(streams[0].name, "a_position");
  EXPECT_EQ(streams[0].components, 3u);
  EXPECT_EQ(streams[0].floats.size(), mesh.vertices.size() * 3);
  EXPECT_EQ(streams[1].name, "corner");
  EXPECT_EQ(streams[1].components, 2u);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].severity, fe::Severity::Warning);
  EXPECT_EQ(diagnostics[0].line, 4);
  EXPECT_NE(diagnostics[0].message.find("'weight'"), std::string::npos);
}

}  // namespace
}  // namespace pipette::pipeline
