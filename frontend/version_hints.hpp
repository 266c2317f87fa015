// What the student's #version lacks that another version has: for an error about a feature,
// keyword or built-in function, the GLSL version that brings it ("switch needs GLSL 1.30"), so
// that a message says what to change rather than only what is wrong.
#pragma once
#include <string>
#include <string_view>

#include "frontend/shader_source.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

// For glslang's "'feature' : not supported for this version or the enabled extensions": the
// feature as a student would name it and the versions that brought it, e.g. "the '%' operator
// came with GLSL 1.30 (GLSL ES 3.00); this shader is GLSL 1.10 (write mod(a, b))". Empty if
// unknown.
std::string featureHint(std::string_view glslangFeature, const VersionDirective& version, ShaderStage stage);

// For a word glslang took as a name or a reserved word: "'flat' is a keyword from GLSL 1.30 on".
std::string keywordHint(std::string_view word, const VersionDirective& version);

// For a call of a function that this version does not have: the first later version of the same
// kind (desktop or ES) that does, "'texture' came with GLSL 1.30"; empty if none.
std::string laterFunctionHint(std::string_view name, const VersionDirective& version, ShaderStage stage);

// For a conversion error in a dialect without implicit conversions (GLSL 1.10, GLSL ES), with
// the integer literal to write as a float when there is one.
std::string conversionHint(const VersionDirective& version, std::string_view literal = {});

}  // namespace pipette::frontend
