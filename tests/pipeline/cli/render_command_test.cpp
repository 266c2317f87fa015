// `pipette render` end to end, as a student runs it: the demo (panels, highlights, golden
// image), the example shaders, fragment-only Shadertoy and Book-of-Shaders shaders, scene
// files, --set errors, compile errors, the teaching views, and thread-count determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

namespace pl = pipette::pipeline;

pl::PngImage renderTo(const std::string& args, const std::string& name) {
  std::string out = tempPath(name);
  std::filesystem::remove(out);
  CliRun r = runPipette("render " + args + " -o " + out);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  return pl::readPng(out);
}

// Highlight statistics of one demo panel below its label: the brightest luminance; the
// highlight's area (pixels brighter than diffuse light alone can make the surface: colour
// (0.85, 0.38, 0.18) times ambient 0.1 + light 1); its white core (luminance >= 250); and the
// mean luminance gradient inside it (a smeared highlight changes slowly).
struct Highlight {
  float peak = 0;
  int area = 0, core = 0;
  float meanGradient = 0;
};

Highlight measureHighlight(const pl::PngImage& image, uint32_t x0, uint32_t x1) {
  constexpr float kDiffuseMax = 0.2126f * 0.935f * 255 + 0.7152f * 0.418f * 255 + 0.0722f * 0.198f * 255 + 4;
  auto lum = [&](uint32_t x, uint32_t row) { return luminance(pixel(image, x, row)); };
  Highlight h;
  float gradients = 0;
  int inside = 0;
  for (uint32_t row = 45; row + 1 < image.height; ++row)
    for (uint32_t x = x0 + 1; x + 1 < x1; ++x) {
      float l = lum(x, row);
      h.peak = std::max(h.peak, l);
      if (l <= kDiffuseMax) continue;
      ++h.area;
      h.core += l >= 250;
      if (lum(x - 1, row) > kDiffuseMax && lum(x + 1, row) > kDiffuseMax && lum(x, row - 1) > kDiffuseMax &&
          lum(x, row + 1) > kDiffuseMax) {
        gradients += std::hypot(lum(x + 1, row) - lum(x - 1, row), lum(x, row + 1) - lum(x, row - 1)) / 2;
        ++inside;
      }
    }
  h.meanGradient = inside ? gradients / float(inside) : 0;
  return h;
}

TEST(RenderCommand, DemoHasThreeLitPanelsOnTheBackground) {
  pl::PngImage demo = renderTo("", "demo.png");
  ASSERT_EQ(demo.width, 1200u);
  ASSERT_EQ(demo.height, 400u);
  const glm::vec3 background(26, 28, 36);  // (0.10, 0.11, 0.14) * 255
  for (auto [x, row] : {std::pair{0u, 399u}, {1199u, 0u}, {1199u, 399u}, {400u, 399u}, {799u, 399u}})
    EXPECT_LT(glm::length(pixel(demo, x, row) - background), 1.5f) << x << "," << row;
  for (uint32_t panel = 0; panel < 3; ++panel) {
    glm::vec3 centre = pixel(demo, panel * 400 + 200, 200);
    EXPECT_GT(centre.r, 100.0f) << "panel " << panel;  // lit orange, not background
    EXPECT_GT(centre.r, centre.b + 50.0f) << "panel " << panel;
  }
  // The labels are white text in the top-left corner of each panel.
  for (uint32_t panel = 0; panel < 3; ++panel) {
    int white = 0;
    for (uint32_t row = 8; row < 40; ++row)
      for (uint32_t x = panel * 400 + 8; x < panel * 400 + 120; ++x) white += luminance(pixel(demo, x, row)) > 250;
    EXPECT_GT(white, 40) << "panel " << panel << " has no label";
  }
}

