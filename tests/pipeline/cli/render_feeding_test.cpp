// What `pipette render` feeds from what tutorials declare (issue #12 item 3), and the warnings
// before a silently wrong picture (item 4), run as a student runs the tool. Each feeding test
// compares the picture with the one a shader computing the same value itself makes, so a value
// fed wrongly (the tangent for the bitangent, a light left at 0) changes the pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

namespace pl = pipette::pipeline;

struct Rendered {
  CliRun run;
  pl::PngImage image;
};

Rendered render(const std::string& args, const std::string& name) {
  std::string out = tempPath(name);
  std::filesystem::remove(out);
  Rendered r{runPipette("render " + args + " --size 160x120 -o " + out), {}};
  EXPECT_EQ(r.run.status, 0) << r.run.out;
  if (r.run.status == 0) r.image = pl::readPng(out);
  return r;
}

// Pixels that differ by more than one step in any channel.
int differingPixels(const pl::PngImage& a, const pl::PngImage& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  int n = 0;
  for (uint32_t y = 0; y < std::min(a.height, b.height); ++y)
    for (uint32_t x = 0; x < std::min(a.width, b.width); ++x)
      n += glm::length(pixel(a, x, y) - pixel(b, x, y)) > 1.8f;
  return n;
}

// Pixels the object covers: those that differ from the background (the top-left corner, which
// the default camera leaves empty).
int litPixels(const pl::PngImage& image) {
  const glm::vec3 background = pixel(image, 0, 0);
  int n = 0;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) n += glm::length(pixel(image, x, y) - background) > 6.0f;
  return n;
}

const std::string kColourFromVarying =
    "#version 330 core\nin vec3 vValue;\nout vec4 FragColor;\nvoid main() { FragColor = vec4(vValue * 0.5 + 0.5, 1.0); }\n";

TEST(RenderFeeding, BitangentAttributesGetCrossOfNormalAndTangentTimesHandedness) {
  // LearnOpenGL's declarations; the reference computes B from aTangent itself.
  std::string frag = writeTemp("value.frag", kColourFromVarying);
  auto vertex = [](const std::string& name, const std::string& decl, const std::string& value) {
    return writeTemp(name, "#version 330 core\nlayout(location = 0) in vec3 aPos;\nlayout(location = 1) in vec3 aNormal;\n" +
                               decl + "out vec3 vValue;\nuniform mat4 model, view, projection;\nvoid main() {\n  vValue = " +
                               value + ";\n  gl_Position = projection * view * model * vec4(aPos, 1.0);\n}\n");
  };
  std::string reference = vertex("bt_ref.vert", "layout(location = 4) in vec4 aTangent;\n",
                                 "aTangent.w * cross(aNormal, aTangent.xyz)");
  Rendered expected = render(reference + " " + frag + " --mesh torus", "bt_ref.png");
  for (std::string name : {"aBitangent", "a_bitangent", "bitangent", "aBinormal", "inBitangent"}) {
    std::string vs = vertex("bt_" + name + ".vert", "in vec3 " + name + ";\n", name);
    Rendered got = render(vs + " " + frag + " --mesh torus", "bt_" + name + ".png");
    EXPECT_EQ(got.run.out.find("is not fed"), std::string::npos) << name << ":\n" << got.run.out;
    EXPECT_EQ(differingPixels(got.image, expected.image), 0) << name;
  }
  // And it is not the tangent: the tangent picture differs.
  std::string tangent = vertex("bt_tangent.vert", "in vec3 aTangent;\n", "aTangent");
  EXPECT_GT(differingPixels(render(tangent + " " + frag + " --mesh torus", "bt_t.png").image, expected.image), 1000);
}

// LearnOpenGL's materials chapter: `uniform Light light;` and `uniform Material material;`.
constexpr const char* kLitVertex =
    "#version 330 core\nlayout(location = 0) in vec3 aPos;\nlayout(location = 1) in vec3 aNormal;\n"
    "out vec3 FragPos;\nout vec3 Normal;\nuniform mat4 model;\nuniform mat4 view;\nuniform mat4 projection;\n"
    "void main() {\n  FragPos = vec3(model * vec4(aPos, 1.0));\n  Normal = mat3(transpose(inverse(model))) * aNormal;\n"
    "  gl_Position = projection * view * vec4(FragPos, 1.0);\n}\n";

