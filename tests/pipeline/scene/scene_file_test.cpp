// Scene files: the example parses into what it says; every kind of mistake is a SceneError
// at the right line (and column where it matters).
#include <gtest/gtest.h>

#include "pipeline/scene/scene_file.hpp"

namespace pipette::pipeline {
namespace {

TEST(SceneFile, ExampleSceneParses) {
  Scene s = loadSceneFile(std::string(PIPETTE_SOURCE_DIR) + "/shaders/examples/scenes/still_life.toml");
  EXPECT_EQ(s.width, 960u);
  EXPECT_EQ(s.height, 540u);
  EXPECT_FLOAT_EQ(s.camera.fovYDegrees, 38.0f);
  ASSERT_EQ(s.lights.size(), 1u);
  ASSERT_EQ(s.uniforms.size(), 1u);
  EXPECT_EQ(s.uniforms[0].name, "uShininess");
  ASSERT_EQ(s.objects.size(), 5u);
  EXPECT_EQ(s.objects[0].mesh.shape, "fullscreen");
  EXPECT_FALSE(s.objects[0].depth.testEnable);
  EXPECT_TRUE(s.objects[0].vertex.empty());
  const SceneObject& ring = s.objects[4];
  EXPECT_EQ(ring.mesh.shape, "torus");
  EXPECT_TRUE(ring.blend.enable);
  EXPECT_EQ(ring.blend.srcRgb, BlendFactor::SrcAlpha);
  EXPECT_FALSE(ring.depth.writeMask);
  ASSERT_EQ(ring.uniforms.size(), 2u);
  EXPECT_EQ(ring.uniforms[0].name, "uOpacity");
  EXPECT_FALSE(ring.uniforms[0].allIntegers);
  // Paths are relative to the scene file.
  EXPECT_TRUE(ring.vertex.path.ends_with("shaders/examples/phong.vert")) << ring.vertex.path;
  EXPECT_EQ(s.objects[3].raster.cullMode, CullMode::Back);
  EXPECT_EQ(s.objects[3].transform.rotateDegrees.y, 35.0f);
}

TEST(SceneFile, EverythingElse) {
  Scene s = parseScene(R"(
time = 1.5
mouse = [10, 20]
[output]
background = [0, 0, 0, 0.5]
[[lights]]
position = [1, 2, 3]
[[lights]]
direction = [0, 1, 0]
color = [0.5, 0.5, 0.5]
[[objects]]
mesh = "models/teapot.obj"
vertex = "a.vert"
fragment = "a.frag"
color = "mesh"
scale = [1, 2, 3]
viewport = [0, 0, 100, 50]
blend = { src = "one", dst = "one", equation = "max" }
depth_func = "greater_equal"
front_face = "cw"
[objects.uniforms]
uFlag = true
uCount = 3
light.color = [1, 0, 0]
"arr[2]" = 4.0
)",
                       "dir/s.toml");
  EXPECT_EQ(s.time, 1.5f);
  EXPECT_EQ(*s.mouse, glm::vec2(10, 20));
  EXPECT_EQ(s.background.a, 0.5f);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].kind, LightKind::Point);
  const SceneObject& o = s.objects[0];
  EXPECT_EQ(o.mesh.shape, "obj");
  EXPECT_EQ(o.mesh.objPath, "dir/models/teapot.obj");
  EXPECT_FALSE(o.color.has_value());
  EXPECT_EQ(o.transform.scale, glm::vec3(1, 2, 3));
  EXPECT_EQ(o.viewport->height, 50.0f);
  EXPECT_EQ(o.blend.rgbEquation, BlendEquation::Max);
  EXPECT_EQ(o.depth.func, CompareFunc::GreaterEqual);
  EXPECT_EQ(o.raster.frontFace, FrontFace::Clockwise);
  ASSERT_EQ(o.uniforms.size(), 4u);
  auto find = [&](const std::string& name) {
    for (const UniformSetting& u : o.uniforms)
      if (u.name == name) return u;
    ADD_FAILURE() << "no setting " << name;
    return UniformSetting{};
  };
  EXPECT_EQ(find("uFlag").values, std::vector<double>{1.0});  // true
  EXPECT_TRUE(find("uCount").allIntegers);
  EXPECT_EQ(find("light.color").values.size(), 3u);  // a dotted key is a struct member
  EXPECT_EQ(find("arr[2]").line, 25);  // the text starts with a newline
  EXPECT_EQ(find("arr[2]").file, "dir/s.toml");
}

struct BadScene {
  const char* text;
  int line;
  const char* message;  // a part of the message
};

TEST(SceneFile, MistakesNameTheLine) {
  const BadScene cases[] = {
      {"[output]\nsize = [800, 600\n", 2, "array"},
      {"[camera]\nposition = [0, 1]\n", 2, "array of 3 numbers"},
      {"[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\ncolour = [1, 0, 0]\n", 4, "unknown key 'colour'"},
      {"[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\ndepth_func = \"lequal\"\n", 4, "less_equal"},
      {"[[objects]]\nvertex = \"a.vert\"\n", 1, "needs fragment"},
      {"[[objects]]\nfragment = \"a.frag\"\nmesh = \"teapot\"\n", 3, "not sphere, cube"},
      {"[[objects]]\nfragment = \"a.frag\"\n", 1, "needs vertex"},
      {"[output]\nsize = [800.5, 600]\n", 2, "whole numbers"},
      {"[camera]\nfov = \"wide\"\n", 2, "must be a number"},
      {"[[lights]]\ndirection = [0, 0, 0]\n", 2, "must not be [0, 0, 0]"},
      {"[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\n[objects.uniforms]\nuName = \"text\"\n", 5, "uniform 'uName'"},
      {"[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\nblend = \"glass\"\n", 4, "premultiplied"},
      {"[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\nblend = { src = \"one\", dest = \"one\" }\n", 4,
       "unknown key 'dest'"},
      {"[camera]\nposition = [0, 0, 0]\n", 1, "same point"},
      {"[output]\n", 0, "no objects"},
      {"size = [1, 2]\n", 1, "unknown key 'size' in the scene file"},
  };
  for (const BadScene& c : cases) {
    try {
      parseScene(c.text, "bad.toml");
      ADD_FAILURE() << "no error for:\n" << c.text;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_TRUE(std::string(e.what()).starts_with("bad.toml:")) << e.what();
    }
  }
}

TEST(SceneFile, UnknownKeyPointsAtTheKey) {
  try {
    parseScene("[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\n  colour = [1, 0, 0]\n", "k.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 13), "k.toml:4:3: e");
  }
}

TEST(SceneFile, MissingFile) {
  EXPECT_THROW(loadSceneFile("/nonexistent/scene.toml"), SceneError);
}

}  // namespace
}  // namespace pipette::pipeline
