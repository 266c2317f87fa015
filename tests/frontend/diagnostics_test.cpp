// Diagnostics point at the student's line and column, in clang style, whatever the frontend
// did to the text (legacy preamble, forced #version, CR line endings, BOM), and the cases
// glslang reports without a line (or not at all) get one.
#include <gtest/gtest.h>

#include <chrono>

#include "frontend/diagnostic.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

// Line 7 is `    vec3 n = mat2(1.0);` whose '=' is at column 12.
const char* kTypeErrorAt7_12 = R"(#version 330 core
out vec4 fragColor;
uniform float k;

void main()
{
    vec3 n = mat2(1.0);
    fragColor = vec4(n, k);
}
)";

void expectAt(const CompiledShader& s, int line, int column, const std::string& fragment = "") {
  ASSERT_FALSE(s.ok);
  const Diagnostic* d = firstError(s.diagnostics);
  ASSERT_NE(d, nullptr) << allDiagnostics(s);
  EXPECT_EQ(d->line, line) << allDiagnostics(s);
  EXPECT_EQ(d->column, column) << allDiagnostics(s);
  if (!fragment.empty()) {
    EXPECT_NE(d->message.find(fragment), std::string::npos) << d->message;
  }
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

}  // namespace

TEST(Diagnostics, TypeErrorHasLineColumnAndCaret) {
  CompiledShader s = compileFs(kTypeErrorAt7_12, "fs.frag");
  expectAt(s, 7, 12, "cannot convert from 'mat2' to 'vec3'");
  std::string text = formatDiagnostic(*firstError(s.diagnostics));
  EXPECT_EQ(text,
            "fs.frag:7:12: error: '=': cannot convert from 'mat2' to 'vec3'\n"
            "    vec3 n = mat2(1.0);\n"
            "           ^\n");
}

TEST(Diagnostics, UndeclaredIdentifierColumn) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(1.0) * brightnes;\n}\n");
  expectAt(s, 4, 19, "'brightnes': undeclared identifier");
}

TEST(Diagnostics, LinesAndColumnsSurviveTheLegacyPreamble) {
  // gl_ModelViewProjectionMatrix, gl_Vertex and gl_FragColor put a preamble before line 1.
  CompiledShader vs = compileVs("#version 110\nvoid main() {\n  vec3 p = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
                                "  gl_Position = vec4(p, 1.0);\n}\n");
  expectAt(vs, 3, 10, "cannot convert");
  CompiledShader fs = compileFs("void main()\n{\n  gl_FragColor = vec4(1.0);\n  float x = undefinedName;\n}\n");
  expectAt(fs, 4, 13, "undefinedName");
}

TEST(Diagnostics, BareCarriageReturnLineEndings) {
  CompiledShader s = compileFs(replaceAll(kTypeErrorAt7_12, "\n", "\r"));
  expectAt(s, 7, 12);
  EXPECT_EQ(firstError(s.diagnostics)->sourceLineText, "    vec3 n = mat2(1.0);");
}

TEST(Diagnostics, WindowsLineEndings) {
  CompiledShader s = compileFs(replaceAll(kTypeErrorAt7_12, "\n", "\r\n"));
  expectAt(s, 7, 12);
  EXPECT_EQ(firstError(s.diagnostics)->sourceLineText, "    vec3 n = mat2(1.0);");
}

TEST(Diagnostics, ByteOrderMarkIsStripped) {
  CompiledShader ok = compileFs("\xEF\xBB\xBF#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  EXPECT_TRUE(ok.ok) << allDiagnostics(ok);
  CompiledShader bad = compileFs(std::string("\xEF\xBB\xBF") + kTypeErrorAt7_12);
  expectAt(bad, 7, 12);
}

TEST(Diagnostics, NulByteIsReportedWithItsLine) {
  std::string text = "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(1.0);";
  text += '\0';
  text += " garbage that glslang would never see\n}\n";
  CompiledShader s = compileFs(text);
  expectAt(s, 4, 17, "NUL byte");
}

TEST(Diagnostics, UnknownVersionHasALine) {
  CompiledShader s = compileFs("// my shader\n#version 999\nvoid main() {}\n");
  expectAt(s, 2, 10, "'#version 999' is not a GLSL version");
  expectAt(compileFs("#version 310\nvoid main() {}\n"), 1, 10, "310 es");
  expectAt(compileFs("#version 330 cor\nvoid main() {}\n"), 1, 14, "unknown profile 'cor'");
}

TEST(Diagnostics, MissingMainHasALine) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nvoid shade() { c = vec4(1.0); }\n");
  ASSERT_FALSE(s.ok);
  const Diagnostic* d = firstError(s.diagnostics);
  ASSERT_NE(d, nullptr);
  EXPECT_GT(d->line, 0);
  EXPECT_NE(d->message.find("no 'main' function"), std::string::npos) << d->message;
  // A near miss is pointed at.
  expectAt(compileFs("#version 330 core\nout vec4 c;\nvoid Main() { c = vec4(1.0); }\n"), 3, 6, "'Main'");
}

