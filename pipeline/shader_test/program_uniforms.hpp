// The uniform blocks of both stages of a linked program (the default block and uniform
// buffer blocks), set by `uniform TYPE NAME VALUES` as glUniform would (one element; `name[i]` for array elements; bools from ints or
// floats), and sampler uniforms as texture units (`uniform int tex 1`).
#pragma once
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "frontend/uniform_data.hpp"
#include "pipeline/program.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/shader_test/test_command.hpp"

namespace pipette::shader_test {

// The number of values a `uniform TYPE ...` line must give ("vec3" 3, "mat2x3" 6), or nullopt for
// a type name shader_runner does not know.
std::optional<int> uniformValueCount(const std::string& typeName);
// The error for a `uniform` line `c` whose count of values is not the type's; nullopt when it is
// (or the type is unknown, which setting it reports).
std::optional<std::string> uniformCountError(const TestCommand& c);

class ProgramUniforms {
 public:
  explicit ProgramUniforms(const pipeline::ShaderProgram& program);

  // nullopt when set; else the failure message ("cannot get location of uniform ...").
  std::optional<std::string> set(const TestCommand& command);

  // 0 = vertex, 1 = fragment: the default block (legacy uniforms live there).
  frontend::UniformData& block(int stage) { return data_[size_t(stage)].front(); }
  std::vector<pipeline::UniformBinding> bindings(int stage) const;
  // The texture unit a sampler (or sampler array element "s[2]") was set to; 0 by default.
  int samplerUnit(const std::string& name) const;

 private:
  bool isSampler(const std::string& name) const;
  bool hasUniform(const std::string& name) const;
  std::string spirvName(const std::string& name) const;

  const pipeline::ShaderProgram& program_;
  std::array<std::vector<frontend::UniformData>, 2> data_;  // per stage: default block first
  std::map<std::string, int> samplerUnits_;
};

}  // namespace pipette::shader_test
