// UniformData: bytes laid out per reflection, set by name with type and count checks, errors
// that list the names that exist and suggest the closest.
#include <gtest/gtest.h>

#include <cstring>

#include "frontend/uniform_data.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

const char* kShader = R"(#version 330 core
struct Light { vec3 dir; float intensity; };
uniform vec3 uLightDir;
uniform float uShininess;
uniform mat3 uNormalMatrix;
uniform mat2x3 uM23;
uniform float uWeights[4];
uniform Light uLights[2];
uniform bool uEnabled;
uniform int uCount;
uniform uint uMask;
layout(row_major) uniform Params { mat2 uRowMajor; vec4 uTint; };
out vec4 c;
void main() {
  float w = uWeights[0] + uLights[1].intensity + float(uCount) + float(uMask) + uM23[1].z + uRowMajor[0].y;
  c = vec4(uLightDir * uShininess * (uNormalMatrix * vec3(w)), uEnabled ? 1.0 : 0.0) * uTint;
}
)";

const Reflection& reflection() {
  static CompiledShader shader = compileFs(kShader);
  EXPECT_TRUE(shader.ok) << allDiagnostics(shader);
  return shader.reflection;
}

float floatAt(const UniformData& d, uint32_t offset) {
  float f;
  std::memcpy(&f, d.bytes().data() + offset, 4);
  return f;
}

uint32_t wordAt(const UniformData& d, uint32_t offset) {
  uint32_t w;
  std::memcpy(&w, d.bytes().data() + offset, 4);
  return w;
}

uint32_t offsetOf(const char* name) { return reflection().findUniform(name)->offset; }

}  // namespace

TEST(UniformData, OwnsTheDefaultBlock) {
  UniformData d(reflection());
  EXPECT_EQ(d.blockName(), "gl_DefaultUniformBlock");
  EXPECT_EQ(d.bytes().size(), reflection().findBlock("gl_DefaultUniformBlock")->size);
  EXPECT_EQ(d.set(), 0);
  EXPECT_EQ(d.binding(), 0);
  EXPECT_TRUE(d.has("uLightDir"));
  EXPECT_TRUE(d.has("uWeights[3]"));
  EXPECT_FALSE(d.has("uWeights[4]"));
}

TEST(UniformData, SetsVectorsAndScalarsAtTheirOffsets) {
  UniformData d(reflection());
  std::string error;
  ASSERT_TRUE(d.set("uLightDir", std::vector<float>{1, 2, 3}, &error)) << error;
  ASSERT_TRUE(d.set("uShininess", std::vector<float>{32}, &error)) << error;
  EXPECT_EQ(floatAt(d, 0), 1.0f);
  EXPECT_EQ(floatAt(d, 8), 3.0f);
  EXPECT_EQ(floatAt(d, 12), 32.0f);
}

TEST(UniformData, MatricesAreColumnMajorWithTheirStride) {
  UniformData d(reflection());
  std::string error;
  // mat3: columns (1,2,3) (4,5,6) (7,8,9); each column starts 16 bytes after the last.
  ASSERT_TRUE(d.set("uNormalMatrix", std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9}, &error)) << error;
  uint32_t base = offsetOf("uNormalMatrix");
  EXPECT_EQ(floatAt(d, base + 0), 1.0f);
  EXPECT_EQ(floatAt(d, base + 8), 3.0f);
  EXPECT_EQ(floatAt(d, base + 16), 4.0f);
  EXPECT_EQ(floatAt(d, base + 32 + 8), 9.0f);
  ASSERT_TRUE(d.set("uM23", std::vector<float>{1, 2, 3, 4, 5, 6}, &error)) << error;
  EXPECT_EQ(floatAt(d, offsetOf("uM23") + 16 + 8), 6.0f);
}

TEST(UniformData, RowMajorMatrixInANamedBlock) {
  UniformData d(reflection(), "Params");
  EXPECT_EQ(d.blockName(), "Params");
  EXPECT_EQ(d.binding(), 1);
  std::string error;
  // Given column by column: column 0 = (1, 2), column 1 = (3, 4). Row-major storage puts
  // row 0 = (1, 3) first, then row 1 = (2, 4) at MatrixStride.
  ASSERT_TRUE(d.set("uRowMajor", std::vector<float>{1, 2, 3, 4}, &error)) << error;
  EXPECT_EQ(floatAt(d, 0), 1.0f);
  EXPECT_EQ(floatAt(d, 4), 3.0f);
  EXPECT_EQ(floatAt(d, 16), 2.0f);
  EXPECT_EQ(floatAt(d, 20), 4.0f);
}

