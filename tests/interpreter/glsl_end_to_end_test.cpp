// End to end: GLSL compiled by the frontend, run by the interpreter's StageRunner, outputs
// compared with the same mathematics evaluated on the host with GLM. Every program runs
// both as glslang emits it and after spirv-opt's performance passes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <spirv/unified1/spirv.hpp>

#include "frontend/glsl_compiler.hpp"
#include "frontend/uniform_data.hpp"
#include "interpreter/stage_runner.hpp"
#include "tests/interpreter/helpers/glsl_program.hpp"

namespace pipette::test {
namespace {

using frontend::ShaderStage;

class EndToEnd : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Unoptimized_Optimized, EndToEnd, ::testing::Values(false, true));

// shaders/examples/<name>: the lecture's shaders themselves, not copies.
std::string readExample(const std::string& name) {
  std::ifstream in(std::string(PIPETTE_SOURCE_DIR) + "/shaders/examples/" + name, std::ios::binary);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_FALSE(text.empty()) << "cannot read shaders/examples/" << name;
  return text;
}

// The lecture's Blinn-Phong (shaders/examples/phong.frag) against the same formula on the host.
TEST_P(EndToEnd, BlinnPhongMatchesHost) {
  GlslProgram p = compileGlsl(readExample("phong.frag"), ShaderStage::Fragment, GetParam(), "phong.frag");
  ASSERT_TRUE(p.module);
  frontend::UniformData u(p.compiled.reflection);
  glm::vec3 lightDir(0.3f, 0.8f, 0.5f), lightColor(1.0f, 0.9f, 0.8f), ambient(0.05f, 0.05f, 0.1f);
  float shininess = 24.0f;
  std::string error;
  ASSERT_TRUE(u.set("uLightDir", std::span<const float>(glm::value_ptr(lightDir), 3), &error)) << error;
  ASSERT_TRUE(u.set("uLightColor", std::span<const float>(glm::value_ptr(lightColor), 3), &error)) << error;
  ASSERT_TRUE(u.set("uAmbient", std::span<const float>(glm::value_ptr(ambient), 3), &error)) << error;
  ASSERT_TRUE(u.set("uShininess", std::span<const float>(&shininess, 1), &error)) << error;
  interp::StageRunner runner(p.module);
  bindUniforms(runner, u);
  const uint32_t n = 37;  // not a multiple of the batch width
  runner.resize(n);
  std::vector<glm::vec3> normals, positions, colors;
  for (uint32_t i = 0; i < n; ++i) {
    float t = float(i) / n;
    normals.push_back({std::sin(6.0f * t), std::cos(5.0f * t), 0.5f + t});  // some face away
    positions.push_back({t - 0.5f, 0.3f * t, -2.0f - t});
    colors.push_back({0.9f - 0.5f * t, 0.4f, 0.2f + 0.6f * t});
    ASSERT_TRUE(runner.setInput("vNormal", i, std::span<const float>(&normals[i].x, 3), &error)) << error;
    ASSERT_TRUE(runner.setInput("vViewPosition", i, std::span<const float>(&positions[i].x, 3), &error)) << error;
    ASSERT_TRUE(runner.setInput("vColor", i, std::span<const float>(&colors[i].x, 3), &error)) << error;
  }
  ASSERT_TRUE(runner.run().ok);
  int facingAway = 0;
  for (uint32_t i = 0; i < n; ++i) {
    glm::vec3 nn = glm::normalize(normals[i]), l = glm::normalize(lightDir);
    glm::vec3 h = glm::normalize(l + glm::normalize(-positions[i]));
    float diffuse = std::max(glm::dot(nn, l), 0.0f);
    float specular = diffuse > 0.0f ? std::pow(std::max(glm::dot(nn, h), 0.0f), shininess) : 0.0f;
    facingAway += diffuse == 0.0f;
    glm::vec3 expected = colors[i] * (ambient + lightColor * diffuse) + lightColor * specular;
    std::vector<float> out = runner.output("fragColor", i);
    ASSERT_EQ(out.size(), 4u);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], expected[c], 1e-5f) << "invocation " << i;
    EXPECT_EQ(out[3], 1.0f);
  }
  EXPECT_GT(facingAway, 0) << "the inputs should take both sides of phong.frag's diffuse > 0 branch";
}

