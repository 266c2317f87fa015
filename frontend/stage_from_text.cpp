// Words only one stage may use (GLSL 4.60 sections 7.1 and 8.14; GLSL 1.10's `attribute`
// and ftransform); `varying`, `in` and `out` are in both stages and say nothing.
#include "frontend/stage_from_text.hpp"

#include <algorithm>
#include <array>

#include "frontend/glsl_tokens.hpp"

namespace pipette::frontend {

std::optional<ShaderStage> stageFromText(std::string_view text) {
  static constexpr std::array<std::string_view, 12> kFragment = {
      "gl_FragColor", "gl_FragData", "gl_FragCoord", "gl_FrontFacing", "gl_PointCoord", "gl_FragDepth",
      "discard",      "dFdx",        "dFdy",         "fwidth",         "mainImage",     "gl_SampleID"};
  static constexpr std::array<std::string_view, 8> kVertex = {"gl_Position", "gl_Vertex",     "gl_VertexID",
                                                              "gl_InstanceID", "attribute",   "ftransform",
                                                              "gl_PointSize",  "gl_ClipVertex"};
  bool fragment = false, vertex = false;
  for (const GlslToken& t : tokenizeGlsl(text)) {
    if (t.kind != GlslToken::Kind::Identifier) continue;
    fragment = fragment || std::find(kFragment.begin(), kFragment.end(), t.text) != kFragment.end();
    vertex = vertex || std::find(kVertex.begin(), kVertex.end(), t.text) != kVertex.end();
  }
  if (fragment == vertex) return std::nullopt;
  return fragment ? ShaderStage::Fragment : ShaderStage::Vertex;
}

}  // namespace pipette::frontend
