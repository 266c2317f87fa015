// Samplers inside structs, end to end: GLSL through the frontend, textures bound at the
// (set, binding) reflection gives each sampler by its GLSL name, the interpreter sampling the
// one each lane's struct holds. Covers uniform structs, nested structs and arrays of them,
// `in` and by-value parameters, a dynamic index, a struct returned by value, and the data
// members beside the samplers; unoptimized and after spirv-opt.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <map>

#include "frontend/glsl_compiler.hpp"
#include "frontend/uniform_data.hpp"
#include "interpreter/stage_runner.hpp"
#include "tests/interpreter/helpers/glsl_program.hpp"

namespace pipette::test {
namespace {

using Color = std::array<float, 4>;

// Every texel is one colour, so the result says which texture a lane sampled.
class SolidImage : public interp::SampledImage {
 public:
  explicit SolidImage(Color color) : color_(color) {}
  interp::ImageDim dim() const override { return interp::ImageDim::Dim2D; }
  bool arrayed() const override { return false; }
  void sample(const interp::SampleRequest& req, interp::SampleResult& out) const override {
    for (uint32_t c = 0; c < 4; ++c)
      for (uint32_t l = 0; l < interp::kLanes; ++l)
        if (req.lanes & (1u << l)) std::memcpy(&out[c][l], &color_[c], 4);
  }
  std::array<int32_t, 3> size(int32_t) const override { return {1, 1, 0}; }
  int32_t levels() const override { return 1; }

 private:
  Color color_;
};

// Binds images[name] to the sampler (or sampler-array element, "name[i]") reflection calls name.
void bindByName(interp::StageRunner& runner, const frontend::Reflection& r,
                const std::map<std::string, const interp::SampledImage*>& images) {
  for (const frontend::SamplerBinding& s : r.samplers)
    for (int i = 0; i < std::max(1, s.arraySize); ++i) {
      auto it = images.find(s.arraySize ? s.displayName + "[" + std::to_string(i) + "]" : s.displayName);
      if (it != images.end()) runner.bindImage(uint32_t(s.set), uint32_t(s.binding), uint32_t(i), it->second);
    }
}

void setFloat(frontend::UniformData& data, const std::string& name, std::vector<float> values) {
  std::string error;
  ASSERT_TRUE(data.set(name, std::span<const float>(values), &error)) << error;
}

class SamplerStructs : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Unoptimized_Optimized, SamplerStructs, ::testing::Values(false, true));

const char* kShader = R"(#version 330
struct Inner { float f; sampler2D tex; };
struct Outer { vec4 c; Inner layers[2]; };
uniform Outer o;
uniform Inner arr[3];
flat in int vIndex;
out vec4 color;
vec4 pick(Inner x) { return texture(x.tex, vec2(0.5)) * x.f; }
vec4 pickOuter(in Outer p, int i) { return pick(p.layers[i]) * p.c; }
void main() { color = pickOuter(o, vIndex & 1) + pick(arr[vIndex]); }
)";

