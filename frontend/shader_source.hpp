// What the frontend compiles: one GLSL file's text, the path diagnostics name, and its stage.
// Also the mapping from file extensions and command-line words to stages.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "frontend/source_map.hpp"

namespace pipette::frontend {

enum class ShaderStage { Vertex, Fragment };

struct ShaderSource {
  // As the student named it; appears in every diagnostic and in OpSource. A name in angle
  // brackets ("<pipette full-screen vertex shader>") is text Pipette generated: no student wrote
  // it, so it is not checked as written (glsl_compiler.hpp), only lowered.
  std::string path;
  std::string text;  // raw file bytes (BOM, CR/LF endings and all)
  ShaderStage stage = ShaderStage::Vertex;
  // The #version a text without one is written in, as "300 es" or "330 compatibility": for
  // Pipette's own wrappers (Shadertoy code is WebGL 2, GLSL ES 3.00). Empty: GLSL 1.10, or
  // GLSL ES 1.00 when the text has a precision statement (version_directive.hpp).
  std::string versionWhenAbsent = {};
  // When Pipette wrapped the student's text (a Shadertoy shader), how the lines of `text` map
  // back to the student's file; empty (the identity) otherwise. Kept with the CompiledShader.
  SourceMap sourceMap = {};

  bool generatedByPipette() const { return path.starts_with("<") && path.ends_with(">"); }
};

// "vertex" / "fragment".
const char* stageName(ShaderStage stage);

// .vert .vs .vsh -> Vertex; .frag .fs .fsh -> Fragment; anything else (.glsl) -> nullopt.
std::optional<ShaderStage> stageFromPath(std::string_view path);

// "vert", "vertex", "vs" / "frag", "fragment", "fs".
std::optional<ShaderStage> stageFromName(std::string_view name);

}  // namespace pipette::frontend
