// Counting what a stage uses against real GPUs' limits (implementation_limits.hpp). Varyings
// cost their own components: GLSL's packing rules let drivers put a vec3 and a float into one
// vec4 slot (Mesa does; piglit's varying-packing tests rely on it), so rounding each varying up
// to a vec4 would refuse what every driver accepts; uniforms in the default
// block cost their components (a mat4 16); samplers one unit each element.
#include "frontend/implementation_limits.hpp"

#include <algorithm>
#include <string>

namespace pipette::frontend {
namespace {

int varyingComponents(const Reflection& r, ShaderStage stage) {
  const std::vector<StageVariable>& interface = stage == ShaderStage::Fragment ? r.inputs : r.outputs;
  int components = 0;
  for (const StageVariable& v : interface)
    if (v.builtIn.empty() && v.location >= 0) components += v.componentCount * std::max(v.locationCount, 1);
  return components;
}

int defaultBlockComponents(const Reflection& r) {
  int components = 0;
  for (const UniformVariable& u : r.uniforms)
    if (u.blockName == "gl_DefaultUniformBlock") components += u.componentCount * u.columns * std::max(u.arraySize, 1);
  return components;
}

int samplerUnits(const Reflection& r) {
  int units = 0;
  for (const SamplerBinding& s : r.samplers) units += std::max(s.arraySize, 1);
  return units;
}

void check(std::vector<Diagnostic>& out, const std::string& path, const ImplementationLimit& limit, int used,
           const std::string& what) {
  if (used <= limit.guaranteed) return;
  Diagnostic d;
  d.file = path;
  const std::string counts = "the shader uses " + std::to_string(used) + " " + what + "; ";
  if (used > limit.largestGpu) {
    d.severity = Severity::Error;
    d.message = counts + "no desktop GPU offers more than " + std::to_string(limit.largestGpu) + " (" + limit.name + ")";
  } else {
    d.severity = Severity::Warning;
    d.message = counts + "OpenGL guarantees only " + std::to_string(limit.guaranteed) + " (" + limit.name +
                "), so it fails on GPUs at that limit";
  }
  out.push_back(d);
}

}  // namespace

std::vector<Diagnostic> checkImplementationLimits(const Reflection& reflection, ShaderStage stage, const std::string& path) {
  std::vector<Diagnostic> out;
  check(out, path, kVaryingComponents, varyingComponents(reflection, stage),
        "varying components");
  check(out, path, kUniformComponents, defaultBlockComponents(reflection), "uniform components outside uniform blocks");
  check(out, path, kTextureUnits, samplerUnits(reflection), "texture units (samplers)");
  return out;
}

}  // namespace pipette::frontend
