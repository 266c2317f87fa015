// Local consts whose built-in initializer glslang cannot fold (GLSL 1.20 4.3.3 says it is a
// constant expression): they compile as read-only variables, on the student's lines, while
// consts that are not constant expressions, or are used where one is required, keep the error.
// GLSL 1.30, since the hyperbolic functions are 1.30's.
#include <gtest/gtest.h>

#include "frontend/unfolded_constants.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend {
namespace {

const std::string kUnfolded = "'non-constant initializer'";

std::string fragment(const std::string& body) {
  return "#version 130\nuniform float u;\nuniform sampler2D s;\nfloat f() { return 1.0; }\nvoid main()\n{\n" + body +
         "  gl_FragColor = vec4(c);\n}\n";
}

std::string firstErrorText(const CompiledShader& s) {
  const Diagnostic* e = test::firstError(s.diagnostics);
  return e ? std::to_string(e->line) + ": " + e->message : "no error";
}

TEST(UnfoldedConstants, BuiltInsOfConstantsCompile) {
  for (const char* body : {"  const mat2 m = matrixCompMult(mat2(1.0, 2.0, 4.0, 8.0), mat2(0.5));\n  float c = m[0][0];\n",
                           "  const mat2 t = transpose(mat2(1.0, 2.0, 4.0, 8.0));\n  const mat2 tt = transpose(t);\n"
                           "  const float d = tt[1][0] * 2.0;\n  float c = d;\n",
                           "  const float c =\n      cosh(1.0) + sinh(0.5); // two lines\n"}) {
    CompiledShader s = test::compileFs(fragment(body));
    EXPECT_TRUE(s.ok) << body << test::allDiagnostics(s);
    EXPECT_TRUE(s.diagnostics.empty()) << test::allDiagnostics(s);
  }
}

TEST(UnfoldedConstants, ConstsThatAreNotConstantExpressionsKeepTheError) {
  // A uniform, a texture lookup, a user function, a second declarator, a write, a use as an
  // array size: each still gets glslang's error on the const's line.
  for (const char* body : {"  const float c = cosh(u);\n", "  const float c = cosh(texture2D(s, vec2(0.0)).x);\n",
                           "  const float c = cosh(f());\n", "  const float c = cosh(1.0), e = u;\n",
                           "  const float c = cosh(1.0);\n  c = 2.0;\n",
                           "  const int n = int(cosh(0.0));\n  float a[n];\n  float c = a[0];\n"}) {
    CompiledShader s = test::compileFs(fragment(body));
    EXPECT_FALSE(s.ok) << body;
    EXPECT_EQ(firstErrorText(s).substr(0, 3 + kUnfolded.size()), "7: " + kUnfolded) << body << test::allDiagnostics(s);
  }
}

TEST(UnfoldedConstants, AGenuineErrorElsewhereIsTheOneReported) {
  CompiledShader s = test::compileFs(fragment("  const float c = cosh(1.0);\n  float q = undeclared_thing;\n"));
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(firstErrorText(s), "8: 'undeclared_thing': undeclared identifier") << test::allDiagnostics(s);
  const Diagnostic* e = test::firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->column, 13);
}

TEST(UnfoldedConstants, OnlyDeclarationsOnTheirOwnLinesInsideFunctions) {
  std::string text = "const float g = cosh(1.0);\nvoid main() {\n  const float a =\n    cosh(1.0);\n"
                     "  float b; const float c = cosh(1.0);\n  const float d = cosh(1.0); b = d;\n}\n";
  std::vector<GlslToken> tokens = tokenizeGlsl(text);
  EXPECT_EQ(constDeclarationAt(tokens, text, 1), std::nullopt);  // global: glslang refuses it at any version
  std::optional<ConstDeclarationLines> a = constDeclarationAt(tokens, text, 4);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->first, 3);
  EXPECT_EQ(a->last, 4);
  EXPECT_EQ(constDeclarationAt(tokens, text, 5), std::nullopt);
  EXPECT_EQ(constDeclarationAt(tokens, text, 6), std::nullopt);
  std::vector<SourceInsertion> in = readOnlyConstInsertions(text, std::vector<ConstDeclarationLines>{*a});
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(in[0].offset, text.find("  const float a"));
  EXPECT_EQ(in[0].text, "#extension GL_ARB_shading_language_420pack : enable\n#line 3\n");
  EXPECT_EQ(in[1].offset, text.find("\n  float b"));
  EXPECT_EQ(in[1].text, "\n#extension GL_ARB_shading_language_420pack : disable\n#line 5");
}

TEST(UnfoldedConstants, OtherExtensionFeaturesStayOffOutsideTheDeclaration) {
  // GL_ARB_shading_language_420pack also allows initializer lists; only the const's lines get it.
  CompiledShader s = test::compileFs(fragment("  const float c = cosh(1.0);\n  float a[2] = {1.0, 2.0};\n"));
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(firstErrorText(s).substr(0, 2), "8:") << test::allDiagnostics(s);
}

}  // namespace
}  // namespace pipette::frontend
