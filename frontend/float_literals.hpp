// Float literals at float precision: GLSL 1.10 4.1.4 (and every later version) makes a literal
// without the `lf` suffix a single-precision float, but glslang 12 keeps the literal's decimal
// value as a double and folds constant expressions from it (`int(degrees(3.1415926535))` is 179
// from the double, 180 from the float 3.14159274). Each literal that a float cannot hold exactly
// is written, in the text glslang reads, as the decimal of its float value, which a double
// holds exactly.
#pragma once
#include <span>
#include <vector>

#include "frontend/glsl_tokens.hpp"
#include "frontend/source_insertion.hpp"

namespace pipette::frontend {

// One replacement per such literal (its `f`/`F` suffix kept); none for double literals (`lf`),
// hexadecimal or integer ones, values out of float range, or literals on preprocessor lines
// other than #define.
std::vector<SourceInsertion> roundFloatLiterals(std::span<const GlslToken> tokens);

}  // namespace pipette::frontend
