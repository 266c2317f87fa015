// Parsing of piglit .shader_test files: sections, requirements, vertex data, and every
// [test] command form the conformance list uses.
#include <gtest/gtest.h>

#include "pipeline/shader_test/shader_test_file.hpp"

namespace pipette::shader_test {
namespace {

const char* kSample = R"([require]
GLSL >= 1.30
GL_MAX_VARYING_COMPONENTS >= 52
SIZE 64 32

[vertex shader]
in vec4 piglit_vertex;
void main() { gl_Position = piglit_vertex; }

[fragment shader]
uniform vec4 color;
void main() { gl_FragColor = color; }

[vertex data]
piglit_vertex/float/2  color/float/3
-1 -1   1 0 0
 1 -1   0 1 0

[test]
clear color 0.5 0.5 0.5 0.5
clear
uniform vec4 color 0.25 0.5 0.75 1.0
uniform uint big 0xffffffff
draw rect ortho 0 0 10 10
draw rect tex -1 -1 2 2 0 0 1 1
probe rect rgba (1, 2, 3, 4) (0.25, 0.5, 0.75, 1.0)
relative probe rgb (0.5, 0.25) (1, 0, 0) # clipped by plane 0
probe all rgb 0 1 0
probe rgba 3 4 0.1 0.2 0.3 0.4;
draw arrays GL_TRIANGLE_FAN 0 4
frustum -1 1 -1 1 1 10
enable GL_CLIP_PLANE3
clip plane 3 0 1 0 0.5
shade model flat
)";

TEST(ShaderTestFile, ParsesSectionsRequirementsAndCommands) {
  ParseResult r = parseShaderTest("sample.shader_test", kSample);
  ASSERT_FALSE(r.error) << r.error->format();
  const ShaderTestFile& f = *r.file;
  EXPECT_EQ(f.glslVersion(), 130);
  ASSERT_EQ(f.requirements.size(), 3u);
  EXPECT_EQ(f.requirements[2].width, 64);
  ASSERT_EQ(f.shaders.size(), 2u);
  EXPECT_EQ(f.shaders[0].stage, ShaderSection::Stage::Vertex);
  EXPECT_EQ(f.shaders[0].firstLine, 7);
  EXPECT_EQ(f.shaders[1].source, "uniform vec4 color;\nvoid main() { gl_FragColor = color; }\n\n");
  ASSERT_TRUE(f.vertexData);
  ASSERT_EQ(f.vertexData->columns.size(), 2u);
  EXPECT_EQ(f.vertexData->columns[1].name, "color");
  EXPECT_EQ(f.vertexData->columns[1].components, 3);
  ASSERT_EQ(f.vertexData->rows.size(), 2u);
  EXPECT_EQ(f.vertexData->rows[1][2], 0.0);
  ASSERT_EQ(f.commands.size(), 15u);
  EXPECT_EQ(f.commands[0].kind, CommandKind::ClearColor);
  EXPECT_EQ(f.commands[2].kind, CommandKind::Uniform);
  EXPECT_EQ(f.commands[2].name, "color");
  EXPECT_EQ(f.commands[3].valueWords[0], "0xffffffff");
  EXPECT_TRUE(f.commands[4].ortho);
  EXPECT_EQ(f.commands[4].line, 24);
  EXPECT_TRUE(f.commands[5].tex);
  EXPECT_EQ(f.commands[5].numbers.size(), 8u);
  const ProbeSpec& rect = f.commands[6].probe;
  EXPECT_TRUE(rect.rect);
  EXPECT_EQ(rect.h, 4);
  EXPECT_EQ(rect.expected[2], 0.75);
  const ProbeSpec& rel = f.commands[7].probe;
  EXPECT_TRUE(rel.relative);
  EXPECT_EQ(rel.channels, 3);
  EXPECT_EQ(rel.y, 0.25);
  EXPECT_TRUE(f.commands[8].probe.all);
  EXPECT_EQ(f.commands[9].probe.expected[3], 0.4);
  EXPECT_EQ(f.commands[10].mode, "GL_TRIANGLE_FAN");
  EXPECT_EQ(f.commands[11].numbers.size(), 6u);
  EXPECT_EQ(f.commands[12].mode, "GL_CLIP_PLANE3");
  EXPECT_EQ(f.commands[13].numbers[4], 0.5);
  EXPECT_EQ(f.commands[14].mode, "flat");
}

TEST(ShaderTestFile, UnknownCommandIsAnErrorNamingItsLine) {
  ParseResult r = parseShaderTest("bad.shader_test", "[test]\nclear\nfrobnicate 1 2\n");
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->line, 3);
  EXPECT_EQ(r.error->format(), "bad.shader_test:3: error: unknown command 'frobnicate 1 2'");
}

TEST(ShaderTestFile, MalformedProbeIsAnError) {
  ParseResult r = parseShaderTest("bad.shader_test", "[test]\nprobe rgba 1 2 0.5\n");
  ASSERT_TRUE(r.error);
  EXPECT_NE(r.error->message.find("too few"), std::string::npos);
}

TEST(ShaderTestFile, MissingFileIsAnError) {
  ParseResult r = readShaderTest("/nonexistent/x.shader_test");
  ASSERT_TRUE(r.error);
  EXPECT_NE(r.error->format().find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace pipette::shader_test
