// `pipette render` with textures, as a student runs it: --texture by name with filter, wrap,
// border and sRGB options, glslViewer's positional images (u_tex0) and Shadertoy's iChannel0,
// scene-file [textures], the texture and normal-mapping examples, and the messages for an
// unbound sampler, an unknown sampler name, a bad option and a missing file.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

namespace pl = pipette::pipeline;

pl::PngImage renderTo(const std::string& args, const std::string& name, std::string* output = nullptr) {
  std::string out = tempPath(name);
  std::filesystem::remove(out);
  CliRun r = runPipette("render " + args + " -o " + out);
  EXPECT_EQ(r.status, 0) << r.out;
  if (output) *output = r.out;
  return r.status == 0 ? pl::readPng(out) : pl::PngImage{};
}

// A fragment-only shader that shows uTex at vUv * scale + offset.
std::string showTexture(const std::string& name, const std::string& sampler = "uTex", const std::string& uv = "vUv") {
  return writeTemp(name, "#version 330 core\nin vec2 vUv;\nuniform sampler2D " + sampler +
                             ";\nout vec4 color;\nvoid main() { color = texture(" + sampler + ", " + uv + "); }\n");
}

// 2x2 RGBA8 PNG: red bottom-left, green bottom-right, blue top-left, white top-right.
std::string writeRgbwPng(const std::string& name) {
  std::vector<uint8_t> bottomUp = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  std::string path = tempPath(name);
  pl::writePngRgba8(path, 2, 2, bottomUp);
  return path;
}

void expectRgbw(const pl::PngImage& image) {
  ASSERT_EQ(image.width, 2u);
  EXPECT_EQ(pixel(image, 0, 1), glm::vec3(255, 0, 0));      // bottom-left
  EXPECT_EQ(pixel(image, 1, 1), glm::vec3(0, 255, 0));
  EXPECT_EQ(pixel(image, 0, 0), glm::vec3(0, 0, 255));      // top-left
  EXPECT_EQ(pixel(image, 1, 0), glm::vec3(255, 255, 255));
}

TEST(RenderTexture, CheckerboardByNameWithNearestFiltering) {
  // 64x64 texels in 8x8 tiles over 16 pixels: each tile is 2 pixels, black at the bottom-left.
  pl::PngImage image = renderTo(showTexture("checker.frag") + " --texture uTex=checkerboard,nearest --size 16x16", "checker.png");
  ASSERT_EQ(image.width, 16u);
  EXPECT_EQ(pixel(image, 0, 15), glm::vec3(0, 0, 0));
  EXPECT_EQ(pixel(image, 1, 15), glm::vec3(0, 0, 0));
  EXPECT_EQ(pixel(image, 2, 15), glm::vec3(255, 255, 255));
  EXPECT_EQ(pixel(image, 2, 13), glm::vec3(0, 0, 0));
}

TEST(RenderTexture, PngFileReadsBackUpright) {
  std::string png = writeRgbwPng("rgbw_by_name.png");
  expectRgbw(renderTo(showTexture("upright.frag") + " --texture uTex=" + png + ",nearest --size 2x2", "upright.png"));
}

TEST(RenderTexture, PositionalImagesBindUTex0AndIChannel0) {
  std::string png = writeRgbwPng("rgbw_positional.png");
  std::string glslViewer = writeTemp("viewer.frag",
                                     "uniform sampler2D u_tex0;\nuniform vec2 u_resolution;\n"
                                     "void main() { gl_FragColor = texture2D(u_tex0, gl_FragCoord.xy / u_resolution); }\n");
  expectRgbw(renderTo(glslViewer + " " + png + " --filter nearest --size 2x2", "viewer.png"));
  std::string toy = writeTemp("channel.frag",
                              "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                              "  fragColor = texture(iChannel0, fragCoord / iResolution.xy);\n}\n");
  std::string out;
  expectRgbw(renderTo(toy + " " + png + " --filter nearest --size 2x2", "channel.png", &out));
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
}