// The lecture's Phong vertex stage (shaders/examples/phong.vert) against GLM.
TEST_P(EndToEnd, VertexTransformMatchesGlm) {
  GlslProgram p = compileGlsl(readExample("phong.vert"), ShaderStage::Vertex, GetParam(), "phong.vert");
  ASSERT_TRUE(p.module);
  glm::mat4 modelView = glm::translate(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.2f, 1.0f, 0.1f)), glm::vec3(0, 0, -4));
  glm::mat4 projection = glm::perspective(0.8f, 1.5f, 0.1f, 50.0f);
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
  frontend::UniformData u(p.compiled.reflection);
  ASSERT_TRUE(u.set("uModelView", std::span<const float>(glm::value_ptr(modelView), 16)));
  ASSERT_TRUE(u.set("uProjection", std::span<const float>(glm::value_ptr(projection), 16)));
  ASSERT_TRUE(u.set("uNormalMatrix", std::span<const float>(glm::value_ptr(normalMatrix), 9)));
  interp::StageRunner runner(p.module);
  bindUniforms(runner, u);
  runner.resize(20);
  // Position, normal and colour of vertex i.
  auto inputsOf = [](uint32_t i) {
    return std::array<glm::vec3, 3>{glm::vec3(i * 0.1f, 1.0f - i * 0.05f, 0.3f), glm::vec3(0.0f, 1.0f, i * 0.2f),
                                    glm::vec3(0.5f, i * 0.05f, 1.0f)};
  };
  for (uint32_t i = 0; i < 20; ++i) {
    const auto [pos, nrm, col] = inputsOf(i);
    ASSERT_TRUE(runner.setInput("aPosition", i, std::span<const float>(&pos.x, 3)));
    ASSERT_TRUE(runner.setInput("aNormal", i, std::span<const float>(&nrm.x, 3)));
    ASSERT_TRUE(runner.setInput("aColor", i, std::span<const float>(&col.x, 3)));
  }
  ASSERT_TRUE(runner.run().ok);
  for (uint32_t i = 0; i < 20; ++i) {
    const auto [pos, nrm, col] = inputsOf(i);
    glm::vec4 view = modelView * glm::vec4(pos, 1.0f), clip = projection * view;
    glm::vec3 n = normalMatrix * nrm;
    std::vector<float> position = runner.builtInOutput(spv::BuiltInPosition, i);
    std::vector<float> normal = runner.output("vNormal", i), viewPosition = runner.output("vViewPosition", i);
    std::vector<float> color = runner.output("vColor", i);
    ASSERT_EQ(position.size(), 4u);
    ASSERT_EQ(normal.size(), 3u);
    ASSERT_EQ(viewPosition.size(), 3u);
    ASSERT_EQ(color.size(), 3u);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(position[c], clip[c], 1e-4f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(normal[c], n[c], 1e-5f);
      EXPECT_NEAR(viewPosition[c], view[c], 1e-5f);
      EXPECT_EQ(color[c], col[c]);
    }
  }
}

// The control flow of kControlFlowShader (glsl_program.hpp) on the host.
void classifyOnHost(int n, int& kind, float& acc) {
  kind = 0;
  if (n < 0) { kind = -1; return; }
  for (int i = 0; i < 100; ++i) {
    if (i >= n) break;
    if (i % 3 == 1) continue;
    acc += float(i);
  }
  switch (n % 4) {
    case 0: kind = 10; [[fallthrough]];
    case 1: kind += 1; break;
    case 2: kind = 20; break;
    default: kind = 30;
  }
}

TEST_P(EndToEnd, DivergentControlFlowMatchesHost) {
  GlslProgram p = compileGlsl(kControlFlowShader, ShaderStage::Fragment, GetParam());
  ASSERT_TRUE(p.module);
  interp::StageRunner runner(p.module);
  runner.resize(48);
  for (uint32_t i = 0; i < 48; ++i) {
    float x = float(int(i) - 5);
    ASSERT_TRUE(runner.setInput("vX", i, std::span<const float>(&x, 1)));
  }
  ASSERT_TRUE(runner.run().ok);
  for (uint32_t i = 0; i < 48; ++i) {
    int n = int(i) - 5;
    EXPECT_EQ(runner.discarded(i), n == 13) << n;
    if (n == 13) continue;
    int kind;
    float acc = 0.5f;
    classifyOnHost(n, kind, acc);
    std::vector<float> out = runner.output("fragColor", i);
    EXPECT_EQ(out[0], float(kind)) << "n = " << n;
    EXPECT_EQ(out[1], acc) << "n = " << n;
  }
}

