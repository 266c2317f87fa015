// The decoder's ways of making glslang's unoptimized calls and variables cheap, checked for
// the semantics they must keep: parameters passed as copies in a home register of the callee
// (decode_parameters.cpp), and each program's outputs against the host's arithmetic, with
// lanes that take different ways through the calls.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "interpreter/stage_runner.hpp"
#include "tests/interpreter/helpers/glsl_program.hpp"

namespace pipette::test {
namespace {

using frontend::ShaderStage;
using interp::ParameterPassing;

const interp::Function& functionNamed(const interp::Module& m, const std::string& glslName) {
  for (const interp::Function& f : m.functions)
    if (f.name.substr(0, f.name.find('(')) == glslName) return f;
  ADD_FAILURE() << "no function " << glslName;
  return m.functions.front();
}

const char* kParameters = R"(#version 330 core
in float vX;
out vec4 fragColor;
float scaled(vec3 p, float k) { p *= k; return p.x + p.y + p.z; }
float lengthSquared(vec3 p) { return dot(p, p); }
void twice(inout vec3 v) { v *= 2.0; }
void split(float x, out float whole, out float part) { whole = floor(x); part = x - whole; }
float outer(vec3 p) { return lengthSquared(p) + scaled(p, 2.0); }
void main() {
  vec3 v = vec3(vX, 1.0, 2.0);
  float a = scaled(v, 3.0);
  float b = lengthSquared(v);
  if (vX > 2.0) twice(v);
  float whole, part;
  split(vX * 1.5, whole, part);
  fragColor = vec4(a + outer(v), b, scaled(v, 0.5) + whole, v.x + part);
}
)";

TEST(DecodeCalls, ParametersTheCalleeOnlyReadsOrUsesAsLocalsAreCopiesOnlyOutAndInoutStayPointers) {
  GlslProgram p = compileGlsl(kParameters, ShaderStage::Fragment, false);
  ASSERT_TRUE(p.module);
  const interp::Module& m = *p.module;
  using P = std::vector<ParameterPassing>;
  EXPECT_EQ(functionNamed(m, "scaled").parameterPassing, (P{ParameterPassing::Home, ParameterPassing::Home}));
  EXPECT_EQ(functionNamed(m, "lengthSquared").parameterPassing, (P{ParameterPassing::Home}));
  EXPECT_EQ(functionNamed(m, "outer").parameterPassing, (P{ParameterPassing::Home}));
  EXPECT_EQ(functionNamed(m, "twice").parameterPassing, (P{ParameterPassing::Pointer}));
  EXPECT_EQ(functionNamed(m, "split").parameterPassing,
            (P{ParameterPassing::Home, ParameterPassing::Pointer, ParameterPassing::Pointer}));
}

TEST(DecodeCalls, CopiedParametersKeepValueResultSemanticsInDivergentLanes) {
  for (bool optimize : {false, true}) {
    GlslProgram p = compileGlsl(kParameters, ShaderStage::Fragment, optimize);
    ASSERT_TRUE(p.module);
    interp::StageRunner runner(p.module);
    runner.resize(40);
    for (uint32_t i = 0; i < 40; ++i) {
      const float x = 0.25f * float(i);
      ASSERT_TRUE(runner.setInput("vX", i, std::span<const float>(&x, 1)));
    }
    ASSERT_TRUE(runner.run().ok);
    for (uint32_t i = 0; i < 40; ++i) {
      const float x = 0.25f * float(i);
      auto scaled = [](glm::vec3 q, float k) { q *= k; return q.x + q.y + q.z; };
      glm::vec3 v(x, 1.0f, 2.0f);
      const float a = scaled(v, 3.0f), b = glm::dot(v, v);
      if (x > 2.0f) v *= 2.0f;
      const float whole = std::floor(x * 1.5f), part = x * 1.5f - whole;
      const float outer = glm::dot(v, v) + scaled(v, 2.0f);
      const std::vector<float> out = runner.output("fragColor", i);
      EXPECT_FLOAT_EQ(out[0], a + outer) << i << (optimize ? " optimized" : "");
      EXPECT_FLOAT_EQ(out[1], b) << i;
      EXPECT_FLOAT_EQ(out[2], scaled(v, 0.5f) + whole) << i;
      EXPECT_FLOAT_EQ(out[3], v.x + part) << i;
    }
  }
}

}  // namespace
}  // namespace pipette::test