TEST(Diagnostics, RecursionPointsAtTheCall) {
  CompiledShader s = compileFs(R"(#version 330 core
out vec4 c;
float fact(float n) {
  return n <= 1.0 ? 1.0 : n * fact(n - 1.0);
}
void main() { c = vec4(fact(3.0)); }
)");
  expectAt(s, 4, 31, "'fact' calls itself");
  CompiledShader mutual = compileFs(R"(#version 330 core
out vec4 c;
float odd(float n);
float even(float n) { return n == 0.0 ? 1.0 : odd(n - 1.0); }
float odd(float n) { return n == 0.0 ? 0.0 : even(n - 1.0); }
void main() { c = vec4(even(4.0)); }
)");
  ASSERT_FALSE(mutual.ok);
  const Diagnostic* d = firstError(mutual.diagnostics);
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find("recursion: even -> odd -> even"), std::string::npos) << d->message;
  EXPECT_EQ(d->line, 5);
  EXPECT_EQ(d->column, 46);
  ASSERT_GE(mutual.diagnostics.size(), 2u);
  EXPECT_EQ(mutual.diagnostics[1].severity, Severity::Note);
  EXPECT_EQ(mutual.diagnostics[1].line, 4);
}

TEST(Diagnostics, MacroBombIsRefusedQuickly) {
  std::string text = "#version 330 core\nout vec4 c;\n#define a0 1.0+\n";
  for (int i = 1; i <= 40; ++i) text += "#define a" + std::to_string(i) + " a" + std::to_string(i - 1) + " a" + std::to_string(i - 1) + "\n";
  text += "void main() {\n  float x = a40 1.0;\n  c = vec4(x);\n}\n";
  auto start = std::chrono::steady_clock::now();
  CompiledShader s = compileFs(text);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  expectAt(s, 45, 13, "macro expansion of 'a40'");
  EXPECT_LT(seconds, 2.0);
}

TEST(Diagnostics, FunctionLikeMacroBombIsRefused) {
  std::string text = "#version 330 core\nout vec4 c;\n#define f0(x) (x + x)\n";
  for (int i = 1; i <= 40; ++i) text += "#define f" + std::to_string(i) + "(x) f" + std::to_string(i - 1) + "(f" + std::to_string(i - 1) + "(x))\n";
  text += "void main() { c = vec4(f40(1.0)); }\n";
  CompiledShader s = compileFs(text);
  ASSERT_FALSE(s.ok);
  EXPECT_NE(allDiagnostics(s).find("macro expansion of 'f40'"), std::string::npos) << allDiagnostics(s);
}

TEST(Diagnostics, OrdinaryMacrosAreFine) {
  CompiledShader s = compileFs("#version 330 core\n#define PI 3.14159\n#define SQ(x) ((x) * (x))\nout vec4 c;\n"
                               "void main() { c = vec4(SQ(PI), SQ(SQ(2.0)), 0.0, 1.0); }\n");
  EXPECT_TRUE(s.ok) << allDiagnostics(s);
}

TEST(Diagnostics, ThousandsOfNestedCallsDoNotCrash) {
  std::string nested = "1.0";
  for (int i = 0; i < 5000; ++i) nested = "f(" + nested + ")";
  auto start = std::chrono::steady_clock::now();
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nfloat f(float x) { return x * 0.5; }\n"
                               "void main() { c = vec4(" + nested + "); }\n");
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(s.ok) << allDiagnostics(s).substr(0, 500);
  EXPECT_LT(seconds, 10.0);
  std::string parens(30000, '(');
  CompiledShader deep = compileFs("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(" + parens + "1.0" +
                                  std::string(30000, ')') + "); }\n");
  ASSERT_FALSE(deep.ok);
  EXPECT_NE(allDiagnostics(deep).find("nests too deeply"), std::string::npos);
  EXPECT_LT(allDiagnostics(deep).size(), 1000u);  // the long line is shown as a window
}

TEST(Diagnostics, DeprecationWarningsWeCausedAreDropped) {
  // `attribute` is a 1.10 keyword; compiling at 330 must not warn "deprecated in version 130".
  CompiledShader s = compileVs("#version 110\nattribute vec4 p;\nvoid main() { gl_Position = p; }\n");
  EXPECT_TRUE(s.ok) << allDiagnostics(s);
  EXPECT_TRUE(s.diagnostics.empty()) << allDiagnostics(s);
}

TEST(Diagnostics, FormatWithoutLineOrColumn) {
  Diagnostic noLine{Severity::Error, "a.frag", 0, 0, "something", ""};
  EXPECT_EQ(formatDiagnostic(noLine), "a.frag: error: something\n");
  Diagnostic noColumn{Severity::Warning, "a.frag", 3, 0, "careful", "  x = 1;"};
  EXPECT_EQ(formatDiagnostic(noColumn), "a.frag:3: warning: careful\n  x = 1;\n");
  Diagnostic tabs{Severity::Note, "a.frag", 2, 3, "here", "\t\tx"};
  EXPECT_EQ(formatDiagnostic(tabs), "a.frag:2:3: note: here\n\t\tx\n\t\t^\n");
  EXPECT_TRUE(hasErrors({noLine}));
  EXPECT_FALSE(hasErrors({noColumn, tabs}));
}

TEST(Diagnostics, SyntaxErrorLine) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nvoid main() {\n  float x = 1.0\n  c = vec4(x);\n}\n");
  ASSERT_FALSE(s.ok);
  const Diagnostic* d = firstError(s.diagnostics);
  ASSERT_NE(d, nullptr);
  // glslang notices at the next token (5:3); the `;` is missing at the end of line 4.
  EXPECT_EQ(d->line, 4);
  EXPECT_EQ(d->column, 16) << allDiagnostics(s);
  EXPECT_EQ(d->message, "missing ';' at the end of this line");
}

}  // namespace pipette::frontend::test
