// The --trace JSON against the capture and a plain render, the NaN diagnosis in it, and the
// list of fragments at a pixel two draws cover.
#include "debugger_fixture.hpp"
#include "pipeline/debugger/trace_json.hpp"

namespace pipette::debugger::testing {
namespace {

const std::string kShader =
    "#version 330 core\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "  vec3 n = normalize(vec3(gl_FragCoord.x - 4.5, 0.0, 0.0));\n"
    "  float sum = 0.0;\n"
    "  for (int i = 0; i < 4; ++i) sum += n.x;\n"
    "  fragColor = vec4(sum * 0.25, 0.5, 0.25, 1.0);\n"
    "}\n";

TEST(TraceJson, HoldsTheRunAndWhatTheRendererWrote) {
  const pl::Scene scene = fragmentScene(kShader);
  auto c = capturePixel(scene, 6, 3);
  ASSERT_TRUE(c);
  nlohmann::json t = traceJson(*c);
  EXPECT_EQ(t["stage"], "fragment");
  EXPECT_EQ(t["pixel"], nlohmann::json::array({6, 3}));
  EXPECT_EQ(t["fragCoord"][0], 6.5);
  EXPECT_EQ(t["fragCoord"][1], 12.5);
  EXPECT_EQ(t["steps"].size(), c->lane().steps.size());
  const std::array<uint8_t, 4> plain = plainPixel(scene, {}, 6, 3);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(pl::toUnorm8(t["written"][k].get<float>()), plain[k]);
    EXPECT_EQ(pl::toUnorm8(t["outputs"]["fragColor"][k].get<float>()), plain[k]);
  }
  bool sawSum = false;
  for (const auto& step : t["steps"]) {
    EXPECT_EQ(step["file"], "zoo.frag");
    for (const auto& change : step["changes"])
      if (change["name"] == "sum" && change["after"] == 2.0) sawSum = step["line"] == 6 && change["before"] == 1.0;
  }
  EXPECT_TRUE(sawSum);
  bool counted = false;
  for (const auto& l : t["lineCounts"]) counted |= l["line"] == 6 && l["count"] == 5;  // 4 bodies + the exit test
  EXPECT_TRUE(counted) << t["lineCounts"].dump();
  EXPECT_TRUE(t["diagnoses"]["nanOrigins"].empty());
}

TEST(TraceJson, NamesWhereTheFirstNanWasMade) {
  const pl::Scene scene = fragmentScene(kShader);
  auto c = capturePixel(scene, 4, 3);  // gl_FragCoord.x - 4.5 == 0: normalize(vec3(0))
  ASSERT_TRUE(c);
  nlohmann::json t = traceJson(*c);
  ASSERT_FALSE(t["diagnoses"]["nanOrigins"].empty());
  const std::string first = t["diagnoses"]["nanOrigins"][0];
  EXPECT_NE(first.find("zoo.frag:4"), std::string::npos) << first;
  EXPECT_NE(first.find("normalize"), std::string::npos) << first;
}

TEST(PixelFragments, EveryDrawAtThePixelInOrder) {
  pl::Scene scene = fragmentScene("#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n");
  scene.objects[0].depth = {true, pl::CompareFunc::Less, true, 1.0f};
  pl::SceneObject second = scene.objects[0];
  second.fragment.text = "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(0.0, 1.0, 0.0, 1.0); }\n";
  scene.objects.push_back(second);  // the same depth: Less rejects it
  auto c = capturePixel(scene, 8, 8);
  ASSERT_TRUE(c);
  ASSERT_EQ(c->fragments.size(), 2u);
  EXPECT_EQ(c->fragments[0].draw, 0u);
  EXPECT_EQ(c->fragments[1].draw, 1u);
  EXPECT_EQ(c->fragments[0].fate, pl::FragmentFate::Written);
  EXPECT_TRUE(c->fragments[0].final);
  EXPECT_EQ(c->fragments[1].fate, pl::FragmentFate::DepthFailed);
  EXPECT_EQ(c->chosenFragment, 0u);
  expectMatchesRender(scene, *c, 8, 8);
  auto hidden = capturePixel(scene, 8, 8, {}, 1u);
  ASSERT_TRUE(hidden);
  EXPECT_EQ(hidden->written.kind, Written::Kind::DepthFailed);
  EXPECT_EQ(unorm(outputVec4(*hidden, "fragColor")), (std::array<uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(traceJson(*hidden)["written"], "depthFailed");
  Selection outside;
  outside.pixel = {16, 0};
  EXPECT_NE(captureScene(scene, {}, outside).error.find("outside"), std::string::npos);
}

}  // namespace
}  // namespace pipette::debugger::testing

namespace pipette::debugger::testing {
namespace {

TEST(ShaderTestCapture, APixelOfTheTestWindow) {
  const std::string path = std::string(PIPETTE_SOURCE_DIR) + "/tests/pipeline/shader_test/cases/pass-green.shader_test";
  Selection s;
  s.pixel = {10, 20};
  CaptureResult r = captureShaderTest(path, s);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.capture->written.kind, Written::Kind::Color);
  EXPECT_EQ(unorm(r.capture->written.color), (std::array<uint8_t, 4>{0, 255, 0, 255}));  // what the test probes
  EXPECT_EQ(unorm(outputVec4(*r.capture, "gl_FragColor")), (std::array<uint8_t, 4>{0, 255, 0, 255}));
  s.stage = Stage::Vertex;
  s.vertex = 2;
  CaptureResult v = captureShaderTest(path, s);
  ASSERT_TRUE(v.ok()) << v.error;
  EXPECT_EQ(v.capture->stage, Stage::Vertex);
  EXPECT_TRUE(v.capture->lane().inconsistent.empty());
}

}  // namespace
}  // namespace pipette::debugger::testing