TEST_P(SamplerStructs, EachLaneSamplesTheTextureItsStructHolds) {
  GlslProgram p = compileGlsl(kShader, frontend::ShaderStage::Fragment, GetParam());
  ASSERT_TRUE(p.module);
  const std::vector<Color> colors = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {1, 1, 1, 1}};
  std::vector<SolidImage> images(colors.begin(), colors.end());
  const std::vector<std::string> names = {"o.layers[0].tex", "o.layers[1].tex", "arr[0].tex", "arr[1].tex", "arr[2].tex"};
  std::map<std::string, const interp::SampledImage*> byName;
  for (size_t i = 0; i < names.size(); ++i) byName[names[i]] = &images[i];
  frontend::UniformData data(p.compiled.reflection);
  const float innerF[2] = {2.0f, 3.0f}, arrF[3] = {0.5f, 1.5f, 2.5f};
  const Color c = {1.0f, 0.5f, 0.25f, 1.0f};
  setFloat(data, "o.c", {c.begin(), c.end()});
  for (int i = 0; i < 2; ++i) setFloat(data, "o.layers[" + std::to_string(i) + "].f", {innerF[i]});
  for (int i = 0; i < 3; ++i) setFloat(data, "arr[" + std::to_string(i) + "].f", {arrF[i]});
  interp::StageRunner runner(p.module);
  bindUniforms(runner, data);
  bindByName(runner, p.compiled.reflection, byName);
  runner.resize(12);
  for (uint32_t i = 0; i < 12; ++i) {
    float index = float(i % 3);
    ASSERT_TRUE(runner.setInput("vIndex", i, std::span<const float>(&index, 1)));
  }
  ASSERT_TRUE(runner.run().ok);
  for (uint32_t i = 0; i < 12; ++i) {
    uint32_t k = i % 3, layer = k & 1;
    std::vector<float> out = runner.output("color", i);
    ASSERT_EQ(out.size(), 4u);
    for (int ch = 0; ch < 4; ++ch) {
      float expected = colors[layer][ch] * innerF[layer] * c[ch] + colors[2 + k][ch] * arrF[k];
      EXPECT_FLOAT_EQ(out[ch], expected) << "invocation " << i << " component " << ch;
    }
  }
}

// The decoder gives each sampler the binding reflection lists for it (the two number them
// independently, so this is the contract the pipeline relies on).
TEST_P(SamplerStructs, DecoderAndReflectionAgreeOnBindings) {
  GlslProgram p = compileGlsl(kShader, frontend::ShaderStage::Fragment, GetParam());
  ASSERT_TRUE(p.module);
  size_t found = 0;
  for (const frontend::SamplerBinding& s : p.compiled.reflection.samplers)
    for (const interp::ImageVariable& v : p.module->images) {
      if (v.name != s.name) continue;
      ++found;
      EXPECT_EQ(v.set, uint32_t(s.set)) << s.name;
      EXPECT_EQ(v.binding, uint32_t(s.binding)) << s.name;
    }
  EXPECT_EQ(found, 5u);
}

// A struct returned by value is loaded whole and its sampler extracted (OpCompositeExtract);
// a sampler no texture is bound to reads (0, 0, 0, 1), as in OpenGL.
TEST_P(SamplerStructs, StructReturnedByValueKeepsItsSampler) {
  GlslProgram p = compileGlsl(R"(#version 330
struct S { float scale; sampler2D tex; };
uniform S u[2];
flat in int vIndex;
out vec4 color;
S get(int i) { return u[i]; }
void main() { color = texture(get(vIndex).tex, vec2(0.5)) * get(vIndex).scale; }
)", frontend::ShaderStage::Fragment, GetParam());
  ASSERT_TRUE(p.module);
  SolidImage red({1, 0, 0, 1});
  frontend::UniformData data(p.compiled.reflection);
  setFloat(data, "u[0].scale", {0.5f});
  setFloat(data, "u[1].scale", {2.0f});
  interp::StageRunner runner(p.module);
  bindUniforms(runner, data);
  bindByName(runner, p.compiled.reflection, {{"u[0].tex", &red}});
  runner.resize(4);
  for (uint32_t i = 0; i < 4; ++i) {
    float index = float(i & 1);
    ASSERT_TRUE(runner.setInput("vIndex", i, std::span<const float>(&index, 1)));
  }
  ASSERT_TRUE(runner.run().ok);
  for (uint32_t i = 0; i < 4; ++i) {
    std::vector<float> out = runner.output("color", i);
    ASSERT_EQ(out.size(), 4u);
    Color expected = (i & 1) ? Color{0, 0, 0, 2.0f} : Color{0.5f, 0, 0, 0.5f};
    for (int ch = 0; ch < 4; ++ch) EXPECT_FLOAT_EQ(out[ch], expected[ch]) << "invocation " << i;
  }
}

}  // namespace
}  // namespace pipette::test
