// TextureBinder: names -> samplers -> textures. A cached texture is keyed by everything that
// changes its texels or sampler state, so one image read by a sampler2D and a samplerCube, or
// with two filters, becomes two textures, and the same image bound twice is loaded once.
#include "pipeline/scene/texture_binder.hpp"

#include <algorithm>

#include "frontend/closest_name.hpp"
#include "pipeline/assets/image_io.hpp"

namespace pipette::pipeline {

namespace fe = pipette::frontend;

SamplerKind samplerKindOf(const fe::SamplerBinding& s) {
  SamplerKind k;
  switch (s.dimension) {
    case fe::SamplerDim::Dim1D: k.dim = interp::ImageDim::Dim1D; break;
    case fe::SamplerDim::Dim3D: k.dim = interp::ImageDim::Dim3D; break;
    case fe::SamplerDim::Cube: k.dim = interp::ImageDim::Cube; break;
    case fe::SamplerDim::Rect: k.dim = interp::ImageDim::Rect; break;
    case fe::SamplerDim::Buffer: k.dim = interp::ImageDim::Buffer; break;
    default: k.dim = interp::ImageDim::Dim2D; break;
  }
  k.arrayed = s.arrayed;
  k.shadow = s.shadow;
  k.format = s.resultKind == fe::ScalarKind::Int ? TexelFormat::Int
             : s.resultKind == fe::ScalarKind::Uint ? TexelFormat::Uint : TexelFormat::Float;
  return k;
}

bool specNamesSampler(const std::string& name, const fe::SamplerBinding& s, uint32_t* element) {
  *element = 0;
  if (name == s.displayName || name == s.name) return true;
  for (const std::string& base : {s.displayName, s.name}) {
    if (!s.arraySize || !name.starts_with(base + "[") || !name.ends_with("]")) continue;
    std::string digits = name.substr(base.size() + 1, name.size() - base.size() - 2);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit) || digits.size() > 6) continue;
    *element = uint32_t(std::stoul(digits));
    return int(*element) < s.arraySize;
  }
  return false;
}

namespace {

fe::Diagnostic specDiagnostic(const TextureSpec& spec, fe::Severity severity, const std::string& message) {
  fe::Diagnostic d;
  d.severity = severity;
  d.file = spec.file;
  d.line = spec.line;
  d.column = spec.column;
  d.message = (spec.file.empty() && !spec.argument.empty() ? spec.argument + ": " : "") + message;
  return d;
}

std::string cacheKey(const TextureSpec& spec, const SamplerKind& k) {
  const TextureOptions& o = spec.options;
  return spec.source + "|" + std::to_string(int(k.dim)) + std::to_string(k.arrayed) + std::to_string(k.shadow) +
         std::to_string(int(k.format)) + "|" + std::to_string(int(o.minFilter)) + std::to_string(int(o.magFilter)) +
         std::to_string(int(o.wrap)) + std::to_string(o.srgb) + "|" + std::to_string(o.borderColor.r) + "," +
         std::to_string(o.borderColor.g) + "," + std::to_string(o.borderColor.b) + "," + std::to_string(o.borderColor.a);
}

}  // namespace

const Texture* TextureBinder::load(const TextureSpec& spec, const SamplerKind& kind, std::vector<fe::Diagnostic>& diagnostics) {
  const std::string key = cacheKey(spec, kind);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second.get();
  if (failed_.count(key)) return nullptr;
  try {
    return (cache_[key] = loadTexture(spec.source, kind, spec.options)).get();
  } catch (const ImageIoError& e) {
    failed_.insert(key);
    diagnostics.push_back(specDiagnostic(spec, fe::Severity::Error, e.what()));
    return nullptr;
  }
}

std::vector<ImageBinding> TextureBinder::bind(const fe::CompiledShader& shader, std::span<const TextureSpec> specs,
                                              std::vector<fe::Diagnostic>& diagnostics, std::set<std::string>& bound) {
  std::vector<ImageBinding> out;
  for (const fe::SamplerBinding& s : shader.reflection.samplers) {
    // glslang gives unused samplers the binding of a used one; they are not in the module.
    if (!s.used) continue;
    const uint32_t elements = uint32_t(std::max(1, s.arraySize));
    std::vector<const TextureSpec*> chosen(elements, nullptr);
    for (const TextureSpec& spec : specs) {
      uint32_t element = 0;
      if (!specNamesSampler(spec.sampler, s, &element)) continue;
      if (spec.sampler == s.displayName || spec.sampler == s.name) std::fill(chosen.begin(), chosen.end(), &spec);
      else chosen[element] = &spec;
    }
    for (uint32_t i = 0; i < elements; ++i) {
      if (!chosen[i]) continue;
      bound.insert(s.arraySize ? s.displayName + "[" + std::to_string(i) + "]" : s.displayName);
      if (const Texture* t = load(*chosen[i], samplerKindOf(s), diagnostics))
        out.push_back({uint32_t(s.set), uint32_t(s.binding), i, t});
    }
  }
  return out;
}

fe::Diagnostic undeclaredSamplerError(const TextureSpec& spec, std::span<const fe::CompiledShader* const> stages) {
  std::vector<std::string> names;
  for (const fe::CompiledShader* stage : stages)
    for (const fe::SamplerBinding& s : stage->reflection.samplers)
      if (std::find(names.begin(), names.end(), s.displayName) == names.end()) names.push_back(s.displayName);
  std::string message = "no sampler named '" + spec.sampler + "' in the shaders";
  std::string closest = fe::closestName(spec.sampler, names);
  if (!closest.empty()) message += "; did you mean '" + closest + "'?";
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  message += " (their samplers: " + (list.empty() ? std::string("none") : list) + ")";
  return specDiagnostic(spec, fe::Severity::Error, message);
}

}  // namespace pipette::pipeline
