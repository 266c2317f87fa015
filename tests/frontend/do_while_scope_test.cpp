// Braces around a do-while body that is one simple statement, so that its declarations end
// before the test (GLSL 4.60 6.3); other bodies are left as written.
#include <gtest/gtest.h>

#include "frontend/do_while_scope.hpp"
#include "frontend/shader_lowering.hpp"
#include "frontend/source_text.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend {
namespace {

// The text with the insertions applied.
std::string braced(const std::string& text) { return test::withInsertions(text, scopeDoWhileBodies); }

TEST(DoWhileScope, SimpleBodiesGetTheirOwnScope) {
  EXPECT_EQ(braced("do\n  int i = (j++, 0);\nwhile (i <= 0);"), "do\n  {int i = (j++, 0);}\nwhile (i <= 0);");
  EXPECT_EQ(braced("do x = f(a[1], b); while (x < 3);"), "do {x = f(a[1], b);} while (x < 3);");
}

TEST(DoWhileScope, OtherBodiesStayAsWritten) {
  for (const char* text : {"do { int i = 0; } while (i < 3);", "do if (a) b++; while (b < 3);",
                           "do while (a) a--; while (b);", "do for (;;) break; while (b);", "do ; while (b);",
                           "#define LOOP do x++; while (x < 3)\n", "do x++;\n#if A\nwhile (x < 3);\n#endif\n"})
    EXPECT_EQ(braced(text), text);
}

TEST(DoWhileScope, DiagnosticsKeepTheStudentsLinesAndColumns) {
  CompiledShader s = test::compileFs(
      "#version 110\nvoid main()\n{\n  int i = 17;\n  int j = -2;\n  do\n    int i = (j++, 0);\n  while (i <= 0 && j < 3);\n"
      "  gl_FragColor = vec4(float(j), 0.0, 0.0, undeclared);\n}\n");
  const Diagnostic* e = test::firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, 9);  // lines and columns are the student's
  EXPECT_EQ(e->column, 43) << test::allDiagnostics(s);
}

}  // namespace
}  // namespace pipette::frontend