TEST(RenderTexture, LinearFilteringBlendsNeighbours) {
  // Nearest samples at 1/4 and 3/4; in between (1/2) linear gives the mean of all four.
  std::string png = writeRgbwPng("rgbw_linear.png");
  pl::PngImage image = renderTo(showTexture("linear.frag", "uTex", "vec2(0.5)") + " --texture uTex=" + png +
                                    ",linear --size 2x2", "linear.png");
  EXPECT_EQ(pixel(image, 0, 0), glm::vec3(128, 128, 128));  // (255 + 0 + 0 + 255) / 4 per channel, rounded
}

TEST(RenderTexture, ClampToBorderUsesTheBorderColour) {
  // vUv * 2 - 0.5 runs from -0.5 to 1.5: the outer quarter on each side is outside.
  pl::PngImage image = renderTo(showTexture("border.frag", "uTex", "vUv * 2.0 - 0.5") +
                                    " --texture uTex=checkerboard,nearest,clamp_to_border,border=0:0:1:1 --size 8x8",
                                "border.png");
  EXPECT_EQ(pixel(image, 0, 4), glm::vec3(0, 0, 255));
  EXPECT_EQ(pixel(image, 7, 4), glm::vec3(0, 0, 255));
  EXPECT_NE(pixel(image, 3, 4), glm::vec3(0, 0, 255));
  pl::PngImage repeat = renderTo(showTexture("repeat.frag", "uTex", "vUv * 2.0 - 0.5") +
                                     " --texture uTex=checkerboard,nearest --size 8x8", "repeat.png");
  EXPECT_NE(pixel(repeat, 0, 4), glm::vec3(0, 0, 255));
}

TEST(RenderTexture, SrgbDecodesTheImage) {
  std::vector<uint8_t> grey(4, 128);
  grey[3] = 255;
  std::string png = tempPath("grey.png");
  pl::writePngRgba8(png, 1, 1, grey);
  pl::PngImage plain = renderTo(showTexture("grey.frag") + " --texture uTex=" + png + " --size 1x1", "plain.png");
  pl::PngImage srgb = renderTo(showTexture("grey.frag") + " --texture uTex=" + png + ",srgb --size 1x1", "srgb.png");
  EXPECT_EQ(pixel(plain, 0, 0).r, 128.0f);
  EXPECT_EQ(pixel(srgb, 0, 0).r, 55.0f);  // ((128/255 + 0.055) / 1.055)^2.4 = 0.2159 -> 55
}

TEST(RenderTexture, UnboundSamplerWarnsAndReadsOpaqueBlack) {
  std::string out;
  pl::PngImage image = renderTo(showTexture("unbound.frag") + " --size 2x2", "unbound.png", &out);
  EXPECT_NE(out.find("warning: sampler 'uTex' (sampler2D) has no texture"), std::string::npos) << out;
  EXPECT_NE(out.find("unbound.frag:3:"), std::string::npos) << out;
  EXPECT_EQ(pixel(image, 0, 0), glm::vec3(0, 0, 0));
  EXPECT_EQ(image.normalized(0, 0, 3), 1.0f);
}

TEST(RenderTexture, MistakesAreReported) {
  std::string frag = showTexture("mistakes.frag");
  CliRun unknown = runPipette("render " + frag + " --texture uTx=checkerboard -o " + tempPath("m1.png"));
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.out.find("no sampler named 'uTx' in the shaders; did you mean 'uTex'?"), std::string::npos) << unknown.out;
  CliRun option = runPipette("render " + frag + " --texture uTex=checkerboard,blurry -o " + tempPath("m2.png"));
  EXPECT_EQ(option.status, 2);
  EXPECT_NE(option.out.find("'blurry' is not a filter"), std::string::npos) << option.out;
  CliRun missing = runPipette("render " + frag + " --texture uTex=no/such/file.png -o " + tempPath("m3.png"));
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("no/such/file.png"), std::string::npos) << missing.out;
  CliRun noImage = runPipette("render " + frag + " --texture uTex -o " + tempPath("m4.png"));
  EXPECT_EQ(noImage.status, 2);
  EXPECT_NE(noImage.out.find("NAME=IMAGE"), std::string::npos) << noImage.out;
}

