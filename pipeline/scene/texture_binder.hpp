// Binding textures to samplers by name for `pipette render`: each stage's declared samplers
// (from reflection) are matched with the TextureSpecs that name them, the images are loaded
// once per source, sampler kind and options, and the DrawCall's ImageBindings come out.
#pragma once
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/glsl_compiler.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/scene/scene.hpp"
#include "pipeline/texture.hpp"

namespace pipette::pipeline {

// The texture kind a declaration needs: sampler2D -> 2D floats, isampler3D -> 3D ints, ...
SamplerKind samplerKindOf(const frontend::SamplerBinding& sampler);

// True when `specName` names the sampler ("uTex") or one of its elements ("uTex[2]", with
// the element in *element).
bool specNamesSampler(const std::string& specName, const frontend::SamplerBinding& sampler, uint32_t* element);

class TextureBinder {
 public:
  // The bindings for one stage: for every used sampler (and array element) the LAST spec
  // that names it. Bound display names go into `bound`; an image that cannot be loaded is an
  // error diagnostic pointing at the spec (its scene-file line or command-line argument).
  std::vector<ImageBinding> bind(const frontend::CompiledShader& shader, std::span<const TextureSpec> specs,
                                 std::vector<frontend::Diagnostic>& diagnostics, std::set<std::string>& bound);
  size_t textureCount() const { return cache_.size(); }

 private:
  const Texture* load(const TextureSpec& spec, const SamplerKind& kind, std::vector<frontend::Diagnostic>& diagnostics);

  std::map<std::string, std::unique_ptr<Texture>> cache_;  // by source, kind and options
  std::set<std::string> failed_;                           // reported once
};

// The error for a (non-positional) spec that no stage of the program declares: the samplers
// the shaders have, and the closest name.
frontend::Diagnostic undeclaredSamplerError(const TextureSpec& spec, std::span<const frontend::CompiledShader* const> stages);

}  // namespace pipette::pipeline
