// The as-written parse and the places where its verdict is adjusted to Mesa's. Each adjustment
// names the case; the corpus in tests/frontend/corpus runs the same shaders through Mesa.
#include "frontend/as_written_check.hpp"

#include "frontend/glsl_tokens.hpp"
#include "frontend/glslang_session.hpp"
#include "frontend/unfolded_constants.hpp"

namespace pipette::frontend {

namespace {

// What glslang's OpenGL rules need to agree with Mesa, before the student's first line.
std::string preambleFor(const VersionDirective& version, ShaderStage stage) {
  std::string preamble;
  // GLSL 1.10 and 1.20 give vertex shaders texture2DLod() and the other *Lod lookups (1.20
  // section 8.7); glslang 12 offers them only with GL_ARB_shader_texture_lod, which is what a
  // fragment shader needs for them.
  if (!version.es && version.number < 130 && stage == ShaderStage::Vertex)
    preamble += "#extension GL_ARB_shader_texture_lod : enable\n";
  return preamble;
}

// GLSL 1.20 brought float suffixes (1.0f); Mesa takes them in 1.10 with a warning, and glslang
// refuses them. Pipette follows Mesa: the suffixes are left out of the text glslang reads, and
// the first one gets a warning, since stricter drivers refuse it.
void dropFloatSuffixes(const SourceText& text, const std::string& path, std::vector<SourceInsertion>& corrections,
                       std::vector<Diagnostic>& warnings) {
  int count = 0;
  size_t first = 0;
  for (const GlslToken& t : tokenizeGlsl(text.text())) {
    bool suffixed = t.kind == GlslToken::Kind::Number && (t.text.ends_with("f") || t.text.ends_with("F")) &&
                    !t.text.starts_with("0x") && !t.text.starts_with("0X") && t.text.find_first_of(".eE") != std::string_view::npos;
    if (!suffixed) continue;
    corrections.push_back({t.offset + t.text.size() - 1, "", 1});
    if (count++ == 0) first = t.offset;
  }
  if (count == 0) return;
  SourcePosition p = text.positionOf(first);
  warnings.push_back({Severity::Warning, path, p.line, p.column,
                      "float suffixes like 'f' came with GLSL 1.20; Mesa accepts them in GLSL 1.10, stricter drivers "
                      "do not (write 1.0, not 1.0f)" + (count > 1 ? " (" + std::to_string(count - 1) + " more below)" : std::string()),
                      std::string(text.line(p.line))});
}

}  // namespace

std::vector<Diagnostic> checkAsWritten(const ShaderSource& source, const SourceText& text,
                                       const VersionDirective& version, std::span<const SourceInsertion> corrections) {
  LoweringPlan plan;  // nothing forced: glslang reads the #version line itself
  if (!version.present) plan.version = version.number, plan.compatibility = version.profile == "compatibility";
  plan.es = version.es;
  // A version a wrapper names for a text without #version is forced: glslang takes a default
  // version of 3.00 es only as GLSL ES 1.00's missing #version line, and refuses it.
  plan.forceVersion = !version.present && version.number != 110 && version.number != 100;
  plan.preamble = preambleFor(version, source.stage);
  plan.insertions.assign(corrections.begin(), corrections.end());
  std::vector<Diagnostic> diagnostics;
  if (!version.es && version.number < 120) dropFloatSuffixes(text, source.path, plan.insertions, diagnostics);
  // With the unfolded-const retries: glslang stops at its first error, so a const it cannot fold
  // would hide whatever comes after it.
  parseShader(source, text, plan, false, GlslangTarget::OpenGl, diagnostics);
  return diagnostics;
}

}  // namespace pipette::frontend
