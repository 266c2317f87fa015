// Unsized uniform arrays sized from their initializer (GLSL 1.20 4.1.9): which declarations get
// a size, that the compiled array has it and keeps the initializer's values, and that
// diagnostics still point at the student's line and column.
#include <gtest/gtest.h>

#include "frontend/shader_lowering.hpp"
#include "frontend/source_text.hpp"
#include "frontend/unsized_array_initializers.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend {
namespace {

std::vector<std::pair<std::string, std::string>> sizesOf(std::string_view text) {
  std::vector<std::pair<std::string, std::string>> out;  // (text before the insertion's ']', size)
  for (const SourceInsertion& s : sizeUnsizedUniformArrays(tokenizeGlsl(text))) {
    std::string_view before = text.substr(0, s.offset);
    out.emplace_back(std::string(before.substr(before.size() >= 3 ? before.size() - 3 : 0)), s.text);
  }
  return out;
}

using Sizes = std::vector<std::pair<std::string, std::string>>;

TEST(UnsizedArrayInitializers, SizeIsTheConstructorsElementCount) {
  EXPECT_EQ(sizesOf("uniform float a[] = float[](0,1,2,3,4);"), (Sizes{{" a[", "5"}}));
  EXPECT_EQ(sizesOf("uniform vec4 p[] = vec4[](\n  vec4(1.0, 0.5, 1.0, 0.0),\n  vec4(f(1, 2)));"), (Sizes{{" p[", "2"}}));
  EXPECT_EQ(sizesOf("layout(location = 1) uniform highp float[] b = float[3](1.0, 2.0, 3.0);"), (Sizes{{"at[", "3"}}));
  EXPECT_EQ(sizesOf("uniform int a[] = int[](1), c[] = int[](1, 2);"), (Sizes{{" a[", "1"}, {" c[", "2"}}));
}

TEST(UnsizedArrayInitializers, OtherDeclarationsAreLeftAlone) {
  EXPECT_TRUE(sizesOf("float a[] = float[](1.0, 2.0);").empty());  // glslang sizes these itself
  EXPECT_TRUE(sizesOf("uniform float a[];").empty());
  EXPECT_TRUE(sizesOf("uniform float a[] = b;").empty());
  EXPECT_TRUE(sizesOf("uniform float a[4] = float[](1.0, 2.0, 3.0, 4.0);").empty());
  EXPECT_TRUE(sizesOf("uniform float a[] = float[]();").empty());
  EXPECT_TRUE(sizesOf("uniform float a[] = float[](1.0, 2.0;").empty());
  EXPECT_TRUE(sizesOf("uniform Block { float x[]; } b;").empty());
}

TEST(UnsizedArrayInitializers, GlslangReadsTheSizeOnTheSameLine) {
  SourceText text("#version 120\nuniform float a[] = float[](1.0, 2.0);\nuniform int b[] = int[](1);\n");
  LoweringPlan plan = planLowering(findVersionDirective(text), ShaderStage::Fragment, text.text());
  EXPECT_EQ(textForGlslang(plan, text.text()),
            "//#version 120\nuniform float a[2] = float[](1.0, 2.0);\nuniform int b[1] = int[](1);\n");
}

TEST(UnsizedArrayInitializers, CompiledArrayHasTheSizeAndTheValues) {
  CompiledShader s = test::compileFs(
      "#version 120\nuniform float a[] = float[](0.0, 1.0, 2.0, 3.0, 4.0);\n"
      "void main() { gl_FragColor = a.length() == 5 ? vec4(a[4]) : vec4(0.0); }\n");
  ASSERT_TRUE(s.ok) << test::allDiagnostics(s);
  const UniformVariable* a = s.reflection.findUniform("a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->arraySize, 5);
  ASSERT_EQ(s.reflection.uniformInitializers.size(), 1u);
  EXPECT_EQ(s.reflection.uniformInitializers[0].values, (std::vector<double>{0, 1, 2, 3, 4}));
}

TEST(UnsizedArrayInitializers, DiagnosticsKeepTheStudentsLineAndColumn) {
  CompiledShader s = test::compileFs(
      "#version 120\nuniform float a[] = float[](0.0, 1.0); float c = nope;\n"
      "void main() { gl_FragColor = vec4(a[1] + c); }\n");
  ASSERT_FALSE(s.ok);
  const Diagnostic* e = test::firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, 2);
  EXPECT_EQ(e->column, 50) << test::allDiagnostics(s);
  EXPECT_NE(e->message.find("nope"), std::string::npos) << e->message;
}

}  // namespace
}  // namespace pipette::frontend
