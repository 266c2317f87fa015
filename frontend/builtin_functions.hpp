// The built-in functions of one GLSL version, profile and stage, read from the prototypes glslang
// itself declares for them, so that a message can say whether a name is a function there at all
// (`ftransform` in 3.30 core is not) and which overloads it has.
#pragma once
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/shader_source.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

class BuiltInFunctions {
 public:
  // `profile` overrides the directive's ("compatibility" to ask what that profile would add).
  BuiltInFunctions(const VersionDirective& version, ShaderStage stage, std::string_view profile = {});

  bool has(std::string_view name) const { return overloads_.count(std::string(name)) > 0; }
  // "float dot(vec3, vec3)", in glslang's order; empty for an unknown name.
  const std::vector<std::string>& overloads(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, std::vector<std::string>> overloads_;
};

}  // namespace pipette::frontend
