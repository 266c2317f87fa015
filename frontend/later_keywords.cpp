// The table of later keywords (GLSL 4.60 section 3.6, and the keyword lists of each earlier
// specification), and its lookup.
#include "frontend/later_keywords.hpp"

namespace pipette::frontend {

namespace {

constexpr LaterKeyword kLaterKeywords[] = {
    {120, false, "mat2x2"}, {120, false, "mat2x3"}, {120, false, "mat2x4"}, {120, false, "mat3x2"},
    {120, false, "mat3x3"}, {120, false, "mat3x4"}, {120, false, "mat4x2"}, {120, false, "mat4x3"},
    {120, false, "mat4x4"}, {120, true, "centroid"}, {120, false, "invariant"}, {130, true, "uint"},
    {130, true, "uvec2"}, {130, true, "uvec3"}, {130, true, "uvec4"}, {130, true, "switch"}, {130, true, "case"},
    {130, true, "flat"}, {130, true, "smooth"}, {130, false, "noperspective"}, {130, false, "lowp"},
    {130, false, "mediump"}, {130, false, "highp"}, {130, false, "precision"}, {130, true, "sampler2DArray"},
    {130, true, "samplerCubeShadow"}, {130, true, "sampler2DArrayShadow"}, {130, false, "sampler1DArray"},
    {130, true, "isampler2D"}, {130, true, "isampler3D"}, {130, true, "isamplerCube"}, {130, true, "usampler2D"},
    {130, true, "usampler3D"}, {130, true, "usamplerCube"}, {140, true, "layout"}, {140, false, "samplerBuffer"},
    {140, false, "sampler2DRect"}, {150, true, "sampler2DMS"}, {430, true, "buffer"}, {430, true, "shared"},
    {420, true, "coherent"}, {420, true, "restrict"}, {420, true, "readonly"}, {420, true, "writeonly"},
    {420, true, "atomic_uint"}, {420, true, "image2D"}, {400, true, "sample"}, {400, false, "patch"},
    {400, false, "subroutine"}, {400, false, "double"}, {400, false, "dvec2"}, {400, false, "dvec3"},
    {400, false, "dvec4"}};

}  // namespace

std::span<const LaterKeyword> laterKeywords() { return kLaterKeywords; }

const LaterKeyword* findLaterKeyword(std::string_view word) {
  for (const LaterKeyword& k : kLaterKeywords)
    if (k.word == word) return &k;
  return nullptr;
}

}  // namespace pipette::frontend
