// Shaders are judged by their own #version and profile before they are lowered: what that
// version lacks is an error even though the SPIR-V path (at 3.30) would take it, glslang's
// warnings reach the student with line and column, and where glslang is stricter than Mesa and
// the specification (the *Lod lookups of 1.20 vertex shaders), the shader still compiles.
#include <gtest/gtest.h>

#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

void expectErrorAt(const CompiledShader& s, int line, const std::string& fragment) {
  ASSERT_FALSE(s.ok);
  const Diagnostic* e = firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, line) << allDiagnostics(s);
  EXPECT_NE(e->message.find(fragment), std::string::npos) << allDiagnostics(s);
}

}  // namespace

TEST(AsWrittenCheck, Glsl110HasNoImplicitIntToFloat) {
  expectErrorAt(compileVs("#version 110\nuniform int i;\nvoid main() {\n  float f = i;\n  gl_Position = vec4(f);\n}\n"), 4,
                "cannot convert from 'int' to 'float'");
  EXPECT_TRUE(compileVs("#version 120\nuniform int i;\nvoid main() { float f = i; gl_Position = vec4(f); }\n").ok);
  expectErrorAt(compileVs("uniform int i;\nvoid main() { float f = i; gl_Position = vec4(f); }\n"), 2, "GLSL 1.10");
}

TEST(AsWrittenCheck, CoreProfileHasNoFixedFunction) {
  expectErrorAt(compileVs("#version 330 core\nvoid main() {\n  gl_Position = ftransform();\n}\n"), 3,
                "'ftransform': no function with this name is declared");
  expectErrorAt(compileVs("#version 330\nin vec4 p;\nvoid main() { gl_Position = gl_ModelViewMatrix * p; }\n"), 3,
                "'gl_ModelViewMatrix' is not part of GLSL 3.30 core");
  EXPECT_TRUE(compileVs("#version 330 compatibility\nvoid main() { gl_Position = ftransform(); }\n").ok);
}

TEST(AsWrittenCheck, NoVersionWithPrecisionIsWebGl1) {
  CompiledShader s = compileFs("precision mediump float;\nvoid main() {\n  float a = 1;\n  gl_FragColor = vec4(a);\n}\n");
  expectErrorAt(s, 3, "GLSL ES 1.00 converts no int to float");
  CompiledShader bookOfShaders = compileFs("#ifdef GL_ES\nprecision mediump float;\n#endif\nuniform float u_time;\n"
                                           "void main() { gl_FragColor = vec4(abs(sin(u_time))); }\n");
  EXPECT_TRUE(bookOfShaders.ok) << allDiagnostics(bookOfShaders);
  EXPECT_TRUE(bookOfShaders.es);
  // Without a precision statement a file without #version stays desktop GLSL 1.10.
  CompiledShader desktop = compileVs("attribute vec4 p;\nvoid main() { gl_Position = p; }\n");
  EXPECT_TRUE(desktop.ok);
  EXPECT_FALSE(desktop.es);
}

TEST(AsWrittenCheck, GlslangWarningsReachTheStudent) {
  CompiledShader s = compileVs("#version 330 core\nattribute vec4 p;\nvoid main() { gl_Position = p; }\n");
  ASSERT_TRUE(s.ok) << allDiagnostics(s);
  ASSERT_EQ(s.diagnostics.size(), 1u) << allDiagnostics(s);
  const Diagnostic& w = s.diagnostics[0];
  EXPECT_EQ(w.severity, Severity::Warning);
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.column, 1);
  EXPECT_EQ(w.message, "'attribute' is deprecated since GLSL 1.30: write 'in' (the core profile from GLSL 4.20 and "
                       "GLSL ES 3.00 refuse it)");
  expectErrorAt(compileVs("#version 420 core\nattribute vec4 p;\nvoid main() { gl_Position = p; }\n"), 2, "removed");
}

TEST(AsWrittenCheck, LodLookupsOfOldVertexShaders) {
  // GLSL 1.20 section 8.7 gives vertex shaders texture2DLod; glslang 12 asks for an extension.
  CompiledShader s = compileVs("#version 120\nuniform sampler2D t;\n"
                               "void main() { gl_Position = texture2DLod(t, vec2(0.5), 0.0); }\n");
  EXPECT_TRUE(s.ok) << allDiagnostics(s);
  CompiledShader fs = compileFs("#version 120\nuniform sampler2D t;\n"
                                "void main() { gl_FragColor = texture2DLod(t, vec2(0.5), 0.0); }\n");
  EXPECT_FALSE(fs.ok);  // the fragment shader does need GL_ARB_shader_texture_lod
}

TEST(AsWrittenCheck, FloatSuffixIn110IsAcceptedWithAWarningAsMesaDoes) {
  CompiledShader s = compileFs("#version 110\nvoid main() {\n  float a = 0.5f, b = 2.0F;\n  gl_FragColor = vec4(a * b);\n}\n");
  ASSERT_TRUE(s.ok) << allDiagnostics(s);
  ASSERT_EQ(s.diagnostics.size(), 1u) << allDiagnostics(s);
  EXPECT_EQ(s.diagnostics[0].line, 3);
  EXPECT_EQ(s.diagnostics[0].column, 13);
  EXPECT_NE(s.diagnostics[0].message.find("(1 more below)"), std::string::npos);
  EXPECT_TRUE(compileFs("#version 120\nvoid main() { gl_FragColor = vec4(0.5f); }\n").diagnostics.empty());
}

TEST(AsWrittenCheck, AnUnfoldedConstDoesNotHideALaterVersionError) {
  // glslang stops at its first error; the const it cannot fold must not be that error.
  expectErrorAt(compileFs("#version 130\nvoid main() {\n  const float c = cosh(1.0);\n  int q = floatBitsToInt(0.5);\n"
                          "  gl_FragColor = vec4(c * float(q));\n}\n"),
                4, "'floatBitsToInt' came with GLSL");
}

TEST(AsWrittenCheck, AWrapperCanSayWhatATextWithoutVersionIs) {
  // Shadertoy code is WebGL 2: `out` and texture() are fine, an int is no float.
  ShaderSource toy{"toy.frag", "precision highp float;\nuniform float iTime;\nout vec4 c;\n"
                               "void main() { c = vec4(sin(iTime)); }\n", ShaderStage::Fragment, "300 es"};
  CompiledShader s = compileShader(toy);
  EXPECT_TRUE(s.ok) << allDiagnostics(s);
  EXPECT_TRUE(s.es);
  toy.text = "precision highp float;\nout vec4 c;\nvoid main() {\n  float x = 1;\n  c = vec4(x);\n}\n";
  expectErrorAt(compileShader(toy), 4, "GLSL ES 3.00 converts no int to float");
  toy.versionWhenAbsent = "";  // the same text is WebGL 1 code: no `out`
  expectErrorAt(compileShader(toy), 2, "global 'out' declarations came with");
}

TEST(AsWrittenCheck, TextPipetteGeneratedIsOnlyLowered) {
  // The full-screen vertex shader pipette render writes for a legacy fragment shader.
  const std::string text = "#version 330 core\nlayout(location = 0) in vec2 aPosition;\n"
                           "void main() { gl_FrontColor = vec4(1.0); gl_Position = vec4(aPosition, 0.0, 1.0); }\n";
  EXPECT_TRUE(compileShader({"<pipette full-screen vertex shader>", text, ShaderStage::Vertex}).ok);
  EXPECT_FALSE(compileShader({"student.vert", text, ShaderStage::Vertex}).ok);
}

}  // namespace pipette::frontend::test
