// `pipette compile` takes what `pipette render` takes (issue #12 item 5): a fragment-only
// Shadertoy file compiles with render's wrapper and its errors keep the student's lines; a
// Book-of-Shaders file compiles as it is; .glsl files get their stage from the code; --stage is
// asked for only when the code cannot tell.
#include <gtest/gtest.h>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

constexpr const char* kShadertoy =
    "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
    "    vec2 uv = fragCoord / iResolution.xy;\n"
    "    fragColor = vec4(uv, 0.5 + 0.5 * sin(iTime), 1.0);\n"
    "}\n";

TEST(CompileFragmentOnly, ShadertoyCompilesWithRendersWrapper) {
  for (const char* name : {"toy.glsl", "toy.frag", "toy.fs"}) {
    CliRun r = runPipette("compile " + writeTemp(name, kShadertoy));
    EXPECT_EQ(r.status, 0) << name << ":\n" << r.out;
    EXPECT_EQ(r.out, "ok\n") << name;
  }
  // Its reflection shows the wrapper's uniforms the student uses.
  CliRun reflect = runPipette("compile " + writeTemp("toy2.glsl", kShadertoy) + " --reflect");
  EXPECT_NE(reflect.out.find("iResolution"), std::string::npos) << reflect.out;
}

TEST(CompileFragmentOnly, ShadertoyErrorsUseTheStudentsLinesAndGlslEs300Rules) {
  // WebGL 2's GLSL ES 3.00 converts no int to float: line 3 as the student counts it.
  std::string path = writeTemp("toy_bad.glsl",
                               "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                               "    vec2 uv = fragCoord / iResolution.xy;\n"
                               "    float x = 1;\n"
                               "    fragColor = vec4(uv, x, 1.0);\n"
                               "}\n");
  CliRun r = runPipette("compile " + path);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(path + ":3:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("GLSL ES 3.00"), std::string::npos) << r.out;
}

TEST(CompileFragmentOnly, BookOfShadersAndGlslExtensions) {
  const std::string bookOfShaders =
      "#ifdef GL_ES\nprecision mediump float;\n#endif\nuniform vec2 u_resolution;\nuniform float u_time;\n"
      "void main() {\n  vec2 st = gl_FragCoord.xy / u_resolution;\n  gl_FragColor = vec4(st, abs(sin(u_time)), 1.0);\n}\n";
  for (const char* name : {"bos.glsl", "bos.fs", "bos.frag"}) {
    CliRun r = runPipette("compile " + writeTemp(name, bookOfShaders));
    EXPECT_EQ(r.status, 0) << name << ":\n" << r.out;
  }
  // A vertex shader in a .glsl file: gl_Position says so.
  const std::string vertex = "attribute vec3 aPosition;\nuniform mat4 uMVP;\n"
                             "void main() { gl_Position = uMVP * vec4(aPosition, 1.0); }\n";
  CliRun v = runPipette("compile " + writeTemp("vertex.glsl", vertex) + " --reflect");
  EXPECT_EQ(v.status, 0) << v.out;
  EXPECT_NE(v.out.find("aPosition"), std::string::npos) << v.out;
  EXPECT_EQ(runPipette("compile " + writeTemp("pos.vs", vertex)).status, 0);
  // A pair of .glsl files is linked, whichever order the code says.
  std::string vs = writeTemp("pair_v.glsl", "attribute vec3 aPosition;\nvarying vec3 v;\n"
                                            "void main() { v = aPosition; gl_Position = vec4(aPosition, 1.0); }\n");
  std::string fs = writeTemp("pair_f.glsl", "varying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n");
  EXPECT_EQ(runPipette("compile " + fs + " " + vs).status, 0);
  // pipette render tells .glsl stages the same way.
  expectUsageError("render " + writeTemp("vertex2.glsl", vertex), "is a vertex shader; give a fragment shader too");
  expectUsageError("render " + fs + " " + vs, "give the vertex shader first");
}

TEST(CompileFragmentOnly, StageIsAskedForOnlyWhenTheCodeCannotTell) {
  // A helper file with nothing stage-specific needs --stage; code of both stages too.
  std::string helper = writeTemp("helper.glsl", "#version 330 core\nuniform vec3 uColor;\nvec3 tint(vec3 c) { return c * uColor; }\n");
  expectUsageError("compile " + helper, "use --stage vert or --stage frag");
  CliRun withStage = runPipette("compile " + helper + " --stage frag");
  EXPECT_NE(withStage.out.find("main"), std::string::npos) << withStage.out;  // then it lacks main()
}

}  // namespace
}  // namespace pipette::cli::test
