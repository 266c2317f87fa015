// The debug zoo: one capture per interpreter feature. Each asserts that the capture's outputs
// and `written` are the pixel a plain render wrote (exactness by construction), and checks one
// variable's value against the same arithmetic done here on the host.
#include <cmath>

#include "debugger_fixture.hpp"

namespace pipette::debugger::testing {
namespace {

constexpr const char* kHeader = "#version 330 core\nout vec4 fragColor;\n";

TEST(DebugZoo, ArithmeticOpcodeFamilies) {
  const std::string fs = std::string(kHeader) +
                         "void main() {\n"
                         "  float f = gl_FragCoord.x * 0.25 - 1.0;\n"
                         "  int i = int(gl_FragCoord.y) * 7 / 3 % 5;\n"
                         "  uint u = (uint(i) << 3u) | 5u;\n"
                         "  bool b = f > 0.0 && i != 2;\n"
                         "  vec3 v = vec3(f, float(i), float(u)) * mat3(2.0);\n"
                         "  float d = dot(v, vec3(1.0, 0.5, 0.25));\n"
                         "  float s = b ? sqrt(abs(d)) : -d;\n"
                         "  fragColor = vec4(fract(s), float(i) / 5.0, float(u & 15u) / 15.0, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  auto c = capturePixel(scene, 9, 4);  // window y = 11
  ASSERT_TRUE(c);
  expectMatchesRender(scene, *c, 9, 4);
  const float f = 9.5f * 0.25f - 1.0f;
  const int i = 11 * 7 / 3 % 5;
  const unsigned u = (unsigned(i) << 3u) | 5u;
  EXPECT_EQ(lastInt(*c, "i"), i);
  EXPECT_EQ(uint32_t(lastInt(*c, "u")), u);
  const float d = f * 2.0f * 1.0f + float(i) * 2.0f * 0.5f + float(u) * 2.0f * 0.25f;
  EXPECT_FLOAT_EQ(lastFloat(*c, "d"), d);
}

TEST(DebugZoo, NestedLoopsWithBreakAndContinue) {
  const std::string fs = std::string(kHeader) +
                         "void main() {\n"
                         "  int total = 0;\n"
                         "  for (int i = 0; i < 6; ++i) {\n"
                         "    if (i == 1) continue;\n"
                         "    for (int j = 0; j < 5; ++j) {\n"
                         "      if (j > i) break;\n"
                         "      total += i * 10 + j;\n"
                         "    }\n"
                         "    if (total > 200) break;\n"
                         "  }\n"
                         "  fragColor = vec4(float(total) / 255.0, 0.0, 0.0, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  auto c = capturePixel(scene, 3, 3);
  ASSERT_TRUE(c);
  expectMatchesRender(scene, *c, 3, 3);
  int total = 0;
  for (int i = 0; i < 6; ++i) {
    if (i == 1) continue;
    for (int j = 0; j < 5; ++j) {
      if (j > i) break;
      total += i * 10 + j;
    }
    if (total > 200) break;
  }
  EXPECT_EQ(lastInt(*c, "total"), total);
}

TEST(DebugZoo, SwitchWithFallThrough) {
  const std::string fs = std::string(kHeader) +
                         "void main() {\n"
                         "  int k = int(gl_FragCoord.x) % 4;\n"
                         "  int acc = 0;\n"
                         "  switch (k) {\n"
                         "    case 0: acc += 1;\n"
                         "    case 1: acc += 10;\n"
                         "      break;\n"
                         "    case 2: acc += 100;\n"
                         "    default: acc += 1000;\n"
                         "  }\n"
                         "  fragColor = vec4(float(acc) / 2000.0, float(k) / 4.0, 0.0, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  for (uint32_t x : {4u, 6u}) {  // k = 0 falls into case 1; k = 2 falls into default
    auto c = capturePixel(scene, x, 2);
    ASSERT_TRUE(c);
    expectMatchesRender(scene, *c, x, 2);
    EXPECT_EQ(lastInt(*c, "acc"), x == 4 ? 11 : 1100);
  }
}

TEST(DebugZoo, FunctionCallsWithOutAndInoutParameters) {
  const std::string fs = std::string(kHeader) +
                         "void split(float x, out float whole, out float part) {\n"
                         "  whole = floor(x);\n"
                         "  part = x - whole;\n"
                         "}\n"
                         "void twice(inout vec2 v) { v *= 2.0; }\n"
                         "float shade(float t) { return t * t; }\n"
                         "void main() {\n"
                         "  float w, p;\n"
                         "  split(gl_FragCoord.x / 3.0, w, p);\n"
                         "  vec2 q = vec2(w, p);\n"
                         "  twice(q);\n"
                         "  float s = shade(q.y);\n"
                         "  fragColor = vec4(q / 10.0, s, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  auto c = capturePixel(scene, 7, 0);
  ASSERT_TRUE(c);
  expectMatchesRender(scene, *c, 7, 0);
  const float x = 7.5f / 3.0f, w = std::floor(x), p = x - w;
  EXPECT_FLOAT_EQ(lastFloat(*c, "w"), w);
  EXPECT_FLOAT_EQ(lastFloat(*c, "q", 1), p * 2.0f);
  EXPECT_FLOAT_EQ(lastFloat(*c, "s"), (p * 2.0f) * (p * 2.0f));
  bool sawCall = false;
  for (const interp::debug::Step& s : c->lane().steps) sawCall |= s.depth == 1;
  EXPECT_TRUE(sawCall);
}

TEST(DebugZoo, DiscardIsReportedAsDiscarded) {
  const std::string fs = std::string(kHeader) +
                         "void main() {\n"
                         "  float x = gl_FragCoord.x;\n"
                         "  if (x < 5.0) discard;\n"
                         "  fragColor = vec4(x / 16.0, 0.0, 0.0, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  auto c = capturePixel(scene, 2, 2);
  ASSERT_TRUE(c);
  ASSERT_EQ(c->fragments.size(), 1u);
  EXPECT_EQ(c->fragments[0].fate, pl::FragmentFate::Discarded);
  EXPECT_EQ(c->written.kind, Written::Kind::Discarded);
  EXPECT_EQ(c->lane().outcome, interp::debug::Outcome::Discarded);
  EXPECT_FLOAT_EQ(lastFloat(*c, "x"), 2.5f);
  // The background stays: the render wrote nothing there.
  EXPECT_EQ(plainPixel(scene, {}, 2, 2), (std::array<uint8_t, 4>{0, 0, 0, 255}));
  auto kept = capturePixel(scene, 9, 2);
  ASSERT_TRUE(kept);
  expectMatchesRender(scene, *kept, 9, 2);
}

TEST(DebugZoo, DerivativesSeeTheQuad) {
  const std::string fs = std::string(kHeader) +
                         "void main() {\n"
                         "  float ramp = gl_FragCoord.x * gl_FragCoord.x;\n"
                         "  float slope = dFdx(ramp);\n"
                         "  fragColor = vec4(slope / 64.0, 0.0, 0.0, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  auto c = capturePixel(scene, 5, 6);  // quad columns 4, 5
  ASSERT_TRUE(c);
  expectMatchesRender(scene, *c, 5, 6);
  EXPECT_EQ(c->recording.lanes.size(), 4u);
  EXPECT_FLOAT_EQ(lastFloat(*c, "slope"), 5.5f * 5.5f - 4.5f * 4.5f);
}

TEST(DebugZoo, TextureSampling) {
  const std::string fs = std::string(kHeader) +
                         "uniform sampler2D uTex;\n"
                         "void main() {\n"
                         "  vec2 uv = gl_FragCoord.xy / 16.0;\n"
                         "  vec4 texel = texture(uTex, uv);\n"
                         "  fragColor = vec4(texel.rgb, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  pl::SceneRenderOptions options;
  options.textures.push_back(pl::TextureSpec{"uTex", "rgbw", {}, false, "", 0, 0, "--texture uTex=rgbw"});
  auto c = capturePixel(scene, 3, 12, options);
  ASSERT_TRUE(c);
  expectMatchesRender(scene, *c, 3, 12, options);
  EXPECT_FLOAT_EQ(lastFloat(*c, "uv", 0), 3.5f / 16.0f);
  EXPECT_FLOAT_EQ(lastFloat(*c, "uv", 1), 3.5f / 16.0f);
}

TEST(DebugZoo, StructAndArrayLocals) {
  const std::string fs = std::string(kHeader) +
                         "struct Light { vec3 position; float power; };\n"
                         "void main() {\n"
                         "  Light light;\n"
                         "  light.position = vec3(gl_FragCoord.xy, 2.0);\n"
                         "  light.power = 0.5;\n"
                         "  float w[3];\n"
                         "  for (int i = 0; i < 3; ++i) w[i] = float(i) * light.power;\n"
                         "  float sum = w[0] + w[1] + w[2] + light.position.y;\n"
                         "  fragColor = vec4(sum / 32.0, 0.0, 0.0, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  auto c = capturePixel(scene, 1, 1);
  ASSERT_TRUE(c);
  expectMatchesRender(scene, *c, 1, 1);
  EXPECT_FLOAT_EQ(lastFloat(*c, "sum"), 0.0f + 0.5f + 1.0f + 14.5f);
  interp::debug::Value light = lastValue(*c, "light");
  EXPECT_EQ(light.type.name, "Light");
  EXPECT_EQ(interp::debug::formatValue(lastValue(*c, "w")), "float[3](0.0, 0.5, 1.0)");
}

TEST(DebugZoo, LegacyBuiltIns) {
  const std::string fs = "#version 120\n"
                         "void main() {\n"
                         "  vec4 c = vec4(gl_FragCoord.x / 16.0, 0.25, 0.5, 1.0);\n"
                         "  gl_FragColor = c;\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs);
  auto c = capturePixel(scene, 11, 5);
  ASSERT_TRUE(c);
  const std::array<uint8_t, 4> plain = plainPixel(scene, {}, 11, 5);
  EXPECT_EQ(unorm(c->written.color), plain);
  std::string names;
  for (const NamedValue& v : c->outputs()) names += v.name + " ";
  EXPECT_EQ(unorm(outputVec4(*c, "gl_FragColor")), plain) << names;
  EXPECT_FLOAT_EQ(lastFloat(*c, "c"), 11.5f / 16.0f);
}

TEST(DebugZoo, EsOneHundredShader) {
  const std::string fs = "precision mediump float;\n"
                         "uniform vec2 u_resolution;\n"
                         "void main() {\n"
                         "  vec2 st = gl_FragCoord.xy / u_resolution;\n"
                         "  gl_FragColor = vec4(st, 0.0, 1.0);\n"
                         "}\n";
  const pl::Scene scene = fragmentScene(fs, 16, 8);
  auto c = capturePixel(scene, 6, 1);  // window y = 6
  ASSERT_TRUE(c);
  EXPECT_EQ(unorm(c->written.color), plainPixel(scene, {}, 6, 1));
  EXPECT_FLOAT_EQ(lastFloat(*c, "st", 0), 6.5f / 16.0f);
  EXPECT_FLOAT_EQ(lastFloat(*c, "st", 1), 6.5f / 8.0f);
  EXPECT_FLOAT_EQ(c->fragCoord.y, 6.5f);
}

TEST(DebugZoo, VertexOfAShaderPair) {
  pl::MeshSpec cube;
  cube.shape = "cube";
  pl::Scene scene = pl::makeShaderPairScene("zoo.vert", "zoo.frag", cube);
  scene.width = 32;
  scene.height = 32;
  scene.objects[0].vertex.text =
      "#version 330 core\nlayout(location = 0) in vec3 aPosition;\nuniform mat4 uModel, uView, uProjection;\n"
      "void main() {\n  vec4 world = uModel * vec4(aPosition, 1.0);\n  gl_Position = uProjection * uView * world;\n}\n";
  scene.objects[0].fragment.text = std::string(kHeader) + "void main() { fragColor = vec4(1.0); }\n";
  Selection s;
  s.stage = Stage::Vertex;
  s.vertex = 5;
  CaptureResult r = captureScene(scene, {}, s);
  ASSERT_TRUE(r.ok()) << r.error << frontend::formatDiagnostics(r.diagnostics);
  const Capture& c = *r.capture;
  EXPECT_EQ(c.written.kind, Written::Kind::Vertex);
  glm::vec4 position(0.0f);
  for (const NamedValue& v : c.outputs())
    if (v.name == "gl_Position")
      for (int k = 0; k < 4; ++k) position[k] = std::bit_cast<float>(v.value.words[k]);
  EXPECT_EQ(position, c.written.color);  // the record the renderer clipped and rasterized
  EXPECT_NE(position, glm::vec4(0.0f));
  EXPECT_TRUE(c.lane().inconsistent.empty());
  s.vertex = 100000;
  EXPECT_FALSE(captureScene(scene, {}, s).ok());
}

}  // namespace
}  // namespace pipette::debugger::testing