// Lanes that return early from main keep the output they wrote: a later store by the other
// lanes (forwarded into the output's words when the value is built right before it) must not
// reach them, even though every lane still running takes part in it.
TEST_P(EndToEnd, EarlyReturnFromMainKeepsTheOutput) {
  GlslProgram p = compileGlsl(kEarlyReturnShader, ShaderStage::Fragment, GetParam());
  ASSERT_TRUE(p.module);
  interp::StageRunner runner(p.module);
  runner.resize(32);
  for (uint32_t i = 0; i < 32; ++i) {
    float x = float(i);
    ASSERT_TRUE(runner.setInput("vX", i, std::span<const float>(&x, 1)));
  }
  ASSERT_TRUE(runner.run().ok);
  for (uint32_t i = 0; i < 32; ++i) {
    std::vector<float> expected = i < 5 ? std::vector<float>{1, 2, 3, 4}
                                        : std::vector<float>{float(i), float(i), 0, 1};
    EXPECT_EQ(runner.output("fragColor", i), expected) << "invocation " << i;
  }
}

TEST_P(EndToEnd, ArraysOfStructsOfArraysWithDynamicIndices) {
  GlslProgram p = compileGlsl(R"(#version 330 core
struct Light { vec3 color; float weights[3]; };
uniform Light uLights[4];
flat in int vIndex;
out vec4 fragColor;
void main() {
  Light local[2];
  local[0] = uLights[vIndex];
  local[1] = uLights[3 - vIndex];
  int k = vIndex % 3;
  local[1].weights[k] *= 2.0;
  mat3 m = mat3(local[0].color, local[1].color, vec3(local[1].weights[k], 0.0, 1.0));
  fragColor = vec4(m[vIndex % 3][k] + local[1].weights[k], determinant(m), local[0].weights[2 - k], 1.0);
}
)", ShaderStage::Fragment, GetParam());
  ASSERT_TRUE(p.module);
  frontend::UniformData u(p.compiled.reflection);
  glm::vec3 colors[4];
  float weights[4][3];
  for (int i = 0; i < 4; ++i) {
    colors[i] = glm::vec3(i + 1.0f, i * 0.5f, 2.0f - i);
    for (int w = 0; w < 3; ++w) weights[i][w] = 10.0f * i + w;
    std::string error;
    ASSERT_TRUE(u.set("uLights[" + std::to_string(i) + "].color", std::span<const float>(&colors[i].x, 3), &error)) << error;
    ASSERT_TRUE(u.set("uLights[" + std::to_string(i) + "].weights", std::span<const float>(weights[i], 3), &error)) << error;
  }
  interp::StageRunner runner(p.module);
  bindUniforms(runner, u);
  runner.resize(16);
  for (uint32_t i = 0; i < 16; ++i) {
    float index = float(i % 4);
    ASSERT_TRUE(runner.setInput("vIndex", i, std::span<const float>(&index, 1)));
  }
  ASSERT_TRUE(runner.run().ok);
  for (uint32_t i = 0; i < 16; ++i) {
    int index = i % 4, k = index % 3;
    float w1[3] = {weights[3 - index][0], weights[3 - index][1], weights[3 - index][2]};
    w1[k] *= 2.0f;
    glm::mat3 m(colors[index], colors[3 - index], glm::vec3(w1[k], 0.0f, 1.0f));
    std::vector<float> out = runner.output("fragColor", i);
    EXPECT_FLOAT_EQ(out[0], m[index % 3][k] + w1[k]) << i;
    EXPECT_NEAR(out[1], glm::determinant(m), 1e-3f) << i;
    EXPECT_FLOAT_EQ(out[2], weights[index][2 - k]) << i;
  }
}

TEST_P(EndToEnd, IntegerAndBitOperations) {
  GlslProgram p = compileGlsl(R"(#version 400 core
flat in ivec2 vA;
flat in uvec2 vB;
out vec4 fragColor;
void main() {
  int q = vA.x / vA.y;
  int r = vA.x % vA.y;
  uint bits = (vB.x << 3u) ^ (vB.y >> 1u) | (vB.x & 0xF0u);
  int msb = findMSB(vA.x);
  fragColor = vec4(float(q), float(r), float(bits), float(msb) + float(bitCount(vB.y)));
}
)", ShaderStage::Fragment, GetParam());
  ASSERT_TRUE(p.module);
  interp::StageRunner runner(p.module);
  runner.resize(8);
  for (uint32_t i = 0; i < 8; ++i) {
    float a[2] = {float(17 + int(i) * 9), float(int(i) + 2)};
    float b[2] = {float(i * 37 + 5), float(i * 1001)};
    ASSERT_TRUE(runner.setInput("vA", i, std::span<const float>(a, 2)));
    ASSERT_TRUE(runner.setInput("vB", i, std::span<const float>(b, 2)));
  }
  ASSERT_TRUE(runner.run().ok);
  for (uint32_t i = 0; i < 8; ++i) {
    int ax = 17 + int(i) * 9, ay = int(i) + 2;
    uint32_t bx = i * 37 + 5, by = i * 1001;
    uint32_t bits = ((bx << 3u) ^ (by >> 1u)) | (bx & 0xF0u);
    int msb = 31 - __builtin_clz(uint32_t(ax));
    std::vector<float> out = runner.output("fragColor", i);
    EXPECT_EQ(out[0], float(ax / ay));
    EXPECT_EQ(out[1], float(ax % ay));
    EXPECT_EQ(out[2], float(bits));
    EXPECT_EQ(out[3], float(msb + __builtin_popcount(by)));
  }
}

