// Reflection read back from the SPIR-V words: std140-style offsets of the default block
// (vec3 + float packing, array and matrix strides, structs), named blocks, samplers, interface
// locations and interpolation qualifiers.
#include <gtest/gtest.h>

#include "frontend/reflection.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

const char* kShader = R"(#version 410 core
struct Light { vec3 dir; float intensity; vec3 color; };
uniform vec3 uLightDir;
uniform float uShininess;
uniform mat3 uNormalMatrix;
uniform float uWeights[4];
uniform vec2 uOffsets[3];
uniform Light uLights[2];
uniform Light uSun;
uniform bool uEnabled;
uniform bvec2 uFlags;
struct S { bool on; float v; };
uniform S uS[2];
uniform int uCount;
uniform mat2x3 uM23;
layout(row_major) uniform Params { mat4 uRowMajor; vec4 uTint; } params;
uniform sampler2D uTex;
uniform sampler2DArray uLayers;
uniform sampler2DShadow uShadow;
uniform isampler3D uVolume;
flat in int vId;
noperspective in vec2 vScreen;
centroid in vec3 vNormal;
layout(location = 5) in vec4 vColor;
in mat3 vBasis;
out vec4 fragColor;
layout(location = 1) out vec4 extra;
void main() {
  vec4 c = texture(uTex, vScreen) + texture(uLayers, vec3(vScreen, 1.0)) + vec4(texture(uShadow, vec3(vScreen, 0.5)));
  c += vec4(texture(uVolume, vNormal));
  float w = uWeights[1] + uOffsets[2].x + uLights[1].intensity + uSun.dir.x + float(uCount) + uM23[1].z;
  if (uEnabled && uFlags.y && uS[1].on) c *= params.uTint * params.uRowMajor;
  fragColor = c * w * vec4(uLightDir * uShininess * (uNormalMatrix * vBasis[0]), float(vId)) * vColor;
  extra = vec4(1.0);
}
)";

const Reflection& reflection() {
  static CompiledShader shader = compileFs(kShader, "r.frag");
  EXPECT_TRUE(shader.ok) << allDiagnostics(shader);
  return shader.reflection;
}

const UniformVariable& uniform(const char* name) {
  static UniformVariable missing;
  const UniformVariable* u = reflection().findUniform(name);
  EXPECT_NE(u, nullptr) << name;
  return u ? *u : missing;
}

}  // namespace

TEST(Reflection, DefaultBlockPacksVec3AndFloat) {
  const UniformBlock* block = reflection().findBlock("gl_DefaultUniformBlock");
  ASSERT_NE(block, nullptr);
  EXPECT_TRUE(block->defaultBlock);
  EXPECT_EQ(block->set, 0);
  EXPECT_EQ(block->binding, 0);
  EXPECT_EQ(block->size, 368u);
  EXPECT_EQ(uniform("uLightDir").offset, 0u);
  EXPECT_EQ(uniform("uLightDir").size, 12u);
  EXPECT_EQ(uniform("uLightDir").typeName, "vec3");
  EXPECT_EQ(uniform("uShininess").offset, 12u);  // a float fills the vec3's fourth slot
  EXPECT_EQ(uniform("uShininess").blockName, "gl_DefaultUniformBlock");
}

TEST(Reflection, MatrixAndArrayStrides) {
  const UniformVariable& normal = uniform("uNormalMatrix");
  EXPECT_EQ(normal.offset, 16u);
  EXPECT_EQ(normal.matrixStride, 16u);  // mat3 columns are padded to vec4
  EXPECT_EQ(normal.size, 48u);
  EXPECT_EQ(normal.columns, 3);
  EXPECT_EQ(normal.componentCount, 3);
  EXPECT_FALSE(normal.rowMajor);
  const UniformVariable& weights = uniform("uWeights");
  EXPECT_EQ(weights.offset, 64u);
  EXPECT_EQ(weights.arraySize, 4);
  EXPECT_EQ(weights.arrayStride, 16u);  // std140: every array element takes a vec4
  EXPECT_EQ(weights.size, 64u);
  EXPECT_EQ(uniform("uOffsets").offset, 128u);
  EXPECT_EQ(uniform("uOffsets").arrayStride, 16u);
  const UniformVariable& m23 = uniform("uM23");
  EXPECT_EQ(m23.typeName, "mat2x3");
  EXPECT_EQ(m23.offset, 336u);
  EXPECT_EQ(m23.columns, 2);
  EXPECT_EQ(m23.componentCount, 3);
  EXPECT_EQ(m23.matrixStride, 16u);
}

