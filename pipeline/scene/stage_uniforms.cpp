// Uniform blocks per stage. GL gives each linked program one set of uniforms; Vulkan-style
// SPIR-V gives each stage its own gl_DefaultUniformBlock with its own layout, so a name
// declared in both stages is written into both blocks.
#include "pipeline/scene/stage_uniforms.hpp"

#include <algorithm>
#include <cmath>

#include "frontend/closest_name.hpp"
#include "frontend/shadow_depth_mode.hpp"
#include "frontend/source_text.hpp"

namespace pipette::pipeline {

namespace fe = pipette::frontend;

StageUniforms::StageUniforms(const fe::CompiledShader& shader) : shader_(&shader) {
  for (const fe::UniformBlock& b : shader.reflection.blocks) {
    if (b.storageBuffer) continue;
    Block block{fe::UniformData(shader.reflection, b.name), {}};
    for (const fe::UniformVariable& u : shader.reflection.uniforms)
      if (u.blockName == b.name && u.set == b.set && u.binding == b.binding) block.leaves.push_back(u);
    blocks_.push_back(std::move(block));
  }
}

void StageUniforms::feedBuiltins(const FrameUniforms& frame) {
  for (Block& b : blocks_) {
    FeedReport report = feedUniforms(b.data, b.leaves, frame);
    fed_.insert(report.fed.begin(), report.fed.end());
    for (const FeedReport::Mismatch& m : report.wrongType) wrongType_[m.uniform->displayName] = m.expected;
  }
}

namespace {

// "lights[2].color" stays; "arr[3]" -> "arr" (an element of an array leaf).
std::string arrayBase(const std::string& name) {
  if (name.empty() || name.back() != ']') return name;
  return name.substr(0, name.rfind('['));
}

}  // namespace

const fe::UniformVariable* StageUniforms::findLeaf(const std::string& name, Block** block) {
  for (const std::string& n : {name, arrayBase(name)})
    for (Block& b : blocks_)
      for (const fe::UniformVariable& u : b.leaves)
        if (u.name == n || u.displayName == n) return *block = &b, &u;
  return nullptr;
}

bool StageUniforms::has(const std::string& name) const {
  for (const Block& b : blocks_)
    if (b.data.has(name)) return true;
  return false;
}

bool StageUniforms::apply(const UniformSetting& s, std::string& error) {
  Block* block = nullptr;
  const fe::UniformVariable* u = findLeaf(s.name, &block);
  if (!u) return error = "no uniform named '" + s.name + "'", false;
  bool ok;
  if (u->scalarKind == fe::ScalarKind::Float || u->scalarKind == fe::ScalarKind::Double) {
    std::vector<float> values(s.values.begin(), s.values.end());
    ok = block->data.set(s.name, std::span<const float>(values), &error);
  } else if (!s.allIntegers) {
    error = "'" + u->displayName + "' is " + u->typeName + ", which takes whole numbers" +
            (u->scalarKind == fe::ScalarKind::Bool ? " (or true/false)" : "");
    ok = false;
  } else {
    std::vector<int32_t> values;
    for (double v : s.values) values.push_back(int32_t(std::llround(v)));
    ok = block->data.set(s.name, std::span<const int32_t>(values), &error);
  }
  if (ok) set_.insert(u->displayName);
  return ok;
}

std::vector<std::string> StageUniforms::names() const {
  std::vector<std::string> out;
  for (const Block& b : blocks_)
    for (const fe::UniformVariable& u : b.leaves) out.push_back(u.displayName);
  return out;
}

std::vector<UniformBinding> StageUniforms::bindings() const {
  std::vector<UniformBinding> out;
  for (const Block& b : blocks_)
    out.push_back({uint32_t(b.data.set()), uint32_t(b.data.binding()), b.data.bytes()});
  return out;
}

fe::Diagnostic StageUniforms::declarationWarning(const std::string& displayName, std::string message) const {
  fe::Diagnostic d;
  d.severity = fe::Severity::Warning;
  d.file = shader_->path;
  d.message = std::move(message);
  // The first line that declares it: "uniform" and the name (its part before any . or [).
  std::string word = displayName.substr(0, displayName.find_first_of(".["));
  fe::SourceText text(shader_->sourceText);
  for (int line = 1; line <= text.lineCount() && d.line == 0; ++line) {
    std::string_view l = text.line(line);
    int column = fe::findWordColumn(l, word);
    if (column > 0 && fe::findWordColumn(l, "uniform") > 0) d.line = line, d.column = column, d.sourceLineText = l;
  }
  return d;
}

void StageUniforms::reportUnfed(std::vector<fe::Diagnostic>& diagnostics, std::set<std::string>& reported) const {
  for (const Block& b : blocks_)
    for (const fe::UniformVariable& u : b.leaves) {
      const std::string& n = u.displayName;
      // The frontend's hidden depth-mode uniforms stay 0 (luminance): render's textures are
      // colour images, whose depth mode GL ignores.
      if (u.scalarKind == fe::ScalarKind::Opaque || fe::isDepthModeUniform(u.name)) continue;
      if (fed_.count(n) || set_.count(n) || !reported.insert(n).second) continue;
      std::string type = u.typeName + (u.arraySize ? "[" + std::to_string(u.arraySize) + "]" : "");
      auto it = wrongType_.find(n);
      std::string message =
          it != wrongType_.end()
              ? "uniform '" + n + "' is declared " + type + ", but pipette render feeds '" + n + "' as " + it->second +
                    "; it stays 0 unless you set it"
              : "uniform '" + n + "' (" + type + ") is not fed by pipette render and stays 0" +
                    (u.used ? "" : " (it is declared but not used)") + "; set it with --set " + n +
                    "=... or in a scene file (`pipette render --list-uniforms` lists what is fed)";
      diagnostics.push_back(declarationWarning(n, message));
    }
}

void StageUniforms::reportSamplers(std::vector<fe::Diagnostic>& diagnostics, std::set<std::string>& reported,
                                   const std::set<std::string>& bound) const {
  for (const fe::SamplerBinding& s : shader_->reflection.samplers) {
    if (!s.used) continue;
    std::vector<std::string> unbound;
    for (int i = 0; i < std::max(1, s.arraySize); ++i) {
      std::string name = s.arraySize ? s.displayName + "[" + std::to_string(i) + "]" : s.displayName;
      if (!bound.count(name) && reported.insert(name).second) unbound.push_back(name);
    }
    if (unbound.empty()) continue;
    std::string which = unbound.size() == 1 ? "'" + unbound[0] + "'" : "'" + s.displayName + "' (" + std::to_string(unbound.size()) + " elements)";
    diagnostics.push_back(declarationWarning(
        s.displayName, "sampler " + which + " (" + s.typeName + ") has no texture, so every lookup reads (0, 0, 0, 1); bind one with --texture " +
                           unbound[0] + "=FILE.png (or checkerboard), an image after the shaders (u_tex0, iChannel0, ...), or [textures] in a scene file"));
  }
}

namespace {

fe::Diagnostic settingError(const UniformSetting& s, const std::string& message) {
  fe::Diagnostic d;
  d.severity = fe::Severity::Error;
  d.file = s.file;
  d.line = s.line;
  d.column = s.column;
  d.message = (s.file.empty() && !s.argument.empty() ? s.argument + ": " : "") + message;
  return d;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

}  // namespace

SettingResult applyUniformSetting(const UniformSetting& s, std::span<StageUniforms* const> stages,
                                  std::vector<fe::Diagnostic>& diagnostics) {
  SettingResult result = SettingResult::NotDeclared;
  for (StageUniforms* stage : stages) {
    if (!stage->has(s.name)) continue;
    std::string error;
    if (!stage->apply(s, error)) return diagnostics.push_back(settingError(s, error)), SettingResult::Invalid;
    result = SettingResult::Applied;
  }
  return result;
}

fe::Diagnostic undeclaredUniformError(const UniformSetting& s, std::span<StageUniforms* const> stages) {
  std::vector<std::string> all, files;
  for (StageUniforms* stage : stages) {
    for (const std::string& n : stage->names())
      if (std::find(all.begin(), all.end(), n) == all.end()) all.push_back(n);
    if (std::find(files.begin(), files.end(), stage->shader().path) == files.end()) files.push_back(stage->shader().path);
  }
  std::string message = "no uniform named '" + s.name + "' in " + joinNames(files);
  std::string closest = fe::closestName(s.name, all);
  if (!closest.empty()) message += "; did you mean '" + closest + "'?";
  message += " (the shaders' uniforms: " + joinNames(all) + ")";
  return settingError(s, message);
}

}  // namespace pipette::pipeline
