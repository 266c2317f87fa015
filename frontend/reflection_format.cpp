// formatReflection: the `pipette compile --reflect` listing, one line per input, output,
// uniform and sampler, in the vocabulary of GLSL (locations, offsets, strides, bindings).
#include <string>

#include "frontend/reflection.hpp"

namespace pipette::frontend {

namespace {

std::string nameWithDisplay(const std::string& name, const std::string& display) {
  return display == name || display.empty() ? name : display + " (as " + name + ")";
}

std::string formatStageVariable(const StageVariable& v) {
  std::string s = "  " + v.typeName + " " + nameWithDisplay(v.name, v.displayName);
  if (!v.builtIn.empty()) s += "  built-in " + v.builtIn;
  if (v.location >= 0) {
    s += "  location " + std::to_string(v.location);
    if (v.component) s += " component " + std::to_string(v.component);
    if (v.locationCount > 1) s += " (" + std::to_string(v.locationCount) + " locations)";
    if (v.explicitLocation) s += " explicit";
  }
  if (v.interpolation != Interpolation::Smooth) s += std::string("  ") + interpolationName(v.interpolation);
  if (v.centroid) s += "  centroid";
  if (v.sample) s += "  sample";
  if (!v.used) s += "  (unused)";
  return s + "\n";
}

std::string formatUniform(const UniformVariable& u) {
  std::string s = "    " + u.typeName + " " + nameWithDisplay(u.name, u.displayName);
  if (u.arraySize) s += "[" + std::to_string(u.arraySize) + "]";
  s += "  offset " + std::to_string(u.offset) + " size " + std::to_string(u.size);
  if (u.arrayStride) s += " array-stride " + std::to_string(u.arrayStride);
  if (u.matrixStride) s += " matrix-stride " + std::to_string(u.matrixStride) + (u.rowMajor ? " row-major" : "");
  if (!u.used) s += "  (unused)";
  return s + "\n";
}

}  // namespace

std::string formatReflection(const Reflection& r) {
  std::string s = std::string(stageName(r.stage)) + " shader, entry point '" + r.entryPoint + "'";
  if (!r.sourceFile.empty()) s += ", source " + r.sourceFile;
  s += "\n";
  if (r.stage == ShaderStage::Fragment)
    s += std::string("gl_FragCoord origin: ") + (r.originUpperLeft ? "upper left" : "lower left") + "\n";
  s += "inputs:\n";
  for (const StageVariable& v : r.inputs) s += formatStageVariable(v);
  s += "outputs:\n";
  for (const StageVariable& v : r.outputs) s += formatStageVariable(v);
  if (!r.builtInsUsed.empty()) {
    s += "built-ins used:";
    for (const std::string& b : r.builtInsUsed) s += " " + b;
    s += "\n";
  }
  for (const UniformBlock& b : r.blocks) {
    s += std::string(b.storageBuffer ? "buffer block " : "uniform block ") + b.name;
    if (!b.instanceName.empty()) s += " " + b.instanceName;
    s += "  set " + std::to_string(b.set) + " binding " + std::to_string(b.binding) + " size " +
         std::to_string(b.size) + "\n";
    for (const UniformVariable& u : r.uniforms)
      if (u.blockName == b.name && u.set == b.set && u.binding == b.binding) s += formatUniform(u);
  }
  for (const SamplerBinding& t : r.samplers) {
    s += "sampler " + t.typeName + " " + nameWithDisplay(t.name, t.displayName) + "  set " + std::to_string(t.set) +
         " binding " + std::to_string(t.binding) + (t.used ? "" : "  (unused)") + "\n";
  }
  return s;
}

}  // namespace pipette::frontend