TEST_P(EndToEnd, LegacyShaderWithFixedFunctionMatrix) {
  GlslProgram p = compileGlsl(R"(#version 110
varying vec4 color;
void main() {
  color = gl_Color * 0.5;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
)", ShaderStage::Vertex, GetParam());
  ASSERT_TRUE(p.module);
  frontend::UniformData u(p.compiled.reflection);
  glm::mat4 mvp = glm::ortho(0.0f, 250.0f, 0.0f, 250.0f, -1.0f, 1.0f);
  std::string error;
  ASSERT_TRUE(u.set("pipette_ModelViewProjectionMatrix", std::span<const float>(glm::value_ptr(mvp), 16), &error)) << error;
  interp::StageRunner runner(p.module);
  bindUniforms(runner, u);
  runner.resize(3);
  float vertex[4] = {125.0f, 50.0f, 0.0f, 1.0f}, color[4] = {1.0f, 0.5f, 0.25f, 1.0f};
  ASSERT_TRUE(runner.setInput("pipette_Vertex", 1, vertex, &error)) << error;
  ASSERT_TRUE(runner.setInput("pipette_Color", 1, color, &error)) << error;
  ASSERT_TRUE(runner.run().ok);
  std::vector<float> position = runner.builtInOutput(spv::BuiltInPosition, 1);
  ASSERT_EQ(position.size(), 4u);
  EXPECT_NEAR(position[0], 0.0f, 1e-6f);
  EXPECT_NEAR(position[1], -0.6f, 1e-6f);
  EXPECT_EQ(runner.output("color", 1), (std::vector<float>{0.5f, 0.25f, 0.125f, 0.5f}));
}

TEST(EndToEndLimits, AbsurdArraysAreRefusedWhenTheModuleLoads) {
  frontend::CompiledShader c = frontend::compileShader({"huge.frag", R"(#version 330 core
uniform int uIndex;
out vec4 fragColor;
void main() {
  float a[1000000], b[1000000], c[1000000], d[1000000], e[1000000];
  a[uIndex] = 1.0; b[uIndex] = 2.0; c[uIndex] = 3.0; d[uIndex] = 4.0; e[uIndex] = 5.0;
  fragColor = vec4(a[uIndex + 1] + b[uIndex + 1] + c[uIndex] + d[uIndex] + e[uIndex]);
}
)", ShaderStage::Fragment});
  ASSERT_TRUE(c.ok) << frontend::formatDiagnostics(c.diagnostics);
  interp::DecodeResult r = interp::decodeModule(c.spirv);
  ASSERT_TRUE(r.error.has_value());
  EXPECT_NE(r.error->message.find("KiB per invocation"), std::string::npos) << r.error->message;
}

TEST(EndToEndBudget, RunawayLoopNamesTheStudentsLine) {
  GlslProgram p = compileGlsl(R"(#version 330 core
uniform float uLimit;
out vec4 fragColor;
void main() {
  float x = 0.0;
  while (x < uLimit) {
    x += 0.0;
  }
  fragColor = vec4(x);
}
)", ShaderStage::Fragment, false, "student.frag");
  ASSERT_TRUE(p.module);
  frontend::UniformData u(p.compiled.reflection);
  float limit = 1.0f;
  ASSERT_TRUE(u.set("uLimit", std::span<const float>(&limit, 1)));
  interp::StageRunner runner(p.module);
  bindUniforms(runner, u);
  runner.resize(4);
  interp::RunResult r = runner.run();
  ASSERT_FALSE(r.ok);
  std::string where = p.module->describeLine(r.sourceLine);
  EXPECT_EQ(where.rfind("student.frag:", 0), 0u) << where;
  int line = std::atoi(where.c_str() + std::string("student.frag:").size());
  EXPECT_GE(line, 6);
  EXPECT_LE(line, 8);
}

}  // namespace
}  // namespace pipette::test
