// The as-written parse and the places where its verdict is adjusted to Mesa's. Each adjustment
// names the case; the corpus in tests/frontend/corpus runs the same shaders through Mesa.
#include "frontend/as_written_check.hpp"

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

}  // namespace

std::vector<Diagnostic> checkAsWritten(const ShaderSource& source, const SourceText& text,
                                       const VersionDirective& version, std::span<const SourceInsertion> corrections) {
  LoweringPlan plan;  // nothing forced: glslang reads the #version line itself
  if (!version.present) plan.version = version.es ? 100 : 110;
  plan.es = version.es;
  plan.preamble = preambleFor(version, source.stage);
  plan.insertions.assign(corrections.begin(), corrections.end());
  std::vector<Diagnostic> diagnostics;
  // With the unfolded-const retries: glslang stops at its first error, so a const it cannot fold
  // would hide whatever comes after it.
  parseShader(source, text, plan, false, GlslangTarget::OpenGl, diagnostics);
  return diagnostics;
}

}  // namespace pipette::frontend
