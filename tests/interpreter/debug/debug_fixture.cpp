// Test support: GLSL -> unoptimized SPIR-V -> Module with its debug side table.
#include "tests/interpreter/debug/debug_fixture.hpp"

#include <gtest/gtest.h>

namespace pipette::test {

DebugProgram compileForDebug(const std::string& source, frontend::ShaderStage stage, const std::string& path) {
  DebugProgram p;
  frontend::CompileOptions options;
  options.optimize = false;
  p.compiled = frontend::compileShader({path, source, stage}, options);
  EXPECT_TRUE(p.compiled.ok) << frontend::formatDiagnostics(p.compiled.diagnostics);
  if (!p.compiled.ok) return p;
  interp::DecodeResult r = interp::decodeModule(p.compiled.spirv);
  EXPECT_FALSE(r.error) << (r.error ? r.error->message : "");
  p.module = r.module;
  return p;
}

std::vector<const interp::debug::Variable*> variablesNamed(const interp::debug::DebugInfo& info,
                                                           std::string_view name) {
  std::vector<const interp::debug::Variable*> found;
  for (const interp::debug::Variable& v : info.variables)
    if (v.name == name) found.push_back(&v);
  return found;
}

uint32_t lineNumber(const interp::Module& m, uint32_t lineIndex) {
  return lineIndex < m.lines.size() ? m.lines[lineIndex].line : 0;
}

}  // namespace pipette::test
