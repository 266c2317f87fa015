// Float literals are read at float precision (GLSL 1.10 4.1.4), so constant folding starts
// from the value the shader means: which literals are rewritten, to what, and the effect on a
// folded constant.
#include <gtest/gtest.h>

#include "frontend/float_literals.hpp"
#include "frontend/shader_lowering.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend {
namespace {

std::string rounded(const std::string& text) { return test::withInsertions(text, roundFloatLiterals); }

TEST(FloatLiterals, InexactLiteralsBecomeTheirFloatValue) {
  EXPECT_EQ(rounded("float x = 3.1415926535;"), "float x = 3.1415927410125732;");
  EXPECT_EQ(rounded("float y = 0.1f + 1e-1F;"), "float y = 0.10000000149011612f + 0.10000000149011612F;");
  EXPECT_EQ(rounded("float z = 16777217.0;"), "float z = 16777216.0;");
  EXPECT_EQ(rounded("#define PI 3.14159265358979\n"), "#define PI 3.1415927410125732\n");
}

TEST(FloatLiterals, OthersStayAsWritten) {
  for (const char* text : {"float a = 1.0 + 0.5 + 2e3 + .25;", "double d = 0.1lf + 0.1LF;", "int i = 0x10 + 7 + 010;",
                           "float big = 1e50;", "#if VALUE > 1\n#endif\n", "#line 12\n"})
    EXPECT_EQ(rounded(text), text);
}

TEST(FloatLiterals, FoldingStartsFromTheFloat) {
  // degrees() of the double 3.1415926535 is 179.99999999, of the float 3.14159274 180.000005.
  CompiledShader s = test::compileFs(
      "#version 120\nvoid main() {\n  const int x = int(degrees(3.1415926535));\n  float a[x - 179];\n"
      "  a[0] = 1.0;\n  gl_FragColor = vec4(a[0]);\n}\n");
  EXPECT_TRUE(s.ok) << test::allDiagnostics(s);
}

}  // namespace
}  // namespace pipette::frontend