TEST(Reflection, StructsAndArraysOfStructsAreFlattened) {
  EXPECT_EQ(uniform("uLights[0].dir").offset, 176u);
  EXPECT_EQ(uniform("uLights[0].intensity").offset, 188u);
  EXPECT_EQ(uniform("uLights[0].color").offset, 192u);
  EXPECT_EQ(uniform("uLights[1].dir").offset, 208u);  // struct size 28 rounds up to 32
  EXPECT_EQ(uniform("uSun.dir").offset, 240u);
  EXPECT_EQ(uniform("uSun.color").offset, 256u);
  EXPECT_EQ(reflection().findUniform("uLights"), nullptr);
}

TEST(Reflection, BoolsAndInts) {
  EXPECT_EQ(uniform("uEnabled").scalarKind, ScalarKind::Bool);
  EXPECT_EQ(uniform("uEnabled").typeName, "bool");
  EXPECT_EQ(uniform("uEnabled").offset, 272u);
  EXPECT_EQ(uniform("uFlags").typeName, "bvec2");
  EXPECT_EQ(uniform("uFlags").offset, 280u);
  EXPECT_EQ(uniform("uS[1].on").scalarKind, ScalarKind::Bool);
  EXPECT_EQ(uniform("uS[1].on").offset, 304u);
  EXPECT_EQ(uniform("uCount").scalarKind, ScalarKind::Int);
  EXPECT_EQ(uniform("uCount").offset, 320u);
}

TEST(Reflection, NamedRowMajorBlock) {
  const UniformBlock* block = reflection().findBlock("Params");
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(reflection().findBlock("params"), block);
  EXPECT_FALSE(block->defaultBlock);
  EXPECT_EQ(block->instanceName, "params");
  EXPECT_EQ(block->binding, 1);
  EXPECT_EQ(block->size, 80u);
  const UniformVariable& m = uniform("Params.uRowMajor");
  EXPECT_TRUE(m.rowMajor);
  EXPECT_EQ(m.matrixStride, 16u);
  EXPECT_EQ(m.blockName, "Params");
  EXPECT_EQ(uniform("Params.uTint").offset, 64u);
}

TEST(Reflection, Samplers) {
  const Reflection& r = reflection();
  ASSERT_EQ(r.samplers.size(), 4u);
  const SamplerBinding* tex = r.findSampler("uTex");
  ASSERT_NE(tex, nullptr);
  EXPECT_EQ(tex->dimension, SamplerDim::Dim2D);
  EXPECT_EQ(tex->set, 0);
  EXPECT_EQ(tex->binding, 2);
  EXPECT_FALSE(tex->shadow);
  EXPECT_TRUE(r.findSampler("uLayers")->arrayed);
  EXPECT_EQ(r.findSampler("uLayers")->typeName, "sampler2DArray");
  EXPECT_TRUE(r.findSampler("uShadow")->shadow);
  EXPECT_EQ(r.findSampler("uVolume")->dimension, SamplerDim::Dim3D);
  EXPECT_EQ(r.findSampler("uVolume")->resultKind, ScalarKind::Int);
  EXPECT_EQ(r.findSampler("uVolume")->typeName, "isampler3D");
}

