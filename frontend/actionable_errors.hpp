// glslang's errors rewritten so that a student can act on them: a missing `;` is reported at the
// end of the line that lacks it (glslang notices at the next token, often on the next line);
// errors that follow from the first on the same statement, or from a name already reported
// undeclared, are left out; a call to a function that does not exist at this version says so,
// with a did-you-mean, instead of "no matching overloaded function found"; an undeclared name
// gets a did-you-mean, and a compatibility-profile name used in a core or ES shader says where
// it went. Syntax errors spell tokens as GLSL does (';' rather than SEMICOLON), and glslang's
// deprecation warnings say what to write instead.
#pragma once
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/shader_source.hpp"
#include "frontend/source_text.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

// Rewrites, drops and adds notes in place.
void makeDiagnosticsActionable(std::vector<Diagnostic>& diagnostics, const SourceText& text,
                               const VersionDirective& version, ShaderStage stage);

}  // namespace pipette::frontend
