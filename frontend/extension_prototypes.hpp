// Built-in functions an `#extension` brings to an earlier #version than glslang 12 offers them at
// (Mesa offers them from the version each extension requires): their prototypes, for the
// as-written parse. The lowered parse (330 or later) gets them from glslang itself.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "frontend/shader_source.hpp"
#include "frontend/source_insertion.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

// Prototypes, one per line, of the functions of every extension the text enables
// (`#extension NAME : enable|require|warn`) that glslang does not declare at the text's
// version; empty when there are none. Desktop GLSL only.
std::string extensionPrototypes(const VersionDirective& version, ShaderStage stage, std::string_view text);

// The lowest version at which glslang declares the functions of every extension of the table the
// text enables (0 when none): the lowered parse must be at least at it.
int loweringVersionForExtensions(const VersionDirective& version, ShaderStage stage, std::string_view text);

// `//` before each #extension line of an extension of the table that glslang does not know
// (GL_MESA_shader_integer_functions), for both parses: glslang would refuse the line.
std::vector<SourceInsertion> hideUnknownExtensionLines(const VersionDirective& version, ShaderStage stage,
                                                       std::string_view text);

}  // namespace pipette::frontend