TEST(RenderTexture, ExamplesRenderWithoutWarnings) {
  std::string out;
  pl::PngImage textured = renderTo("shaders/examples/textured.vert shaders/examples/textured.frag "
                                   "shaders/examples/models/barrel.obj --texture uDiffuseMap=shaders/examples/textures/bricks.png,srgb "
                                   "--size 200x150", "textured.png", &out);
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  ASSERT_EQ(textured.width, 200u);
  glm::vec3 centre = pixel(textured, 100, 75);
  EXPECT_GT(centre.r, centre.b + 10) << "brick or mortar, lit, at the barrel's centre";
  pl::PngImage mapped = renderTo("shaders/examples/normal_map.vert shaders/examples/normal_map.frag "
                                 "shaders/examples/models/barrel.obj --texture uDiffuseMap=shaders/examples/textures/bricks.png,srgb "
                                 "--texture uNormalMap=shaders/examples/textures/bricks_normal.png --size 200x150", "normal_map.png", &out);
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  // The normal map changes the lighting somewhere on the barrel.
  int different = 0;
  for (uint32_t row = 0; row < 150; ++row)
    for (uint32_t x = 0; x < 200; ++x) different += glm::distance(pixel(textured, x, row), pixel(mapped, x, row)) > 8.0f;
  EXPECT_GT(different, 500);
  pl::PngImage scene = renderTo("shaders/examples/scenes/textured.toml --size 400x200", "textured_scene.png", &out);
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  // The mirror sphere reflects the camera's side of the world (+Z, tinted blue) at its centre
  // and the sky (+Y, green) near its top.
  pl::PngImage mirror = renderTo("shaders/examples/environment_map.vert shaders/examples/environment_map.frag "
                                 "--texture uEnvironment=checkerboard,nearest --size 200x150", "mirror.png", &out);
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  bool blue = false, green = false;
  for (uint32_t x = 90; x < 110; ++x) {
    glm::vec3 c = pixel(mirror, x, 75), top = pixel(mirror, x, 35);
    blue = blue || (c.b > 200 && c.r < 100);
    green = green || (top.g > 200 && top.b < 100);
  }
  EXPECT_TRUE(blue);
  EXPECT_TRUE(green);
}