TEST(UniformData, ArraysWholeAndByElement) {
  UniformData d(reflection());
  std::string error;
  ASSERT_TRUE(d.set("uWeights", std::vector<float>{1, 2, 3, 4}, &error)) << error;
  uint32_t base = offsetOf("uWeights");
  EXPECT_EQ(floatAt(d, base + 16 * 3), 4.0f);
  ASSERT_TRUE(d.set("uWeights[2]", std::vector<float>{7}, &error)) << error;
  EXPECT_EQ(floatAt(d, base + 32), 7.0f);
  ASSERT_TRUE(d.set("uWeights[1]", std::vector<float>{8, 9}, &error)) << error;  // consecutive elements
  EXPECT_EQ(floatAt(d, base + 32), 9.0f);
  EXPECT_FALSE(d.set("uWeights[3]", std::vector<float>{1, 2}, &error));
  EXPECT_NE(error.find("takes 1 value"), std::string::npos) << error;
  EXPECT_FALSE(d.set("uWeights[9]", std::vector<float>{1}, &error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
  ASSERT_TRUE(d.set("uLights[1].intensity", std::vector<float>{0.5f}, &error)) << error;
  EXPECT_EQ(floatAt(d, offsetOf("uLights[1].intensity")), 0.5f);
}

TEST(UniformData, BoolsIntsAndUints) {
  UniformData d(reflection());
  std::string error;
  ASSERT_TRUE(d.set("uEnabled", std::vector<int32_t>{5}, &error)) << error;
  EXPECT_EQ(wordAt(d, offsetOf("uEnabled")), 1u);
  ASSERT_TRUE(d.set("uEnabled", std::vector<float>{0.0f}, &error)) << error;
  EXPECT_EQ(wordAt(d, offsetOf("uEnabled")), 0u);
  ASSERT_TRUE(d.set("uCount", std::vector<int32_t>{-3}, &error)) << error;
  EXPECT_EQ(static_cast<int32_t>(wordAt(d, offsetOf("uCount"))), -3);
  ASSERT_TRUE(d.set("uMask", std::vector<uint32_t>{0xf0u}, &error)) << error;
  EXPECT_EQ(wordAt(d, offsetOf("uMask")), 0xf0u);
  EXPECT_FALSE(d.set("uCount", std::vector<float>{1.5f}, &error));
  EXPECT_NE(error.find("'uCount' is int; it cannot be set from float values"), std::string::npos) << error;
  EXPECT_FALSE(d.set("uShininess", std::vector<int32_t>{2}, &error));
}

TEST(UniformData, WrongCountSaysWhatItTakes) {
  UniformData d(reflection());
  std::string error;
  EXPECT_FALSE(d.set("uLightDir", std::vector<float>{1, 2}, &error));
  EXPECT_EQ(error, "'uLightDir' is vec3, which takes 3 values; got 2");
}

TEST(UniformData, WrongNameListsNamesAndSuggestsTheClosest) {
  UniformData d(reflection());
  std::string error;
  EXPECT_FALSE(d.set("uLightdir", std::vector<float>{1, 2, 3}, &error));
  EXPECT_NE(error.find("no uniform named 'uLightdir' in gl_DefaultUniformBlock"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean 'uLightDir'?"), std::string::npos) << error;
  EXPECT_NE(error.find("uShininess"), std::string::npos) << error;
  EXPECT_NE(error.find("uLights[1].intensity"), std::string::npos) << error;
  EXPECT_FALSE(d.set("zzz", std::vector<float>{1}, &error));
  EXPECT_EQ(error.find("did you mean"), std::string::npos) << error;
  EXPECT_FALSE(d.set("uLights[0]", std::vector<float>{1, 2, 3, 4}, &error));
  EXPECT_NE(error.find("set its members: uLights[0].dir, uLights[0].intensity"), std::string::npos) << error;
}

TEST(UniformData, LegacyMatricesBySpirvOrGlName) {
  CompiledShader vs = compileVs("#version 120\nvoid main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n");
  ASSERT_TRUE(vs.ok) << allDiagnostics(vs);
  UniformData d(vs.reflection);
  std::vector<float> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::string error;
  EXPECT_TRUE(d.set("gl_ModelViewProjectionMatrix", identity, &error)) << error;
  EXPECT_TRUE(d.set("pipette_ModelViewProjectionMatrix", identity, &error)) << error;
  EXPECT_EQ(d.names(), std::vector<std::string>{"gl_ModelViewProjectionMatrix"});
}

TEST(UniformData, MissingBlockIsEmpty) {
  UniformData d(reflection(), "NoSuchBlock");
  EXPECT_TRUE(d.empty());
  EXPECT_TRUE(d.bytes().empty());
  std::string error;
  EXPECT_FALSE(d.set("x", std::vector<float>{1}, &error));
}

}  // namespace pipette::frontend::test

namespace pipette::frontend::test {
namespace {

// GLSL 1.20+ uniform initializers are the values the uniforms start with; glslang's SPIR-V
// path drops them, the frontend reads them back and UniformData starts from them.
TEST(UniformData, StartsFromUniformInitializers) {
  CompiledShader shader = compileFs(R"(#version 120
uniform float uScale = 2.5;
uniform int uCount = -3;
uniform bool uOn = true;
uniform vec3 uTint = vec3(0.25, 0.5, 0.75);
uniform mat2 uM[2] = mat2[2](mat2(1.0, 2.0, 3.0, 4.0), mat2(5.0));
uniform float uPlain;
void main() {
  gl_FragColor = vec4(uTint * uScale * float(uCount) * uM[1][1].y, uOn ? uPlain : 0.0);
}
)");
  ASSERT_TRUE(shader.ok) << allDiagnostics(shader);
  for (const Diagnostic& d : shader.diagnostics) EXPECT_EQ(d.message.find("Ignoring initializer"), std::string::npos);
  UniformData data(shader.reflection);
  const Reflection& r = shader.reflection;
  auto f = [&](const char* name, uint32_t extra = 0) {
    float v;
    std::memcpy(&v, data.bytes().data() + r.findUniform(name)->offset + extra, 4);
    return v;
  };
  auto w = [&](const char* name) {
    uint32_t v;
    std::memcpy(&v, data.bytes().data() + r.findUniform(name)->offset, 4);
    return v;
  };
  EXPECT_EQ(f("uScale"), 2.5f);
  EXPECT_EQ(int32_t(w("uCount")), -3);
  EXPECT_EQ(w("uOn"), 1u);
  EXPECT_EQ(f("uTint", 8), 0.75f);
  const UniformVariable* m = r.findUniform("uM");
  ASSERT_TRUE(m);
  // uM[1] = mat2(5): column 1 is (0, 5).
  EXPECT_EQ(f("uM", m->arrayStride + m->matrixStride + 4), 5.0f);
  EXPECT_EQ(f("uM", m->matrixStride), 3.0f);  // uM[0] column 1 row 0
  EXPECT_EQ(f("uPlain"), 0.0f);
  // Setting a value still overrides the initializer.
  float scale = 7.0f;
  ASSERT_TRUE(data.set("uScale", std::span<const float>(&scale, 1)));
  EXPECT_EQ(f("uScale"), 7.0f);
}

TEST(UniformData, StructInitializersSetEveryMember) {
  CompiledShader shader = compileFs(R"(#version 120
struct S { float f; vec4 v; };
uniform S s = S(2.0, vec4(0.0, 0.5, 0.25, 1.0));
uniform S arr[2] = S[2](S(1.0, vec4(1.0)), S(3.0, vec4(4.0)));
void main() { gl_FragColor = s.f * s.v + arr[1].f * arr[1].v; }
)");
  ASSERT_TRUE(shader.ok) << allDiagnostics(shader);
  UniformData data(shader.reflection);
  auto f = [&](const char* name, uint32_t extra = 0) {
    float v;
    std::memcpy(&v, data.bytes().data() + shader.reflection.findUniform(name)->offset + extra, 4);
    return v;
  };
  EXPECT_EQ(f("s.f"), 2.0f);
  EXPECT_EQ(f("s.v", 8), 0.25f);
  EXPECT_EQ(f("arr[1].f"), 3.0f);
  EXPECT_EQ(f("arr[1].v", 12), 4.0f);
}

}  // namespace
}  // namespace pipette::frontend::test
