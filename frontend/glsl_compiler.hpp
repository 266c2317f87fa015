// The frontend's entry point: GLSL text in, validated SPIR-V words + diagnostics + reflection
// out. Every dialect students write (110...460, 100/300 es/310 es, legacy built-ins) is judged by
// the rules of its own #version (as_written_check.hpp), then lowered (shader_lowering.hpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/reflection.hpp"
#include "frontend/shader_source.hpp"

namespace pipette::frontend {

struct CompileOptions {
  bool optimize = false;   // run spirv-opt's performance passes (render mode); validated after
  bool debugInfo = true;   // OpLine per statement and OpSource with the file's text
};

struct CompiledShader {
  bool ok = false;
  ShaderStage stage = ShaderStage::Vertex;
  std::string path;
  std::vector<uint32_t> spirv;
  std::vector<Diagnostic> diagnostics;   // errors, warnings and notes, in source order
  Reflection reflection;
  std::string sourceText;                // the text as compiled: no BOM, LF line endings
  std::vector<std::string> legacyNames;  // gl_ names (and functions) lowered for this shader
  int glslVersion = 0;                   // the version glslang compiled at (after any forcing)
  bool es = false;
  SourceMap sourceMap;                   // the compiled text's lines -> the student's (ShaderSource)
};

// Thread-safe; runs glslang on a thread with a large stack. Never throws for bad input.
CompiledShader compileShader(const ShaderSource& source, const CompileOptions& options = {});

}  // namespace pipette::frontend
