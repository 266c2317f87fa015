// Test support for the debugger's engine side: GLSL compiled by the frontend unoptimized (as a
// debug session compiles it) and decoded, and small look-ups into its debug side table.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/glsl_compiler.hpp"
#include "interpreter/debug/debug_info.hpp"
#include "interpreter/module.hpp"

namespace pipette::test {

struct DebugProgram {
  frontend::CompiledShader compiled;
  std::shared_ptr<const interp::Module> module;
  const interp::debug::DebugInfo& info() const { return *module->debugInfo; }
};

// Compiles and decodes; a failure is a test failure (and a null module).
DebugProgram compileForDebug(const std::string& source,
                             frontend::ShaderStage stage = frontend::ShaderStage::Fragment,
                             const std::string& path = "t.frag");

// The variables called `name`, in the side table's order.
std::vector<const interp::debug::Variable*> variablesNamed(const interp::debug::DebugInfo& info,
                                                           std::string_view name);
// The source line number (1-based) of a Module::lines index.
uint32_t lineNumber(const interp::Module& m, uint32_t lineIndex);

}  // namespace pipette::test
