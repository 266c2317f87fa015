// `float ambient = 1/2;` warns (with line, column and the value it really is); an integer
// division used as an int, one that does not truncate, or one with a float operand does not.
#include <gtest/gtest.h>

#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

std::vector<Diagnostic> divisionWarnings(const std::string& body, const std::string& version = "330 core") {
  CompiledShader s = compileFs("#version " + version + "\nout vec4 c;\nuniform float k;\nvoid main() {\n" + body +
                               "\n  c = vec4(k);\n}\n");
  EXPECT_TRUE(s.ok) << body << allDiagnostics(s);
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : s.diagnostics)
    if (d.message.find("divides two integers") != std::string::npos) out.push_back(d);
  return out;
}

}  // namespace

TEST(IntegerDivision, TruncationUsedAsAFloatIsWarned) {
  std::vector<Diagnostic> w = divisionWarnings("  float ambient = 1/2;");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].severity, Severity::Warning);
  EXPECT_EQ(w[0].line, 5);
  EXPECT_EQ(w[0].column, 19);
  EXPECT_EQ(w[0].message, "'1/2' divides two integers, so it is 0, not 0.5, before it becomes a float; write 1.0/2.0");
  for (const char* body : {"  vec3 v = vec3(1/3); k * v.x;", "  float b = k * (3/4);", "  float q = 7/2 + k;",
                           "  float a = 3.14159265358979 + 1/2;", "  float e = 1/2 * k;"})
    EXPECT_EQ(divisionWarnings(body).size(), 1u) << body;
  EXPECT_EQ(divisionWarnings("  vec4 v = vec4(1/3, 0.0, 0.0, 1.0);", "300 es\nprecision mediump float;").size(), 1u);
}

TEST(IntegerDivision, IntegerUsesAndExactDivisionsAreNot) {
  for (const char* body : {"  int halves = 1/2;", "  ivec3 m = ivec3(10/3);", "  vec3 n = vec3(ivec3(10/3)); k * n.x;", "  float f = 4/2;", "  float g = 1.0/2.0;", "  float h = 1/2.0;",
                           "  ivec2 i = ivec2(3/2);", "  float a[3/2]; a[0] = 1.0;", "  float x = k * 2/3;",
                           "  // float y = 1/2;", "  int j = 7; float z = float(j/2);"})
    EXPECT_TRUE(divisionWarnings(body).empty()) << body;
}

}  // namespace pipette::frontend::test
