// Turning glslang's info log ("ERROR: file:7: '=' :  cannot convert from ...") into Diagnostics
// with a column (glslang prints none: the token it names is located on the line) and with
// glslang's type phrases ("3-component vector of float") spelled as GLSL types ("vec3").
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/source_text.hpp"

namespace pipette::frontend {

struct GlslangLogContext {
  std::string path;            // the name the student's string was given
  const SourceText* source = nullptr;
  bool versionForced = false;  // drop "deprecated in version 130" warnings we caused
};

std::vector<Diagnostic> parseGlslangLog(std::string_view log, const GlslangLogContext& context);

// "' const 3-component vector of float'" -> "'vec3'"; used on every quoted type in a message.
std::string prettifyGlslangMessage(std::string_view message);

}  // namespace pipette::frontend