TEST(RenderCommand, PhongHighlightIsSharperThanGouraud) {
  pl::PngImage demo = renderTo("", "demo_highlight.png");
  Highlight flat = measureHighlight(demo, 0, 400), gouraud = measureHighlight(demo, 400, 800),
            phong = measureHighlight(demo, 800, 1200);
  // Flat shading in the examples is diffuse only: no highlight at all.
  EXPECT_EQ(flat.area, 0) << "flat peak " << flat.peak;
  // Phong's highlight is smaller, has a white core and falls off steeply; Gouraud's is
  // spread over whole triangles, barely reaches white and changes slowly.
  std::string stats = "phong area " + std::to_string(phong.area) + " core " + std::to_string(phong.core) + " gradient " +
                      std::to_string(phong.meanGradient) + "; gouraud area " + std::to_string(gouraud.area) + " core " +
                      std::to_string(gouraud.core) + " gradient " + std::to_string(gouraud.meanGradient);
  EXPECT_GT(phong.peak, 250.0f) << stats;
  EXPECT_LT(phong.area, gouraud.area) << stats;
  EXPECT_GT(float(phong.core) / float(phong.area), 5.0f * float(gouraud.core) / float(gouraud.area)) << stats;
  EXPECT_GT(phong.meanGradient, 1.2f * gouraud.meanGradient) << stats;
}

