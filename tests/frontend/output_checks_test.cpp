// The checks of what a stage writes: gl_FragColor together with own outputs is an error (as Mesa
// says); no gl_Position, or no colour, is a warning at the line that explains it; writes through
// out parameters, swizzles, arrays and helper functions count; correct shaders get nothing.
#include <gtest/gtest.h>

#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

std::vector<Diagnostic> warnings(const CompiledShader& s) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : s.diagnostics)
    if (d.severity == Severity::Warning) out.push_back(d);
  return out;
}

}  // namespace

TEST(OutputChecks, VertexShaderWithoutGlPositionIsWarnedAtMain) {
  CompiledShader s = compileVs("#version 330 core\nin vec3 p;\nout vec3 v;\nvoid main() { v = p; }\n");
  ASSERT_TRUE(s.ok) << allDiagnostics(s);
  std::vector<Diagnostic> w = warnings(s);
  ASSERT_EQ(w.size(), 1u) << allDiagnostics(s);
  EXPECT_EQ(w[0].line, 4);
  EXPECT_EQ(w[0].column, 6);
  EXPECT_NE(w[0].message.find("never writes gl_Position"), std::string::npos);
}

TEST(OutputChecks, EveryWayOfWritingCounts) {
  for (const char* body : {"gl_Position = vec4(p, 1.0);", "gl_Position.xyz = p; gl_Position.w = 1.0;", "place(gl_Position);",
                           "if (p.x > 0.0) gl_Position = vec4(p, 1.0);"}) {
    CompiledShader s = compileVs(std::string("#version 330 core\nin vec3 p;\nvoid place(out vec4 o) { o = vec4(p, 1.0); }\n"
                                             "void main() { ") + body + " }\n");
    ASSERT_TRUE(s.ok) << body << allDiagnostics(s);
    EXPECT_TRUE(warnings(s).empty()) << body << allDiagnostics(s);
  }
  CompiledShader legacy = compileVs("#version 110\nvoid main() { gl_Position = ftransform(); }\n");
  EXPECT_TRUE(legacy.diagnostics.empty()) << allDiagnostics(legacy);
}

TEST(OutputChecks, FragmentShaderThatWritesNoColour) {
  CompiledShader declared = compileFs("#version 330 core\nin vec3 n;\nout vec4 color;\nvoid main() { vec4 c = vec4(n, 1.0); }\n");
  ASSERT_TRUE(declared.ok);
  std::vector<Diagnostic> w = warnings(declared);
  ASSERT_EQ(w.size(), 1u) << allDiagnostics(declared);
  EXPECT_EQ(w[0].line, 3);
  EXPECT_EQ(w[0].column, 10);
  EXPECT_NE(w[0].message.find("'color' is declared but never written"), std::string::npos);
  CompiledShader none = compileFs("#version 110\nvoid main() { vec4 c = vec4(1.0); }\n");
  ASSERT_EQ(warnings(none).size(), 1u) << allDiagnostics(none);
  EXPECT_EQ(warnings(none)[0].line, 2);
  EXPECT_NE(warnings(none)[0].message.find("writes no colour"), std::string::npos);
  for (const char* ok : {"#version 110\nvoid main() { gl_FragColor = vec4(1.0); }\n",
                         "#version 110\nvoid main() { gl_FragData[0] = vec4(1.0); }\n",
                         "#version 330 core\nout vec4 c[2];\nvoid main() { c[1].rgb = vec3(1.0); }\n",
                         "#version 330 core\nout vec4 c;\nvoid shade(inout vec4 o) { o *= 0.5; }\nvoid main() { shade(c); }\n"}) {
    CompiledShader s = compileFs(ok);
    EXPECT_TRUE(s.ok && s.diagnostics.empty()) << ok << allDiagnostics(s);
  }
}

TEST(OutputChecks, GlFragColorAndOwnOutputsTogetherIsAnError) {
  CompiledShader s = compileFs("#version 130\nout vec4 color;\nvoid main() {\n  color = vec4(1.0);\n  gl_FragColor = vec4(0.5);\n}\n");
  ASSERT_FALSE(s.ok);
  const Diagnostic* e = firstError(s.diagnostics);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->line, 5);
  EXPECT_EQ(e->column, 3);
  EXPECT_NE(e->message.find("writes both 'gl_FragColor' and 'color'"), std::string::npos) << e->message;
  CompiledShader data = compileFs("#version 120\nvoid main() { gl_FragColor = vec4(1.0); gl_FragData[1] = vec4(0.0); }\n");
  EXPECT_FALSE(data.ok) << allDiagnostics(data);
}

TEST(OutputChecks, ExampleShadersGetNoDiagnosticsAtAll) {
  for (const char* name : {"flat", "gouraud", "phong", "lambert", "textured", "normal_map", "environment_map", "legacy/lambert",
                           "es/textured"}) {
    for (const char* ext : {".vert", ".frag"}) {
      CompiledShader s = compileFile(std::string("shaders/examples/") + name + ext);
      EXPECT_TRUE(s.ok && s.diagnostics.empty()) << name << ext << "\n" << allDiagnostics(s);
    }
  }
  for (const char* scene : {"shaders/examples/scenes/sky.frag", "shaders/examples/scenes/glass.frag"}) {
    CompiledShader s = compileFile(scene);
    EXPECT_TRUE(s.ok && s.diagnostics.empty()) << scene << "\n" << allDiagnostics(s);
  }
}

}  // namespace pipette::frontend::test
