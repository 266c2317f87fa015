// Helpers shared by the frontend tests: compiling a string, reading example shaders, and
// finding diagnostics.
#pragma once
#include <fstream>
#include <sstream>
#include <string>

#include "frontend/glsl_compiler.hpp"
#include "frontend/glsl_tokens.hpp"
#include "frontend/shader_lowering.hpp"

namespace pipette::frontend::test {

inline CompiledShader compile(const std::string& text, ShaderStage stage, const std::string& path = "",
                              CompileOptions options = {}) {
  std::string name = !path.empty() ? path : stage == ShaderStage::Vertex ? "test.vert" : "test.frag";
  return compileShader({name, text, stage}, options);
}
inline CompiledShader compileVs(const std::string& text, const std::string& path = "") {
  return compile(text, ShaderStage::Vertex, path);
}
inline CompiledShader compileFs(const std::string& text, const std::string& path = "") {
  return compile(text, ShaderStage::Fragment, path);
}

inline std::string readSourceFile(const std::string& relative) {
  std::ifstream in(std::string(PIPETTE_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CompiledShader compileFile(const std::string& relative, CompileOptions options = {}) {
  ShaderStage stage = stageFromPath(relative).value_or(ShaderStage::Vertex);
  return compileShader({relative, readSourceFile(relative), stage}, options);
}

// `text` as glslang gets it after one token pass's insertions (roundFloatLiterals,
// scopeDoWhileBodies, ...) are applied.
template <class Pass>
std::string withInsertions(const std::string& text, Pass pass) {
  LoweringPlan plan;
  plan.insertions = pass(tokenizeGlsl(text));
  return textForGlslang(plan, text);
}

inline std::string allDiagnostics(const CompiledShader& s) { return formatDiagnostics(s.diagnostics); }

inline const Diagnostic* firstError(const std::vector<Diagnostic>& ds) {
  for (const Diagnostic& d : ds)
    if (d.severity == Severity::Error) return &d;
  return nullptr;
}

}  // namespace pipette::frontend::test