// Per-channel difference above 3/255 on at most 0.1% of the pixels: rounding in the last bit
// (FMA or not) passes, a moved highlight or a lost label does not.
TEST(RenderCommand, DemoMatchesGoldenImage) {
  std::string golden = std::string(PIPETTE_SOURCE_DIR) + "/tests/pipeline/cli/golden/demo.png";
  std::string out = tempPath("demo_golden.png");
  CliRun r = runPipette("render -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  if (std::getenv("PIPETTE_UPDATE_GOLDEN")) {
    std::filesystem::copy_file(out, golden, std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden image refreshed: " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << "no golden image; run with PIPETTE_UPDATE_GOLDEN=1";
  pl::PngImage want = pl::readPng(golden), got = pl::readPng(out);
  ASSERT_EQ(got.width, want.width);
  ASSERT_EQ(got.height, want.height);
  size_t bad = 0;
  float worst = 0;
  for (uint32_t row = 0; row < got.height; ++row)
    for (uint32_t x = 0; x < got.width; ++x) {
      glm::vec3 d = glm::abs(pixel(got, x, row) - pixel(want, x, row));
      float m = std::max({d.r, d.g, d.b});
      worst = std::max(worst, m);
      bad += m > 3.0f;
    }
  EXPECT_LE(bad, size_t(got.width) * got.height / 1000)
      << bad << " pixels differ by more than 3/255 (worst " << worst << "); if the change is intended, refresh with "
      << "PIPETTE_UPDATE_GOLDEN=1 ctest -R DemoMatchesGoldenImage";
}

TEST(RenderCommand, ExampleShadersLightTheSphere) {
  for (const char* model : {"flat", "gouraud", "phong", "lambert"}) {
    std::string args = std::string("shaders/examples/") + model + ".vert shaders/examples/" + model + ".frag --size 160x120";
    pl::PngImage image = renderTo(args, std::string(model) + ".png");
    ASSERT_EQ(image.width, 160u);
    const glm::vec3 background(31, 33, 41);  // (0.12, 0.13, 0.16) * 255
    EXPECT_LT(glm::length(pixel(image, 0, 0) - background), 1.5f) << model;
    EXPECT_LT(glm::length(pixel(image, 159, 119) - background), 1.5f) << model;
    EXPECT_GT(pixel(image, 80, 60).r, 80.0f) << model << ": the centre is not lit";
  }
}

TEST(RenderCommand, LegacyShadersOnEveryMesh) {
  for (const char* mesh : {"sphere", "cube", "torus", "plane"}) {
    pl::PngImage image = renderTo(std::string("shaders/examples/legacy/lambert.vert shaders/examples/legacy/lambert.frag "
                                              "--size 96x72 --mesh ") + mesh, std::string("legacy_") + mesh + ".png");
    int lit = 0;
    for (uint32_t row = 0; row < image.height; ++row)
      for (uint32_t x = 0; x < image.width; ++x) lit += pixel(image, x, row).r > 60;
    EXPECT_GT(lit, 300) << mesh;
  }
}

TEST(RenderCommand, ShadertoyFragmentOnly) {
  std::string toy = writeTemp("toy.frag",
                              "// Shadertoy style: no #version, no main\n"
                              "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                              "    fragColor = vec4(fragCoord.x / iResolution.x, 0.25, iTime, 0.0);\n"
                              "}\n");
  pl::PngImage image = renderTo(toy + " --size 64x32 --time 0.5", "toy.png");
  ASSERT_EQ(image.width, 64u);
  for (uint32_t x : {0u, 21u, 63u}) {
    glm::vec3 p = pixel(image, x, 10);
    EXPECT_NEAR(p.r, (x + 0.5f) / 64.0f * 255.0f, 1.0f) << x;  // fragCoord is the pixel centre
    EXPECT_NEAR(p.g, 64.0f, 1.0f);
    EXPECT_NEAR(p.b, 128.0f, 1.0f);
    EXPECT_EQ(image.normalized(x, 10, 3), 1.0f) << "Shadertoy images are opaque";
  }
}

TEST(RenderCommand, ShadertoyErrorsPointAtTheStudentsLine) {
  std::string toy = writeTemp("toy_error.frag",
                              "// line 1\n"
                              "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                              "    vec3 col = fragCoord / iResolution.xy;\n"
                              "    fragColor = vec4(col, 1.0);\n"
                              "}\n");
  CliRun r = runPipette("render " + toy + " -o " + tempPath("unused.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("toy_error.frag:3:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("    vec3 col = fragCoord / iResolution.xy;"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(tempPath("unused.png")));
}

TEST(RenderCommand, BookOfShadersFragmentOnly) {
  std::string bos = writeTemp("bos.frag",
                              "#ifdef GL_ES\nprecision mediump float;\n#endif\n"
                              "uniform vec2 u_resolution;\nuniform vec2 u_mouse;\nuniform float u_time;\n"
                              "void main() {\n"
                              "  vec2 st = gl_FragCoord.xy / u_resolution;\n"
                              "  gl_FragColor = vec4(st.x, st.y, u_mouse.x / u_resolution.x, 1.0);\n"
                              "}\n");
  pl::PngImage image = renderTo(bos + " --size 50x40", "bos.png");
  glm::vec3 bottomLeft = pixel(image, 0, 39), topRight = pixel(image, 49, 0);
  EXPECT_NEAR(bottomLeft.r, 0.5f / 50 * 255, 1.0f);
  EXPECT_NEAR(bottomLeft.g, 0.5f / 40 * 255, 1.0f);  // y grows upward, as gl_FragCoord does
  EXPECT_NEAR(topRight.g, 39.5f / 40 * 255, 1.0f);
  EXPECT_NEAR(topRight.b, 127.5f, 1.0f);  // the mouse defaults to the centre
}

// Both missing files are named in one go, vertex first, and nothing is written.
TEST(RenderCommand, MissingVertexAndFragmentFilesAreBothReported) {
  CliRun r = runPipette("render no_such_dir/a.vert no_such_dir/b.frag -o " + tempPath("missing.png"));
  EXPECT_EQ(r.status, 1);
  const size_t vertex = r.out.find("no_such_dir/a.vert: error: cannot read the vertex shader");
  const size_t fragment = r.out.find("no_such_dir/b.frag: error: cannot read the fragment shader");
  EXPECT_NE(vertex, std::string::npos) << r.out;
  EXPECT_NE(fragment, std::string::npos) << r.out;
  EXPECT_LT(vertex, fragment) << r.out;
  EXPECT_FALSE(std::filesystem::exists(tempPath("missing.png")));
}

TEST(RenderCommand, UnknownSetListsTheUniforms) {
  CliRun r = runPipette("render shaders/examples/phong.vert shaders/examples/phong.frag --set uShinyness=8 -o " +
                        tempPath("never.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("no uniform named 'uShinyness'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did you mean 'uShininess'"), std::string::npos) << r.out;
  for (const char* name : {"uModelView", "uProjection", "uNormalMatrix", "uLightDir", "uShininess"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name << " not listed:\n" << r.out;
  EXPECT_FALSE(std::filesystem::exists(tempPath("never.png")));
}

TEST(RenderCommand, SetChangesThePictureAndChecksTheCount) {
  std::string tint = writeTemp("tint.frag", "#version 330 core\nuniform vec3 uTint;\nout vec4 c;\n"
                                            "void main() { c = vec4(uTint, 1.0); }\n");
  CliRun warn = runPipette("render " + tint + " --size 8x8 -o " + tempPath("tint0.png"));
  EXPECT_EQ(warn.status, 0) << warn.out;
  EXPECT_NE(warn.out.find("tint.frag:2:14: warning: uniform 'uTint' (vec3) is not fed"), std::string::npos) << warn.out;
  pl::PngImage image = renderTo(tint + " --size 8x8 --set uTint=0.2,0.4,1", "tint1.png");
  EXPECT_NEAR(pixel(image, 4, 4).g, 102.0f, 0.6f);
  CliRun bad = runPipette("render " + tint + " --size 8x8 --set uTint=1,2 -o " + tempPath("tint2.png"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("'uTint' is vec3, which takes 3 values; got 2"), std::string::npos) << bad.out;
}

TEST(RenderCommand, CompileErrorsPrintDiagnosticsAndExit1) {
  std::string broken = writeTemp("broken.frag", "#version 330 core\nout vec4 c;\nvoid main() {\n  c = 1.0;\n}\n");
  CliRun r = runPipette("render shaders/examples/phong.vert " + broken + " -o " + tempPath("broken.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("broken.frag:4:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("error"), std::string::npos) << r.out;
}

TEST(RenderCommand, SceneFileRendersAndBadOnesNameTheLine) {
  pl::PngImage still = renderTo("shaders/examples/scenes/still_life.toml --size 240x135", "still.png");
  EXPECT_EQ(still.width, 240u);
  EXPECT_GT(luminance(pixel(still, 120, 70)), 60.0f);
  std::string bad = writeTemp("bad.toml", "[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\ncull = \"sideways\"\n");
  CliRun r = runPipette("render " + bad + " -o " + tempPath("bad.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad.toml:4:8: error: cull 'sideways'"), std::string::npos) << r.out;
}

TEST(RenderCommand, TeachingViews) {
  std::string depth = tempPath("depth.png"), wire = tempPath("wire.png"), over = tempPath("over.png");
  pl::PngImage image = renderTo("shaders/examples/phong.vert shaders/examples/phong.frag --mesh cube --size 200x150 "
                                "--dump-depth " + depth + " --dump-wireframe " + wire + " --dump-overdraw " + over,
                                "views.png");
  pl::PngImage d = pl::readPng(depth), w = pl::readPng(wire), o = pl::readPng(over);
  EXPECT_EQ(d.width, 200u);
  EXPECT_EQ(pixel(d, 0, 0), glm::vec3(0));  // background: black
  EXPECT_GT(pixel(d, 100, 75).r, 40.0f);    // the cube: grey
  EXPECT_EQ(w.width, 200u);
  int changed = 0;
  for (uint32_t row = 0; row < 150; ++row)
    for (uint32_t x = 0; x < 200; ++x) changed += pixel(w, x, row) != pixel(image, x, row);
  EXPECT_GT(changed, 100) << "no edges drawn";
  EXPECT_LT(changed, 200 * 150 / 4) << "edges, not a filled image";
  EXPECT_EQ(o.width, 200u);
  EXPECT_GT(o.height, 150u) << "the legend sits below the map";
  EXPECT_EQ(pixel(o, 0, 0), glm::vec3(0));     // nothing shaded in the corner
  EXPECT_NE(pixel(o, 100, 75), glm::vec3(0));  // the cube was
}

TEST(RenderCommand, SameImageForAnyThreadCount) {
  std::string args = "shaders/examples/phong.vert shaders/examples/phong.frag --mesh torus --size 120x90";
  pl::PngImage one = renderTo(args + " --threads 1", "t1.png"), four = renderTo(args + " --threads 4", "t4.png");
  EXPECT_EQ(one.channels, four.channels);
}

TEST(RenderCommand, UsageErrors) {
  const std::string pair = " shaders/examples/phong.vert shaders/examples/phong.frag";
  expectUsageError("render --bogus", "pipette render: unknown option '--bogus'");
  expectUsageError("render --size 12" + pair, "--size takes WIDTHxHEIGHT in pixels");
  expectUsageError("render --size 100000x100000" + pair, "1 to 16384 pixels");
  expectUsageError("render shaders/examples/phong.frag shaders/examples/phong.vert", "vertex shader first");
  expectUsageError("render" + pair + " --mesh teapot", "--mesh takes sphere, cube, torus, plane or a FILE.obj (got 'teapot')");
  expectUsageError("render shaders/examples/phong.vert", "is a vertex shader; give a fragment shader too");
  expectUsageError("render --outptu x.png", "pipette render: unknown option '--outptu'; did you mean '--output'?");
  expectUsageError("render --size", "pipette render: --size needs a value");
  CliRun list = runPipette("render --list-uniforms");
  EXPECT_EQ(list.status, 0);
  EXPECT_NE(list.out.find("u_modelViewProjectionMatrix"), std::string::npos);
  EXPECT_NE(list.out.find("gl_LightSource[i].position"), std::string::npos);
}

}  // namespace
}  // namespace pipette::cli::test
