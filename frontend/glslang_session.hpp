// One glslang compile of one stage through the C++ API. For SPIR-V: parse (with the lowering
// plan's forced version and preamble, Vulkan-relaxed rules, auto-mapped locations and
// bindings), link, map I/O, and generate SPIR-V with OpLine debug info. For OpenGL: parse only,
// under the rules of the shader's own #version and profile, as an OpenGL driver would.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "frontend/ast_facts.hpp"
#include "frontend/diagnostic.hpp"
#include "frontend/shader_lowering.hpp"
#include "frontend/shader_source.hpp"
#include "frontend/source_text.hpp"

namespace glslang {
class TShader;
class TProgram;
class TIntermediate;
}  // namespace glslang

namespace pipette::frontend {

// glslang::InitializeProcess, exactly once per process, from any thread.
void initializeGlslangOnce();

enum class GlslangTarget {
  OpenGl,  // glslang's OpenGL (no SPIR-V) rules: the shader's own version, compatibility built-ins
  Spirv,   // Vulkan-relaxed rules for SPIR-V generation, after lowering
};

class GlslangSession {
 public:
  GlslangSession(const ShaderSource& source, const SourceText& text, const LoweringPlan& plan, bool debugInfo,
                 GlslangTarget target = GlslangTarget::Spirv);
  ~GlslangSession();

  bool parse(std::vector<Diagnostic>& diagnostics);
  AstFacts astFacts() const;  // after a successful parse
  const glslang::TIntermediate* intermediate() const;  // the parsed tree; nullptr before parse()
  bool link(std::vector<Diagnostic>& diagnostics);  // Spirv only, as is generateSpirv
  bool generateSpirv(std::vector<uint32_t>& words, std::vector<Diagnostic>& diagnostics);
  int version() const;        // the version glslang compiled at
  bool es() const;

 private:
  void addLog(const char* log, std::vector<Diagnostic>& diagnostics) const;

  std::string path_;
  const SourceText& text_;
  const LoweringPlan& plan_;
  bool debugInfo_;
  GlslangTarget target_;
  int stage_;  // EShLanguage
  std::string compiledText_;
  const char* string_ = nullptr;
  int length_ = 0;
  const char* name_ = nullptr;
  std::unique_ptr<glslang::TShader> shader_;
  std::unique_ptr<glslang::TProgram> program_;
};

}  // namespace pipette::frontend
