// The uniform blocks of one compiled shader stage (its gl_DefaultUniformBlock and any named
// uniform blocks), filled by name: first pipette's built-in values, then the user's settings.
// It remembers what was filled so that the uniforms nothing fed can be reported.
#pragma once
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/glsl_compiler.hpp"
#include "frontend/uniform_data.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/scene/scene.hpp"
#include "pipeline/scene/uniform_feeder.hpp"

namespace pipette::pipeline {

class StageUniforms {
 public:
  explicit StageUniforms(const frontend::CompiledShader& shader);

  const frontend::CompiledShader& shader() const { return *shader_; }
  void feedBuiltins(const FrameUniforms& frame);
  bool has(const std::string& name) const;
  // Sets `setting` in the block that declares it; false with a message when the values do
  // not fit (count, or a fraction for an int).
  bool apply(const UniformSetting& setting, std::string& error);
  std::vector<std::string> names() const;  // display names, block by block
  std::vector<UniformBinding> bindings() const;
  // A warning for each declared uniform neither fed nor set, skipping names in `reported`
  // (a uniform declared in both stages is reported once) and adding the ones it reports.
  void reportUnfed(std::vector<frontend::Diagnostic>& diagnostics, std::set<std::string>& reported) const;
  // A warning for each sampler the code uses that has no texture (display names, array
  // elements as "tex[1]", in `bound`): every lookup then reads (0, 0, 0, 1).
  void reportSamplers(std::vector<frontend::Diagnostic>& diagnostics, std::set<std::string>& reported,
                      const std::set<std::string>& bound) const;

 private:
  struct Block {
    frontend::UniformData data;
    std::vector<frontend::UniformVariable> leaves;
  };
  const frontend::UniformVariable* findLeaf(const std::string& name, Block** block);
  frontend::Diagnostic declarationWarning(const std::string& displayName, std::string message) const;

  const frontend::CompiledShader* shader_;
  std::vector<Block> blocks_;
  std::set<std::string> fed_, set_;
  std::map<std::string, std::string> wrongType_;  // display name -> the type pipette feeds
};

// Applies `setting` to every stage that declares the name. Invalid (with an error pushed,
// pointing at the setting: its scene-file line or --set argument) when the values do not fit.
enum class SettingResult { Applied, NotDeclared, Invalid };
SettingResult applyUniformSetting(const UniformSetting& setting, std::span<StageUniforms* const> stages,
                                  std::vector<frontend::Diagnostic>& diagnostics);

// The error for a setting no stage declares: the uniforms the shaders have, and the closest.
frontend::Diagnostic undeclaredUniformError(const UniformSetting& setting, std::span<StageUniforms* const> stages);

}  // namespace pipette::pipeline
