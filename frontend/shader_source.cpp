// Stage names and the file-extension convention students use (.vert/.frag and the short forms).
#include "frontend/shader_source.hpp"

namespace pipette::frontend {

const char* stageName(ShaderStage stage) {
  return stage == ShaderStage::Vertex ? "vertex" : "fragment";
}

std::optional<ShaderStage> stageFromPath(std::string_view path) {
  size_t dot = path.rfind('.');
  size_t slash = path.find_last_of("/\\");
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return std::nullopt;
  std::string_view ext = path.substr(dot + 1);
  if (ext == "vert" || ext == "vs" || ext == "vsh") return ShaderStage::Vertex;
  if (ext == "frag" || ext == "fs" || ext == "fsh") return ShaderStage::Fragment;
  return std::nullopt;
}

std::optional<ShaderStage> stageFromName(std::string_view name) {
  if (name == "vert" || name == "vertex" || name == "vs") return ShaderStage::Vertex;
  if (name == "frag" || name == "fragment" || name == "fs") return ShaderStage::Fragment;
  return std::nullopt;
}

}  // namespace pipette::frontend
