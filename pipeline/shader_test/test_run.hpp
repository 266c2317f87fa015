// The state of one .shader_test while its [test] commands execute: program, uniforms,
// fixed-function state, textures, framebuffer, clear values and probe tolerance. One method
// per command family; shader_test_runner drives it.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/framebuffer.hpp"
#include "pipeline/program.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/shader_test/legacy_state.hpp"
#include "pipeline/shader_test/piglit_textures.hpp"
#include "pipeline/shader_test/program_uniforms.hpp"
#include "pipeline/shader_test/shader_test_file.hpp"
#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::shader_test {

class TestRun {
 public:
  TestRun(const ShaderTestFile& file, const RunOptions& options, TestResult& result);

  // Compiles and links; false when the result is final (error).
  bool buildProgram();
  // Executes every command; stops at the first command that cannot go on.
  void runCommands();
  void finish();

 private:
  // Each returns the failure message of its command, or nullopt.
  using Outcome = std::optional<std::string>;
  Outcome runCommand(const TestCommand& c);
  Outcome drawRect(const TestCommand& c);
  Outcome drawArrays(const TestCommand& c);
  Outcome enable(const TestCommand& c, bool on);
  Outcome clear();
  Outcome depthFunc(const TestCommand& c);
  Outcome probe(const TestCommand& c);
  Outcome requireProgram() const;

  Outcome draw(pipeline::PrimitiveTopology topology, std::vector<pipeline::AttributeStream> streams,
               uint32_t first, uint32_t count, std::vector<uint32_t> indices = {}, uint32_t instances = 1);
  void addConstantAttributes(std::vector<pipeline::AttributeStream>& streams, uint32_t vertexCount) const;
  const pipeline::Texture* samplerTexture(const frontend::SamplerBinding& sampler, int element) const;
  std::vector<pipeline::ImageBinding> imageBindings(int stage) const;
  void feedDepthModes(int stage);
  bool vertexInput(const std::string& name) const;
  const frontend::StageVariable* genericInputAt(int location) const;
  void fail(int line, const std::string& message);

  const ShaderTestFile& file_;
  const RunOptions& options_;
  TestResult& result_;
  std::optional<pipeline::ShaderProgram> program_;
  std::unique_ptr<ProgramUniforms> uniforms_;
  std::string linkError_;  // diagnostics when the program did not build
  bool linkErrorExpected_ = false;
  LegacyState legacy_;
  PiglitTextures textures_;
  std::shared_ptr<pipeline::Framebuffer> framebuffer_;
  pipeline::Renderer renderer_{1};
  std::array<float, 4> tolerance_{0.01f, 0.01f, 0.01f, 0.01f};
  glm::vec4 clearColor_{0.0f};
  float clearDepth_ = 1.0f;
  bool clearColorBit_ = false, clearDepthBit_ = false;
  bool depthTest_ = false, programPointSize_ = false, provokingFirst_ = false;
  pipeline::CompareFunc depthFunc_ = pipeline::CompareFunc::Less;
  pipeline::CullMode cull_ = pipeline::CullMode::None;
  bool stopped_ = false;
};

}  // namespace pipette::shader_test
