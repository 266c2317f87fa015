// Local `const` declarations that glslang 12 cannot fold: GLSL 1.20 (4.3.3) makes a built-in
// function of constant arguments a constant expression, but glslang folds only some of them
// (matrixCompMult, transpose, determinant, inverse, the hyperbolic functions are not), and below
// GLSL 4.20 it then refuses `const mat2 t = transpose(m);` with 'non-constant initializer'.
// GLSL 4.20 made such a const a read-only variable (GL_ARB_shading_language_420pack); the
// frontend parses again with that extension enabled on the declaration's own lines only, and
// keeps the result only when every initializer so demoted is a constant expression by the
// GLSL 1.20 rules (constants, built-in operators and functions other than texture lookups,
// derivatives and noise, and other demoted consts). Otherwise the first parse's diagnostics
// stand, as they do when a demoted const is used where a constant expression is required.
#pragma once
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/glslang_session.hpp"
#include "frontend/glsl_tokens.hpp"
#include "frontend/shader_lowering.hpp"

namespace pipette::frontend {

// glslang's error for a const initializer it did not fold.
bool isUnfoldedConstError(const Diagnostic& d);

// A const declaration statement on whole lines [first, last] of the student's text.
struct ConstDeclarationLines {
  int first = 0, last = 0;
  size_t startOffset = 0, endOffset = 0;  // first token of the statement; just past its ';'
  bool operator==(const ConstDeclarationLines&) const = default;
};

// The declaration glslang's error at `line` is about, when it starts with `const`, is not at
// global scope (glslang refuses non-constant global const initializers at any version), and has
// its lines to itself, so that directives can go around it. nullopt otherwise.
std::optional<ConstDeclarationLines> constDeclarationAt(std::span<const GlslToken> tokens, std::string_view text,
                                                        int line);

// The insertions that enable GL_ARB_shading_language_420pack on those lines only; `#line`
// directives keep every line's number. `#line N` names the next line from GLSL 3.30 and in GLSL
// ES, the directive's own line before (lineNamesNextLine false).
std::vector<SourceInsertion> readOnlyConstInsertions(std::string_view text, std::span<const ConstDeclarationLines> declarations,
                                                     bool lineNamesNextLine = true);

struct ParsedShader {
  std::unique_ptr<LoweringPlan> plan;       // the session reads it until it is destroyed
  std::unique_ptr<GlslangSession> session;
  bool ok = false;
};

// GlslangSession::parse, then the retries above when the first parse stops at an unfolded const
// initializer. The diagnostics of the parse that is kept are appended to `diagnostics`.
ParsedShader parseShader(const ShaderSource& source, const SourceText& text, const LoweringPlan& plan, bool debugInfo,
                         GlslangTarget target, std::vector<Diagnostic>& diagnostics);

}  // namespace pipette::frontend
