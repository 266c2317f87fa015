// Which legacy shadow lookups get their sampler's GL_DEPTH_TEXTURE_MODE (a hidden int uniform
// per uniform shadow sampler), which keep the luminance lowering, and that both compile.
#include <gtest/gtest.h>

#include "frontend/glsl_tokens.hpp"
#include "frontend/shadow_depth_mode.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend {
namespace {

DepthModeLookups lookupsOf(std::string_view text) { return findDepthModeLookups(tokenizeGlsl(text)); }

const UniformVariable* uniformNamed(const CompiledShader& s, std::string_view name) {
  for (const UniformVariable& u : s.reflection.uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

TEST(ShadowDepthMode, UniformSamplersGetAModeForEachLookup) {
  DepthModeLookups l = lookupsOf(
      "uniform sampler2DShadow a;\nuniform lowp sampler1DShadow b[2], c;\n"
      "void main() { gl_FragColor = shadow2D(a, p) + shadow1D(b[1], p, 0.5) + shadow1D(b[k + 1], q, 1.0)\n"
      " + shadow1DProjLod(c, vec4(f(1, 2), 3.0, 4.0), 0.0); }\n");
  EXPECT_EQ(l.arity, (std::map<std::string, int, std::less<>>{{"shadow1D", 3}, {"shadow1DProjLod", 3}, {"shadow2D", 2}}));
  EXPECT_EQ(l.samplerArrays, (std::map<std::string, int, std::less<>>{{"a", 0}, {"b", 2}, {"c", 0}}));
}

TEST(ShadowDepthMode, LookupsThePasteCannotNameKeepLuminance) {
  // A sampler parameter, a macro for the sampler, a size that is not a literal, an index with a
  // side effect, two argument counts for one name, the name not called: each refuses its name.
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t;\nvec4 f(sampler2DShadow s) { return shadow2D(s, p); }\n").empty());
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t;\nvec4 f(sampler2DShadow t) { return shadow2D(t, p); }\n").empty());
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t;\n#define T t\nvoid main() { shadow2D(T, p); }\n").empty());
  EXPECT_TRUE(lookupsOf("const int N = 2;\nuniform sampler2DShadow t[N];\nvoid main() { shadow2D(t[0], p); }\n").empty());
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t[2];\nvoid main() { shadow2D(t[i++], p); }\n").empty());
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t[2];\nvoid main() { shadow2D(t, p); }\n").empty());
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t;\nvoid main() { shadow2D(t, p); shadow2D(t, p, 1.0); }\n").empty());
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t;\nvoid main() { shadow2D(t); }\n").empty());
  EXPECT_TRUE(lookupsOf("uniform sampler2DShadow t;\n#define S shadow2D\nvoid main() { S(t, p); }\n").empty());
  // A refused name does not take the others with it.
  DepthModeLookups l = lookupsOf("uniform sampler2DShadow t;\nvoid main() { shadow2D(t); shadow2DProj(t, q); }\n");
  EXPECT_EQ(l.arity, (std::map<std::string, int, std::less<>>{{"shadow2DProj", 2}}));
}

TEST(ShadowDepthMode, ModeUniformIsDeclaredAndPassed) {
  CompiledShader s = test::compileFs(
      "#version 110\nuniform sampler2DShadow tex;\nuniform sampler1DShadow arr[2];\nvarying vec4 t;\n"
      "void main() { gl_FragColor = shadow2D(tex, t.xyz) + shadow1DProj(arr[1], t, 0.5); }\n");
  ASSERT_TRUE(s.ok) << test::allDiagnostics(s);
  const UniformVariable* mode = uniformNamed(s, "pipette_depthMode_tex");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->scalarKind, ScalarKind::Int);
  EXPECT_EQ(mode->arraySize, 0);
  const UniformVariable* modes = uniformNamed(s, "pipette_depthMode_arr");
  ASSERT_NE(modes, nullptr);
  EXPECT_EQ(modes->arraySize, 2);
}

TEST(ShadowDepthMode, SamplerParametersStillCompileWithLuminance) {
  CompiledShader s = test::compileFs(
      "#version 120\nuniform sampler2DShadow tex;\nvarying vec4 t;\n"
      "vec4 look(sampler2DShadow s) { return shadow2D(s, t.xyz); }\n"
      "void main() { gl_FragColor = look(tex); }\n");
  ASSERT_TRUE(s.ok) << test::allDiagnostics(s);
  EXPECT_EQ(uniformNamed(s, "pipette_depthMode_tex"), nullptr);
}

TEST(ShadowDepthMode, WrongArgumentsAreStillTheStudentsError) {
  CompiledShader s = test::compileFs(
      "#version 110\nuniform sampler2DShadow tex;\nvoid main() {\n  gl_FragColor = shadow2D(tex, vec2(0.5));\n}\n");
  EXPECT_FALSE(s.ok);
  const Diagnostic* e = test::firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, 4) << test::allDiagnostics(s);
}

TEST(ShadowDepthMode, ResultSpreadsTheComparisonAsTheModeSays) {
  std::string r = depthModeResult("r", "m");
  EXPECT_NE(r.find("m == 1 ? vec4(r)"), std::string::npos) << r;
  EXPECT_NE(r.find("m == 2 ? vec4(0.0, 0.0, 0.0, r)"), std::string::npos) << r;
  EXPECT_NE(r.find("m == 3 ? vec4(r, 0.0, 0.0, 1.0)"), std::string::npos) << r;
  EXPECT_NE(r.find(": vec4(vec3(r), 1.0)"), std::string::npos) << r;
  EXPECT_EQ(depthModeMacro("shadow2D", 2), "#define shadow2D(s, p) pipette_shadow2D(s, p, pipette_depthMode_##s)\n");
}

}  // namespace
}  // namespace pipette::frontend
