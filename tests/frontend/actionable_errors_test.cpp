// Errors a student can act on: a missing ';' at the end of its line, follow-on errors left out,
// an undeclared function named as such with a did-you-mean, the version that brings a feature,
// GLSL's spelling of tokens, and hints for compatibility-profile names in core and ES shaders.
#include <gtest/gtest.h>

#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

std::vector<const Diagnostic*> errors(const CompiledShader& s) {
  std::vector<const Diagnostic*> out;
  for (const Diagnostic& d : s.diagnostics)
    if (d.severity == Severity::Error) out.push_back(&d);
  return out;
}

}  // namespace

TEST(ActionableErrors, MissingSemicolonPointsAtTheEndOfItsLine) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nvoid main() {\n  vec4 x = vec4(1.0) // the colour\n"
                               "\n  c = x;\n}\n");
  std::vector<const Diagnostic*> e = errors(s);
  ASSERT_EQ(e.size(), 1u) << allDiagnostics(s);
  EXPECT_EQ(e[0]->line, 4);
  EXPECT_EQ(e[0]->column, 21);
  EXPECT_EQ(e[0]->message, "missing ';' at the end of this line");
  EXPECT_EQ(formatDiagnostic(*e[0]), "test.frag:4:21: error: missing ';' at the end of this line\n"
                                     "  vec4 x = vec4(1.0) // the colour\n"
                                     "                    ^\n");
  // When the statement goes on to the next line, the error stays where glslang saw it.
  CompiledShader open = compileFs("#version 330 core\nout vec4 c;\nvoid main() {\n  vec4 x = vec4(1.0) *\n  c = x;\n}\n");
  ASSERT_FALSE(open.ok);
  EXPECT_EQ(firstError(open.diagnostics)->line, 5) << allDiagnostics(open);
}

TEST(ActionableErrors, FollowOnErrorsAreLeftOut) {
  // glslang reports the unknown call, then that its "float" result does not fit a vec3.
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nvoid main() {\n  vec3 n = calc(vec3(1.0));\n"
                               "  c = vec4(n, 1.0);\n}\n");
  std::vector<const Diagnostic*> e = errors(s);
  ASSERT_EQ(e.size(), 1u) << allDiagnostics(s);
  EXPECT_EQ(e[0]->message, "'calc': no function with this name is declared");
}

TEST(ActionableErrors, UndeclaredFunctionsSaySoWithADidYouMean) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nfloat shade(float x) { return x; }\n"
                               "void main() { c = vec4(shadow(0.5)) * normalise(vec4(1.0)); }\n");
  const Diagnostic* e = firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->message, "'shadow': no function with this name is declared; did you mean 'shade'?");
  CompiledShader builtin = compileFs("#version 330 core\nout vec4 c;\nvoid main() { c = normalise(vec4(1.0)); }\n");
  EXPECT_EQ(firstError(builtin.diagnostics)->message,
            "'normalise': no function with this name is declared; did you mean 'normalize'?");
  CompiledShader later = compileFs("#version 120\nuniform sampler2D t;\nvoid main() { gl_FragColor = texelFetch(t, ivec2(0), 0); }\n");
  EXPECT_NE(firstError(later.diagnostics)->message.find("('texelFetch' came with GLSL 1.30)"), std::string::npos)
      << allDiagnostics(later);
}

TEST(ActionableErrors, WrongArgumentsListTheOverloads) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(dot(vec3(1.0), vec4(1.0))); }\n");
  ASSERT_EQ(s.diagnostics.size(), 2u) << allDiagnostics(s);
  EXPECT_EQ(s.diagnostics[0].message, "'dot': no overload takes arguments of these types");
  EXPECT_EQ(s.diagnostics[1].severity, Severity::Note);
  EXPECT_NE(s.diagnostics[1].message.find("float dot(vec3, vec3)"), std::string::npos) << s.diagnostics[1].message;
}

TEST(ActionableErrors, UndeclaredNamesGetADidYouMean) {
  CompiledShader s = compileFs("#version 330 core\nin vec3 FragPos;\nout vec4 c;\nvoid main() { c = vec4(fragPos, 1.0); }\n");
  EXPECT_EQ(firstError(s.diagnostics)->message, "'fragPos': undeclared identifier; did you mean 'FragPos'?");
  CompiledShader stage = compileVs("#version 330 core\nvoid main() { gl_Position = gl_FragCoord; }\n");
  EXPECT_NE(firstError(stage.diagnostics)->message.find("exists only in fragment shaders"), std::string::npos);
}

TEST(ActionableErrors, FeaturesAndKeywordsOfLaterVersions) {
  CompiledShader modulo = compileFs("#version 110\nuniform int f;\nvoid main() { gl_FragColor = vec4(float(f % 2)); }\n");
  EXPECT_EQ(firstError(modulo.diagnostics)->message,
            "the '%' operator came with GLSL 1.30 (GLSL ES 3.00); this shader is GLSL 1.10 (write mod(a, b))");
  CompiledShader flat = compileVs("#version 120\nflat varying vec4 c;\nvoid main() { c = gl_Color; gl_Position = ftransform(); }\n");
  EXPECT_EQ(firstError(flat.diagnostics)->message,
            "syntax error: unexpected name 'flat' ('flat' is a keyword from GLSL 1.30 on; this shader is GLSL 1.20)");
  CompiledShader reserved = compileFs("#version 120\nuniform int m;\nvoid main() { switch (m) { default: gl_FragColor = vec4(1.0); } }\n");
  EXPECT_EQ(firstError(reserved.diagnostics)->message,
            "'switch' is a reserved word in GLSL 1.20 ('switch' is a keyword from GLSL 1.30 on)");
}

TEST(ActionableErrors, SyntaxErrorsSpellTokensAsGlslDoes) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nuniform float t;\nvoid main() {\n  if (t > 0.5) {\n"
                               "    c = vec4(1.0);\n  else\n    c = vec4(0.0);\n}\n");
  const Diagnostic* e = firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, 7);
  EXPECT_NE(e->message.find("syntax error: unexpected 'else', expected '}'"), std::string::npos) << e->message;
  EXPECT_NE(e->message.find("is a '}' missing before it?"), std::string::npos) << e->message;
}

TEST(ActionableErrors, WebGlMistakes) {
  CompiledShader precision = compileFs("#version 100\nuniform vec4 u;\nvoid main() { gl_FragColor = u; }\n");
  EXPECT_EQ(firstError(precision.diagnostics)->message,
            "no precision for 'float': a GLSL ES fragment shader has no default precision for float; put "
            "'precision mediump float;' at the top");
  CompiledShader removed = compileFs("#version 300 es\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  EXPECT_NE(firstError(removed.diagnostics)->message.find("declare 'out vec4 fragColor;'"), std::string::npos);
  CompiledShader extension = compileFs("precision mediump float;\nvarying vec2 v;\nvoid main() { gl_FragColor = vec4(fwidth(v.x)); }\n");
  EXPECT_NE(firstError(extension.diagnostics)->message.find("put '#extension GL_OES_standard_derivatives : enable'"),
            std::string::npos)
      << allDiagnostics(extension);
}

}  // namespace pipette::frontend::test