TEST(Reflection, InputsLocationsAndInterpolation) {
  const Reflection& r = reflection();
  const StageVariable* id = r.findInput("vId");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->interpolation, Interpolation::Flat);
  EXPECT_EQ(id->scalarKind, ScalarKind::Int);
  EXPECT_EQ(r.findInput("vScreen")->interpolation, Interpolation::NoPerspective);
  EXPECT_EQ(r.findInput("vScreen")->componentCount, 2);
  EXPECT_TRUE(r.findInput("vNormal")->centroid);
  EXPECT_EQ(r.findInput("vNormal")->interpolation, Interpolation::Smooth);
  const StageVariable* color = r.findInput("vColor");
  EXPECT_EQ(color->location, 5);
  EXPECT_TRUE(color->explicitLocation);
  EXPECT_EQ(color->declarationLine, 24);
  EXPECT_EQ(color->declarationColumn, 30);
  const StageVariable* basis = r.findInput("vBasis");
  EXPECT_EQ(basis->typeName, "mat3");
  EXPECT_EQ(basis->locationCount, 3);
  EXPECT_EQ(basis->columns, 3);
  EXPECT_FALSE(basis->explicitLocation);
  // Auto-assigned locations avoid the explicit one and each other.
  std::vector<int> used(16, 0);
  for (const StageVariable& v : r.inputs)
    for (int l = v.location; l >= 0 && l < v.location + v.locationCount; ++l) EXPECT_EQ(used[l]++, 0) << v.name;
  EXPECT_EQ(r.findOutput("fragColor")->location, 0);
  EXPECT_EQ(r.findOutput("extra")->location, 1);
  EXPECT_EQ(r.sourceFile, "r.frag");
  EXPECT_EQ(r.stage, ShaderStage::Fragment);
}

TEST(Reflection, VertexShaderInterface) {
  CompiledShader vs = compileFile("shaders/examples/flat.vert");
  ASSERT_TRUE(vs.ok) << allDiagnostics(vs);
  const Reflection& r = vs.reflection;
  EXPECT_EQ(r.stage, ShaderStage::Vertex);
  EXPECT_EQ(r.findInput("aPosition")->location, 0);
  EXPECT_EQ(r.findInput("aColor")->location, 2);
  EXPECT_EQ(r.findOutput("vColor")->interpolation, Interpolation::Flat);
  const StageVariable* position = r.findOutput("gl_Position");
  ASSERT_NE(position, nullptr);
  EXPECT_EQ(position->builtIn, "Position");
  EXPECT_TRUE(position->used);
  EXPECT_FALSE(r.findOutput("gl_PointSize")->used);
  EXPECT_EQ(r.builtInsUsed, std::vector<std::string>{"gl_Position"});
  EXPECT_EQ(uniform("uLightDir").offset, 0u);  // (the other shader, still cached)
  EXPECT_EQ(r.findUniform("uModelView")->offset, 0u);
  EXPECT_EQ(r.findUniform("uProjection")->offset, 64u);
}

TEST(Reflection, MalformedWordsGiveAnEmptyReflection) {
  std::vector<uint32_t> garbage = {0x07230203, 0x10000, 0, 100, 0, 0xffff0011, 1, 2};
  Reflection r = reflectSpirv(garbage);
  EXPECT_TRUE(r.inputs.empty());
  EXPECT_TRUE(r.uniforms.empty());
  EXPECT_TRUE(reflectSpirv(std::vector<uint32_t>{1, 2, 3}).blocks.empty());
}

TEST(Reflection, FormatListsEverything) {
  std::string text = formatReflection(reflection());
  EXPECT_NE(text.find("vec3 uLightDir  offset 0 size 12"), std::string::npos) << text;
  EXPECT_NE(text.find("float uShininess  offset 12 size 4"), std::string::npos);
  EXPECT_NE(text.find("int vId  location 0  flat"), std::string::npos) << text;
  EXPECT_NE(text.find("sampler sampler2DShadow uShadow  set 0 binding 4"), std::string::npos);
  EXPECT_NE(text.find("gl_FragCoord origin: lower left"), std::string::npos);
}

}  // namespace pipette::frontend::test
