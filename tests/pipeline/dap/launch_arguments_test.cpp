// Launch arguments: each field read as the issue lists it, and each mistake refused with a
// message that names the field.
#include "pipeline/dap/launch_arguments.hpp"

#include <gtest/gtest.h>

#include "pipeline/dap/protocol.hpp"

namespace pipette::dap {
namespace {

using nlohmann::json;

std::string refusal(const json& arguments) {
  try {
    parseLaunchArguments(arguments);
  } catch (const RequestError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LaunchArguments, ReadsEveryField) {
  LaunchArguments a = parseLaunchArguments(json::parse(R"({
    "type": "pipette", "request": "launch", "name": "Debug", "__sessionId": "x",
    "vertexShader": "/s/a.vert", "fragmentShader": "/s/a.frag", "mesh": "cube",
    "size": [320, 240], "uniforms": {"uShininess": 32, "uLight": [0.5, 1, 0.25], "uOn": true},
    "textures": {"uTex": "/s/brick.png"}, "pixel": [10, 20], "stopOnEntry": true})"));
  EXPECT_EQ(a.vertexShader, "/s/a.vert");
  EXPECT_EQ(a.fragmentShader, "/s/a.frag");
  EXPECT_EQ(a.mesh, "cube");
  ASSERT_TRUE(a.size);
  EXPECT_EQ(*a.size, std::make_pair(320u, 240u));
  ASSERT_EQ(a.uniforms.size(), 3u);
  for (const LaunchArguments::Uniform& u : a.uniforms) {
    if (u.name == "uShininess") {
      EXPECT_EQ(u.values, std::vector<double>{32});
    } else if (u.name == "uLight") {
      EXPECT_EQ(u.values, (std::vector<double>{0.5, 1, 0.25}));
    } else {
      EXPECT_EQ(u.name, "uOn");
      EXPECT_EQ(u.values, std::vector<double>{1});
    }
  }
  ASSERT_EQ(a.textures.size(), 1u);
  EXPECT_EQ(a.textures[0], std::make_pair(std::string("uTex"), std::string("/s/brick.png")));
  ASSERT_TRUE(a.pixel);
  EXPECT_EQ(*a.pixel, std::make_pair(10u, 20u));
  EXPECT_FALSE(a.vertex);
  EXPECT_TRUE(a.stopOnEntry);
  EXPECT_TRUE(a.warnings.empty());  // the editor's own fields are not ours to warn about
}

TEST(LaunchArguments, SceneShaderTestAndVertex) {
  EXPECT_EQ(parseLaunchArguments({{"scene", "/s/scene.toml"}, {"vertex", 7}}).vertex, 7u);
  EXPECT_EQ(parseLaunchArguments({{"shaderTest", "/s/t.shader_test"}}).shaderTest, "/s/t.shader_test");
  EXPECT_EQ(parseLaunchArguments({{"fragmentShader", "/s/toy.frag"}}).vertexShader, "");
}

TEST(LaunchArguments, MisspeltFieldIsAWarningWithTheClosestName) {
  LaunchArguments a = parseLaunchArguments({{"fragmentShader", "f.frag"}, {"stopOnEntyr", true}});
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].find("did you mean 'stopOnEntry'"), std::string::npos) << a.warnings[0];
  EXPECT_FALSE(a.stopOnEntry);
}

TEST(LaunchArguments, MistakesNameTheField) {
  EXPECT_NE(refusal(json::object()).find("say what to debug"), std::string::npos);
  EXPECT_NE(refusal(json::array()).find("no arguments object"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", 3}}).find("'fragmentShader' must be a file path"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"size", {800}}}).find("'size' must be two whole numbers"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"size", {0, 10}}}).find("from 1 to 16384"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"size", {1.5, 10}}}).find("whole number"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"pixel", {-1, 0}}}).find("'pixel'[0]"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"size", {10, 10}}, {"pixel", {10, 0}}}).find("outside the 10x10 image"),
            std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"uniforms", {{"u", "red"}}}}).find("uniform 'u'"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"uniforms", {1, 2}}}).find("'uniforms' must be an object"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"textures", {{"t", 1}}}}).find("'textures.t'"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"stopOnEntry", "yes"}}).find("true or false"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"pixel", {1, 1}}, {"vertex", 0}}).find("not both"), std::string::npos);
  EXPECT_NE(refusal({{"fragmentShader", "f.frag"}, {"scene", "s.toml"}}).find("one of the three"), std::string::npos);
  EXPECT_NE(refusal({{"vertexShader", "v.vert"}}).find("needs its 'fragmentShader'"), std::string::npos);
  EXPECT_NE(refusal({{"scene", "s.toml"}, {"mesh", "cube"}}).find("'mesh' is for"), std::string::npos);
}

}  // namespace
}  // namespace pipette::dap