// Phong lighting with the light's and the material's values under the macro names the
// declarations define (LPOS, LAMB, LDIFF, LSPEC, MDIFF, MSPEC, MSHINE).
std::string litFragment(const std::string& declarations) {
  return "#version 330 core\n" + declarations +
         "in vec3 FragPos;\nin vec3 Normal;\nout vec4 FragColor;\nuniform vec3 viewPos;\n"
         "void main() {\n  vec3 n = normalize(Normal);\n"
         "  vec3 l = normalize(LPOS - FragPos);\n"
         "  vec3 r = reflect(-l, n);\n  float spec = pow(max(dot(normalize(viewPos - FragPos), r), 0.0), MSHINE);\n"
         "  FragColor = vec4(LAMB * MDIFF + LDIFF * max(dot(n, l), 0.0) * MDIFF + LSPEC * spec * MSPEC, 1.0);\n}\n";
}

TEST(RenderFeeding, SingleLightAndMaterialStructsAreFed) {
  std::string vs = writeTemp("lit.vert", kLitVertex);
  std::string structs = writeTemp(
      "light_struct.frag",
      litFragment("struct Light { vec3 position; vec3 ambient; vec3 diffuse; vec3 specular; };\n"
                  "struct Material { vec3 diffuse; vec3 specular; float shininess; };\n"
                  "uniform Light light;\nuniform Material material;\n"
                  "#define LPOS light.position\n#define LAMB light.ambient\n#define LDIFF light.diffuse\n"
                  "#define LSPEC light.specular\n#define MDIFF material.diffuse\n#define MSPEC material.specular\n"
                  "#define MSHINE material.shininess\n"));
  std::string loose = writeTemp(
      "light_loose.frag",
      litFragment("uniform vec3 lightPos, lightColor, ambient, objectColor;\nuniform float shininess;\n"
                  "#define LPOS lightPos\n#define LAMB ambient\n#define LDIFF lightColor\n#define LSPEC lightColor\n"
                  "#define MDIFF objectColor\n#define MSPEC vec3(1.0)\n#define MSHINE shininess\n"));
  Rendered s = render(vs + " " + structs, "light_struct.png");
  Rendered l = render(vs + " " + loose, "light_loose.png");
  EXPECT_EQ(s.run.out.find("warning"), std::string::npos) << s.run.out;
  EXPECT_GT(litPixels(s.image), 3000);
  EXPECT_EQ(differingPixels(s.image, l.image), 0);
  // uLight as the name, with an array index too.
  std::string indexed = writeTemp(
      "light_array.frag",
      "#version 330 core\nstruct Light { vec3 position; vec3 color; };\nuniform Light uLight;\nuniform Light uLights[2];\n"
      "in vec3 FragPos;\nin vec3 Normal;\nout vec4 FragColor;\nvoid main() {\n"
      "  vec3 l = normalize(uLight.position - FragPos);\n"
      "  float d = max(dot(normalize(Normal), l), 0.0);\n"
      "  FragColor = vec4(uLight.color * d + 0.0 * uLights[0].color, 1.0);\n}\n");
  Rendered a = render(vs + " " + indexed, "light_array.png");
  EXPECT_EQ(a.run.out.find("warning"), std::string::npos) << a.run.out;
  EXPECT_GT(litPixels(a.image), 3000);
}

TEST(RenderFeeding, WebGlTutorialMatrixNamesAreFed) {
  // Learning WebGL's names, and twgl's / WebGL Fundamentals'; both draw the sphere's normals.
  std::string frag = writeTemp("webgl.frag",
                               "precision mediump float;\nvarying vec3 vNormal;\n"
                               "void main() { gl_FragColor = vec4(normalize(vNormal) * 0.5 + 0.5, 1.0); }\n");
  std::string lesson = writeTemp("lesson.vert",
                                 "attribute vec3 aVertexPosition;\nattribute vec3 aVertexNormal;\nuniform mat4 uMVMatrix;\n"
                                 "uniform mat4 uPMatrix;\nuniform mat3 uNMatrix;\nvarying vec3 vNormal;\nvoid main() {\n"
                                 "  gl_Position = uPMatrix * uMVMatrix * vec4(aVertexPosition, 1.0);\n"
                                 "  vNormal = uNMatrix * aVertexNormal;\n}\n");
  std::string modern = writeTemp("modern.vert",
                                 "attribute vec3 aPosition;\nattribute vec3 aNormal;\nuniform mat4 uModelViewProjection;\n"
                                 "uniform mat3 uNormalMatrix;\nvarying vec3 vNormal;\nvoid main() {\n"
                                 "  gl_Position = uModelViewProjection * vec4(aPosition, 1.0);\n"
                                 "  vNormal = uNormalMatrix * aNormal;\n}\n");
  std::string twgl = writeTemp("twgl.vert",
                               "uniform mat4 u_worldViewProjection;\nuniform mat4 u_worldInverseTranspose;\n"
                               "uniform mat4 u_world;\nattribute vec4 a_position;\nattribute vec3 a_normal;\n"
                               "varying vec3 vNormal;\nvoid main() {\n"
                               "  vNormal = (u_worldInverseTranspose * vec4(a_normal, 0)).xyz + 0.0 * u_world[0].xyz;\n"
                               "  gl_Position = u_worldViewProjection * a_position;\n}\n");
  Rendered a = render(lesson + " " + frag, "lesson.png");
  Rendered b = render(modern + " " + frag, "modern.png");
  Rendered c = render(twgl + " " + frag, "twgl.png");
  for (const Rendered* r : {&a, &b, &c}) EXPECT_EQ(r->run.out.find("warning"), std::string::npos) << r->run.out;
  EXPECT_GT(litPixels(a.image), 3000);
  EXPECT_EQ(differingPixels(a.image, b.image), 0);
  EXPECT_GT(litPixels(c.image), 3000);  // world-space normals: another picture, but the sphere
}

