// What the frontend compiles: one GLSL file's text, the path diagnostics name, and its stage.
// Also the mapping from file extensions and command-line words to stages.
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace pipette::frontend {

enum class ShaderStage { Vertex, Fragment };

struct ShaderSource {
  std::string path;  // as the student named it; appears in every diagnostic and in OpSource
  std::string text;  // raw file bytes (BOM, CR/LF endings and all)
  ShaderStage stage = ShaderStage::Vertex;
};

// "vertex" / "fragment".
const char* stageName(ShaderStage stage);

// .vert .vs .vsh -> Vertex; .frag .fs .fsh -> Fragment; anything else (.glsl) -> nullopt.
std::optional<ShaderStage> stageFromPath(std::string_view path);

// "vert", "vertex", "vs" / "frag", "fragment", "fs".
std::optional<ShaderStage> stageFromName(std::string_view name);

}  // namespace pipette::frontend