TEST(RenderTexture, SceneFileTexturesAndTheirMistakes) {
  std::string frag = showTexture("scene_tex.frag");
  std::string png = writeRgbwPng("scene_rgbw.png");
  std::string scene = writeTemp("tex_scene.toml", "[output]\nsize = [2, 2]\n[textures]\nuTex = { file = \"" + png +
                                                      "\", filter = \"nearest\" }\n[[objects]]\nmesh = \"fullscreen\"\n"
                                                      "fragment = \"" + frag + "\"\n");
  expectRgbw(renderTo(scene, "tex_scene.png"));
  std::string bad = writeTemp("bad_tex_scene.toml", "[textures]\nuTex = { file = \"x.png\", filter = \"fuzzy\" }\n"
                                                    "[[objects]]\nmesh = \"fullscreen\"\nfragment = \"" + frag + "\"\n");
  CliRun r = runPipette("render " + bad + " -o " + tempPath("bad_tex.png"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("bad_tex_scene.toml:2:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("filter 'fuzzy'"), std::string::npos) << r.out;
}

TEST(RenderTexture, SamplerArrayElementsAndVertexTextureFetch) {
  std::string frag = writeTemp("array.frag", "#version 330 core\nin vec2 vUv;\nuniform sampler2D uTex[2];\nout vec4 color;\n"
                                             "void main() { color = vUv.x < 0.5 ? texture(uTex[0], vUv) : texture(uTex[1], vUv); }\n");
  pl::PngImage image = renderTo(frag + " \"--texture=uTex[0]=rgbw\" \"--texture=uTex[1]=checkerboard\" --filter nearest --size 16x16",
                                "array.png");
  EXPECT_EQ(pixel(image, 0, 15), glm::vec3(255, 0, 0));  // rgbw's red bottom-left quadrant
  EXPECT_EQ(pixel(image, 8, 15), glm::vec3(0, 0, 0));    // the checkerboard's black tile
  // The vertex shader lifts a quad by the red channel of the texel it reads (textureLod).
  std::string vert = writeTemp("lift.vert", "#version 330 core\nlayout(location = 0) in vec3 aPosition;\n"
                                            "uniform sampler2D uHeight;\nout vec2 vUv;\nvoid main() {\n  vUv = vec2(0.5);\n"
                                            "  float h = textureLod(uHeight, vec2(0.25, 0.25), 0.0).r;\n"
                                            "  gl_Position = vec4(aPosition.xz * 0.2, 0.0, 1.0) + vec4(0.0, 0.5 * h, 0.0, 0.0);\n}\n");
  std::string white = writeTemp("white.frag", "#version 330 core\nin vec2 vUv;\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n");
  pl::PngImage lifted = renderTo(vert + " " + white + " --mesh plane --texture uHeight=rgbw,nearest --size 32x32", "lifted.png");
  EXPECT_EQ(pixel(lifted, 16, 16).r < 128.0f, true) << "the quad left the centre";
  EXPECT_EQ(pixel(lifted, 16, 8), glm::vec3(255, 255, 255)) << "it rose by a quarter of the image";
}

// A sampler inside a struct is bound by its GLSL path, and the struct's data members are set
// beside it with --set.
TEST(RenderTexture, SamplersInsideStructsAreBoundByTheirPath) {
  std::string frag = writeTemp("layers.frag", "#version 330 core\nin vec2 vUv;\nstruct Layer { vec4 tint; sampler2D tex; };\n"
                                              "uniform Layer layers[2];\nout vec4 color;\n"
                                              "vec4 shade(Layer l) { return texture(l.tex, vUv) * l.tint; }\n"
                                              "void main() { color = vUv.x < 0.5 ? shade(layers[0]) : shade(layers[1]); }\n");
  std::string out;
  pl::PngImage image = renderTo(frag + " \"--texture=layers[0].tex=rgbw\" \"--texture=layers[1].tex=checkerboard\""
                                       " --set layers[0].tint=1,1,0.5,1 --set layers[1].tint=1,1,1,1 --filter nearest --size 16x16",
                                "layers.png", &out);
  EXPECT_EQ(pixel(image, 0, 0), glm::vec3(0, 0, 128));  // rgbw's blue top-left quadrant, halved
  EXPECT_EQ(pixel(image, 8, 15), glm::vec3(0, 0, 0));   // the checkerboard's black tile
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
}

TEST(RenderTexture, TextureSizesFeedTheResolutionUniforms) {
  std::string png = writeRgbwPng("rgbw_size.png");  // 2x2
  std::string toy = writeTemp("size_toy.frag",
                              "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                              "  fragColor = vec4(iChannelResolution[0].xy / 8.0, iChannelResolution[1].x, 1.0);\n"
                              "  fragColor.b += texture(iChannel0, vec2(0.0)).g;  // red: adds 0\n}\n");
  std::string out;
  pl::PngImage image = renderTo(toy + " " + png + " --filter nearest --size 1x1", "size_toy.png", &out);
  EXPECT_EQ(pixel(image, 0, 0), glm::vec3(64, 64, 0));  // 2 / 8 = 0.25; channel 1 has no image
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  std::string viewer = writeTemp("size_viewer.frag", "uniform sampler2D u_tex0;\nuniform vec2 u_tex0Resolution;\n"
                                                     "void main() { gl_FragColor = vec4(u_tex0Resolution / 8.0, texture2D(u_tex0, vec2(0.0)).b, 1.0); }\n");
  image = renderTo(viewer + " " + png + " --size 1x1", "size_viewer.png", &out);
  EXPECT_EQ(pixel(image, 0, 0).r, 64.0f);
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
}

}  // namespace
}  // namespace pipette::cli::test
