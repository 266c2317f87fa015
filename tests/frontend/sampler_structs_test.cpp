// Structs with sampler members: glslang's twin struct types merged so the SPIR-V validates
// (under OpenGL rules, which allow opaque members), reflection listing each sampler under its
// GLSL name with a binding of its own, and the data members still set through UniformData.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "frontend/reflection.hpp"
#include "frontend/spirv_sampler_structs.hpp"
#include "frontend/spirv_validator.hpp"
#include "frontend/uniform_data.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

// piglit's in-parameter-nested-struct, plus an array of structs and a sampler array member.
const char* kNested = R"(#version 120
struct S1 { float f; sampler2D tex; };
struct S2 { float f; S1 s; };
struct L { vec4 tint; sampler2D maps[2]; };
uniform S2 s;
uniform L layers[2];
uniform sampler2D loose;
varying vec2 uv;
vec4 foo(in S2 p) { return texture2D(p.s.tex, uv) * p.s.f * p.f; }
vec4 bar(L l) { return texture2D(l.maps[1], uv) * l.tint; }
void main() { gl_FragColor = foo(s) + bar(layers[1]) + texture2D(loose, uv); }
)";

std::vector<std::string> samplerNames(const Reflection& r) {
  std::vector<std::string> names;
  for (const SamplerBinding& s : r.samplers) names.push_back(s.displayName);
  return names;
}

TEST(SamplerStructTypes, CompileAndValidate) {
  for (bool optimize : {false, true}) {
    CompiledShader fs = compile(kNested, ShaderStage::Fragment, "", {optimize, true});
    ASSERT_TRUE(fs.ok) << allDiagnostics(fs);
    EXPECT_TRUE(structsHoldOpaqueTypes(fs.spirv));
    EXPECT_FALSE(validateSpirv(fs.spirv, "t.frag").has_value());
  }
}

TEST(SamplerStructTypes, EachSamplerIsReflectedUnderItsGlslNameWithItsOwnBinding) {
  CompiledShader fs = compileFs(kNested);
  ASSERT_TRUE(fs.ok) << allDiagnostics(fs);
  const Reflection& r = fs.reflection;
  EXPECT_EQ(samplerNames(r), (std::vector<std::string>{"loose", "s.s.tex", "layers[0].maps", "layers[1].maps"}));
  std::vector<int> bindings;
  for (const SamplerBinding& s : r.samplers) {
    EXPECT_EQ(s.typeName, s.arraySize ? "sampler2D[2]" : "sampler2D") << s.name;
    bindings.push_back(s.binding);
  }
  std::vector<int> sorted = bindings;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "bindings must differ";
  const UniformBlock* block = r.findBlock("gl_DefaultUniformBlock");
  ASSERT_NE(block, nullptr);
  for (const SamplerBinding& s : r.samplers) EXPECT_NE(s.binding, block->binding) << s.name;
  EXPECT_EQ(r.findSampler("layers[1].maps")->arraySize, 2);
  EXPECT_TRUE(r.findSampler("s.s.tex")->used);
  // The data members are uniforms; the samplers are not.
  EXPECT_NE(r.findUniform("s.s.f"), nullptr);
  EXPECT_NE(r.findUniform("layers[1].tint"), nullptr);
  EXPECT_EQ(r.findUniform("s.s.tex"), nullptr);
}

TEST(SamplerStructTypes, DataMembersAreSetByName) {
  CompiledShader fs = compileFs(kNested);
  ASSERT_TRUE(fs.ok) << allDiagnostics(fs);
  UniformData data(fs.reflection);
  const float tint[4] = {0.25f, 0.5f, 0.75f, 1.0f}, f = 2.0f;
  std::string error;
  ASSERT_TRUE(data.set("layers[1].tint", std::span<const float>(tint), &error)) << error;
  ASSERT_TRUE(data.set("s.f", std::span<const float>(&f, 1), &error)) << error;
  const UniformVariable* u = fs.reflection.findUniform("layers[1].tint");
  float stored[4];
  std::memcpy(stored, data.bytes().data() + u->offset, sizeof stored);
  EXPECT_EQ(stored[2], 0.75f);
  EXPECT_FALSE(data.set("s.s.tex", std::span<const float>(&f, 1), &error));
}

// `sampler` is a type name to glslang, so the frontend renames the member pipette_sampler;
// reflection shows the name the student wrote (piglit's uniform-structs sets `tex.sampler`).
TEST(SamplerStructTypes, RenamedMemberKeepsTheStudentsName) {
  CompiledShader fs = compileFs(R"(struct tex_struct { vec4 mix; sampler2D sampler; };
varying vec4 texcoords;
uniform tex_struct tex;
void main() { gl_FragColor = texture2D(tex.sampler, texcoords.xy) * tex.mix; }
)");
  ASSERT_TRUE(fs.ok) << allDiagnostics(fs);
  const SamplerBinding* s = fs.reflection.findSampler("tex.sampler");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->name, "tex.pipette_sampler");
  EXPECT_NE(fs.reflection.findUniform("tex.mix"), nullptr);
}

TEST(SamplerStructTypes, StructsWithoutSamplersAreLeftAlone) {
  CompiledShader fs = compileFs(R"(#version 330
struct Light { vec3 dir; vec3 color; };
uniform Light uLight;
uniform sampler2D uTex;
out vec4 color;
vec3 shade(Light l) { return l.color * max(l.dir.z, 0.0); }
void main() { color = vec4(shade(uLight), 1.0) * texture(uTex, vec2(0.5)); }
)");
  ASSERT_TRUE(fs.ok) << allDiagnostics(fs);
  EXPECT_FALSE(structsHoldOpaqueTypes(fs.spirv));
  std::vector<uint32_t> words = fs.spirv;
  EXPECT_FALSE(mergeSamplerStructTwins(words));
  EXPECT_EQ(words, fs.spirv);
}

TEST(SamplerStructTypes, MergeRefusesGarbage) {
  std::vector<uint32_t> words = {0x07230203, 0x00010000, 0, 10, 0, 0xdeadbeef};
  std::vector<uint32_t> copy = words;
  EXPECT_FALSE(mergeSamplerStructTwins(words));
  EXPECT_EQ(words, copy);
}

// GLSL 1.10 4.1.7: samplers can only be uniforms or function parameters, so a local holding
// one is the student's error, reported at its line.
TEST(SamplerStructTypes, LocalStructWithSamplerIsAnErrorAtItsLine) {
  CompiledShader fs = compileFs(R"(#version 330
struct S { vec4 c; sampler2D t; };
uniform S s;
out vec4 color;
void main() {
  S copy = s;
  color = texture(copy.t, vec2(0.5)) * copy.c;
}
)");
  EXPECT_FALSE(fs.ok);
  const Diagnostic* e = firstError(fs.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, 6);
  EXPECT_NE(e->message.find("sampler"), std::string::npos) << e->message;
}

}  // namespace

}  // namespace pipette::frontend::test