constexpr const char* kCustomVertex =
    "#version 330 core\nlayout(location = 0) in vec3 aPos;\nlayout(location = 1) in vec3 aNormal;\n"
    "uniform mat4 uMyMVP;\nuniform Matrices {\n    mat4 worldToClip;\n    float strength;\n};\n"
    "out vec3 vValue;\nvoid main() {\n  vValue = aNormal * strength;\n  gl_Position = uMyMVP * vec4(aPos, 1.0);\n}\n";

TEST(RenderFeeding, BindGivesABuiltinValueToAnyName) {
  std::string vs = writeTemp("custom.vert", kCustomVertex);
  std::string frag = writeTemp("custom.frag", kColourFromVarying);
  Rendered unbound = render(vs + " " + frag + " --set strength=1", "custom_unbound.png");
  EXPECT_EQ(litPixels(unbound.image), 0);  // uMyMVP is all zeros: nothing is drawn
  Rendered bound = render(vs + " " + frag + " --set strength=1 --bind uMyMVP=uModelViewProjection", "custom_bound.png");
  EXPECT_GT(litPixels(bound.image), 3000);
  EXPECT_EQ(bound.run.out.find("uMyMVP"), std::string::npos) << bound.run.out;  // fed: no warning
  // Mistakes: an unknown built-in (with the closest), an undeclared name, a type that does not fit.
  expectUsageError("render " + vs + " " + frag + " --bind uMyMVP=uModelViewProjektion",
                   "did you mean 'uModelViewProjection'?");
  CliRun undeclared = runPipette("render " + vs + " " + frag + " --bind uMVP2=uModelViewProjection -o " +
                                 tempPath("x.png"));
  EXPECT_EQ(undeclared.status, 1);
  EXPECT_NE(undeclared.out.find("no uniform named 'uMVP2'"), std::string::npos) << undeclared.out;
  CliRun wrongType = runPipette("render " + vs + " " + frag + " --bind uMyMVP=uTime -o " + tempPath("x.png"));
  EXPECT_EQ(wrongType.status, 1);
  EXPECT_NE(wrongType.out.find("--bind uMyMVP=uTime: 'uMyMVP' is declared mat4"), std::string::npos) << wrongType.out;
}

