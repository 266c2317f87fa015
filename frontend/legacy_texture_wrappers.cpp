// The overloads follow GLSL 1.20 section 8.7: texture<D>[Proj][Lod] and shadow<D>[Proj][Lod],
// with the optional bias on the non-Lod forms; shadow results are vec4(r, r, r, 1), or spread
// by the depth mode passed as a last argument (shadow_depth_mode.hpp).
#include "frontend/legacy_texture_wrappers.hpp"

#include <vector>

#include "frontend/shadow_depth_mode.hpp"

namespace pipette::frontend {

namespace {

struct LookupShape {
  std::string sampler;                  // "sampler2D", "sampler1DShadow"
  std::vector<std::string> coordinates; // accepted coordinate types
  std::string core;                     // texture, textureProj, textureLod, textureProjLod
  bool lod = false;
  bool shadow = false;
};

bool parseName(std::string_view name, LookupShape& shape) {
  bool shadow = name.starts_with("shadow");
  std::string_view rest = name.substr(shadow ? 6 : 7);  // after "shadow" / "texture"
  std::string dim;
  for (std::string_view d : {"Cube", "1D", "2D", "3D"})
    if (rest.starts_with(d)) dim = std::string(d);
  if (dim.empty() || (!name.starts_with("texture") && !shadow) || (shadow && (dim == "3D" || dim == "Cube"))) return false;
  rest.remove_prefix(dim.size());
  bool proj = rest.starts_with("Proj");
  if (proj) rest.remove_prefix(4);
  shape.lod = rest == "Lod";
  if (!rest.empty() && !shape.lod) return false;
  if (proj && dim == "Cube") return false;
  shape.shadow = shadow;
  shape.sampler = "sampler" + dim + (shadow ? "Shadow" : "");
  shape.core = std::string("texture") + (proj ? "Proj" : "") + (shape.lod ? "Lod" : "");
  if (shadow) shape.coordinates = {proj ? "vec4" : "vec3"};
  else if (dim == "1D") shape.coordinates = proj ? std::vector<std::string>{"vec2", "vec4"} : std::vector<std::string>{"float"};
  else if (dim == "2D") shape.coordinates = proj ? std::vector<std::string>{"vec3", "vec4"} : std::vector<std::string>{"vec2"};
  else shape.coordinates = {proj ? "vec4" : "vec3"};
  return true;
}

}  // namespace

std::string legacyTextureWrappers(std::string_view name, bool depthModeArgument) {
  LookupShape shape;
  if (!parseName(name, shape)) return {};
  depthModeArgument = depthModeArgument && shape.shadow;
  std::string out;
  std::string result = depthModeArgument ? depthModeResult("r", "mode") : shape.shadow ? "vec4(vec3(r), 1.0)" : "r";
  std::string modeParameter = depthModeArgument ? ", highp int mode" : "";
  std::string resultType = shape.shadow ? "highp float" : "highp vec4";
  for (const std::string& coord : shape.coordinates) {
    std::vector<std::string> extras = shape.lod ? std::vector<std::string>{", highp float lod"}
                                                : std::vector<std::string>{"", ", highp float bias"};
    for (const std::string& extra : extras) {
      std::string extraArg = extra.empty() ? "" : shape.lod ? ", lod" : ", bias";
      out += "highp vec4 pipette_" + std::string(name) + "(highp " + shape.sampler + " s, highp " + coord + " p" +
             extra + modeParameter + ") { " + resultType + " r = " + shape.core + "(s, p" + extraArg + "); return " + result + "; }\n";
    }
  }
  return out;
}

}  // namespace pipette::frontend