TEST(RenderFeeding, UnfedBlockMembersAreNamedWithTheirLineAndColumn) {
  std::string vs = writeTemp("block.vert", kCustomVertex);
  std::string frag = writeTemp("block.frag", kColourFromVarying);
  CliRun r = runPipette("render " + vs + " " + frag + " --bind uMyMVP=uModelViewProjection -o " + tempPath("b.png"));
  EXPECT_EQ(r.status, 0) << r.out;
  // worldToClip sits on line 6, column 10; strength on line 7, column 11.
  EXPECT_NE(r.out.find(vs + ":6:10: warning: uniform 'worldToClip' (mat4) is not fed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(vs + ":7:11: warning: uniform 'strength' (float) is not fed"), std::string::npos) << r.out;
}

TEST(RenderWarnings, EveryTriangleOutsideTheViewVolumeIsSaidWithTheGlPositionLine) {
  std::string vs = writeTemp("lost.vert",
                             "#version 330 core\nlayout(location = 0) in vec3 aPos;\nuniform mat4 uTransform;\n"
                             "void main() {\n    gl_Position = uTransform * vec4(aPos, 1.0);\n}\n");
  std::string frag = writeTemp("red.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1, 0, 0, 1); }\n");
  Rendered r = render(vs + " " + frag, "lost.png");
  EXPECT_NE(r.run.out.find(vs + ":5:5: warning: every one of the "), std::string::npos) << r.run.out;
  EXPECT_NE(r.run.out.find(" primitives is outside the view volume (clipped away), so the draw drew nothing"),
            std::string::npos)
      << r.run.out;
  // Every vertex at one point: nothing covers a pixel, said the other way.
  std::string point = writeTemp("point.vert", "#version 330 core\nlayout(location = 0) in vec3 aPos;\n"
                                              "void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n");
  Rendered p = render(point + " " + frag, "point.png");
  EXPECT_NE(p.run.out.find(point + ":3:15: warning: none of the "), std::string::npos) << p.run.out;
  EXPECT_NE(p.run.out.find(" primitives covers a pixel (0 outside the view volume"),
            std::string::npos)
      << p.run.out;
}

TEST(RenderWarnings, NanFragmentsAreCountedWithTheFirstPixelToDebug) {
  // sqrt of a negative inside a circle of radius 0.1 (in units of the image) around (0.7, 0.6).
  std::string frag = writeTemp("nan.frag",
                               "#version 330 core\nuniform vec2 uResolution;\nout vec4 c;\nvoid main() {\n"
                               "  vec2 uv = gl_FragCoord.xy / uResolution;\n"
                               "  float d = length(uv - vec2(0.7, 0.6)) - 0.1;\n  c = vec4(sqrt(d), 0.5, 0.0, 1.0);\n}\n");
  std::string out = tempPath("nan.png");
  CliRun r = runPipette("render " + frag + " --size 200x100 -o " + out);
  EXPECT_EQ(r.status, 0) << r.out;
  // Pixel centres (x + 0.5) / 200, (y + 0.5) / 100 within 0.1 of (0.7, 0.6): count them here.
  int inside = 0, firstX = -1, firstRow = -1;
  for (int row = 0; row < 100; ++row)
    for (int x = 0; x < 200; ++x) {
      float u = (x + 0.5f) / 200.0f - 0.7f, v = (99 - row + 0.5f) / 100.0f - 0.6f;
      if (std::sqrt(u * u + v * v) - 0.1f >= 0.0f) continue;
      if (inside++ == 0) firstX = x, firstRow = row;
    }
  ASSERT_GT(inside, 0);
  std::string pixelText = std::to_string(firstX) + "," + std::to_string(firstRow);
  EXPECT_NE(r.out.find(frag + ": warning: " + std::to_string(inside) + " fragments wrote a NaN or an infinite colour"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("`pipette debug " + frag + " --size 200x100 --pixel " + pixelText + "`"), std::string::npos)
      << r.out;
  // The PNG pixel it names is the black one the NaN made (red channel 0; green 0.5 stays).
  pl::PngImage image = pl::readPng(out);
  glm::vec3 named = pixel(image, uint32_t(firstX), uint32_t(firstRow));
  EXPECT_LT(named.r, 1.0f);
  EXPECT_NEAR(named.g, 128.0f, 1.0f);
}

// No picture warning for correct shaders: every example pair on every mesh, the fragment-only
// examples and the scenes (a sampler without a texture may still be said; that is true).
TEST(RenderWarnings, NoneForTheExamples) {
  namespace fs = std::filesystem;
  std::vector<std::string> runs;
  const fs::path examples = fs::path(PIPETTE_SOURCE_DIR) / "shaders/examples";
  for (const char* dir : {"", "es", "legacy"})
    for (const fs::directory_entry& e : fs::directory_iterator(examples / dir)) {
      fs::path vert = e.path();
      if (vert.extension() != ".vert" || !fs::exists(fs::path(vert).replace_extension(".frag"))) continue;
      for (const char* mesh : {"sphere", "cube", "torus", "plane"})
        runs.push_back(vert.string() + " " + fs::path(vert).replace_extension(".frag").string() + " --mesh " + mesh);
    }
  for (const char* other : {"scenes/sky.frag", "scenes/glass.frag", "scenes/still_life.toml", "scenes/textured.toml"})
    runs.push_back((examples / other).string());
  EXPECT_GT(runs.size(), 30u);
  for (const std::string& args : runs) {
    CliRun r = runPipette("render " + args + " --size 200x150 -o " + tempPath("example.png"));
    EXPECT_EQ(r.status, 0) << args << ":\n" << r.out;
    for (const char* warning : {"NaN", "view volume", "covers a pixel", "divides two integers", "gl_Position", "writes no colour"})
      EXPECT_EQ(r.out.find(warning), std::string::npos) << args << ":\n" << r.out;
  }
}

}  // namespace
}  // namespace pipette::cli::test
