// The output checks on the AST's first writes and the reflected outputs. Legacy outputs appear
// under their lowered names (pipette_FragColor), so messages use legacyDisplayName.
#include "frontend/output_checks.hpp"

#include <algorithm>

#include "frontend/legacy_builtins.hpp"

namespace pipette::frontend {

namespace {

Diagnostic at(Severity severity, const std::string& path, const SourceText& text, int line, int column,
              std::string message) {
  Diagnostic d{severity, path, line, column, std::move(message), ""};
  if (line > 0) d.sourceLineText = std::string(text.line(line));
  return d;
}

// At a write: the column of the name the student wrote (a lowered legacy name comes from a macro,
// whose expansion glslang locates at the end of the name).
Diagnostic atWrite(Severity severity, const std::string& path, const SourceText& text, const OutputWrite& w,
                   std::string message) {
  Diagnostic d = at(severity, path, text, w.line, w.column, std::move(message));
  if (int column = findWordColumn(d.sourceLineText, legacyDisplayName(w.name)); column > 0) d.column = column;
  return d;
}

Diagnostic atMain(Severity severity, const AstFacts& facts, const std::string& path, const SourceText& text,
                  std::string message) {
  for (const FunctionFacts& f : facts.functions) {
    if (f.mangled != "main(" || f.line <= 0) continue;
    int column = findWordColumn(text.line(f.line), "main");
    return at(severity, path, text, f.line, column > 0 ? column : f.column, std::move(message));
  }
  return at(severity, path, text, 0, 0, std::move(message));
}

const OutputWrite* writeOf(const AstFacts& facts, const std::string& name) {
  for (const OutputWrite& w : facts.outputWrites)
    if (w.name == name) return &w;
  return nullptr;
}

bool isLegacyColor(const std::string& name) { return name == "pipette_FragColor" || name == "pipette_FragData"; }

// GLSL 1.30 section 7.2: gl_FragColor, gl_FragData and user-declared outputs exclude each other.
void checkExclusiveColorOutputs(const AstFacts& facts, const Reflection& r, const std::string& path,
                                const SourceText& text, std::vector<Diagnostic>& out) {
  const OutputWrite* legacy = nullptr;
  const OutputWrite* other = nullptr;
  for (const OutputWrite& w : facts.outputWrites) {
    if (isLegacyColor(w.name) && !legacy) {
      legacy = &w;
      continue;
    }
    bool userOutput = std::any_of(r.outputs.begin(), r.outputs.end(), [&](const StageVariable& v) {
      return v.name == w.name && v.builtIn.empty() && !v.legacy;
    });
    if ((userOutput || isLegacyColor(w.name)) && !other) other = &w;
  }
  if (!legacy || !other) return;
  std::string a = legacyDisplayName(legacy->name), b = legacyDisplayName(other->name);
  const OutputWrite& later = legacy->line > other->line ? *legacy : *other;
  const OutputWrite& earlier = &later == legacy ? *other : *legacy;
  out.push_back(atWrite(Severity::Error, path, text, later,
                        "the fragment shader writes both '" + a + "' and '" + b +
                            "': it may write gl_FragColor, gl_FragData or outputs of its own, only one of them"));
  out.push_back(atWrite(Severity::Note, path, text, earlier, "'" + legacyDisplayName(earlier.name) + "' is written here"));
}

void checkColorWritten(const AstFacts& facts, const Reflection& r, const std::string& path, const SourceText& text,
                       std::vector<Diagnostic>& out) {
  const StageVariable* declared = nullptr;
  for (const StageVariable& v : r.outputs) {
    if (!v.builtIn.empty()) continue;
    if (writeOf(facts, v.name)) return;
    if (!declared && !v.legacy) declared = &v;
  }
  if (declared && declared->declarationLine > 0) {
    out.push_back(at(Severity::Warning, path, text, declared->declarationLine, declared->declarationColumn,
                     "'" + declared->displayName + "' is declared but never written: the fragment's colour is undefined"));
    return;
  }
  out.push_back(atMain(Severity::Warning, facts, path, text,
                       "the fragment shader writes no colour (no 'out' variable and not gl_FragColor): what it "
                       "draws is undefined"));
}

}  // namespace

std::vector<Diagnostic> checkOutputWrites(const AstFacts& facts, const Reflection& reflection, ShaderStage stage,
                                          const SourceText& text, const std::string& path) {
  std::vector<Diagnostic> out;
  if (stage == ShaderStage::Vertex) {
    if (!writeOf(facts, "gl_Position"))
      out.push_back(atMain(Severity::Warning, facts, path, text,
                           "the vertex shader never writes gl_Position: where its vertices land is undefined, so "
                           "nothing meaningful is drawn"));
    return out;
  }
  checkExclusiveColorOutputs(facts, reflection, path, text, out);
  // A main that discards whatever happens needs no colour (piglit's glsl-fs-discard-03).
  if (out.empty() && !facts.mainAlwaysDiscards) checkColorWritten(facts, reflection, path, text, out);
  return out;
}

}  // namespace pipette::frontend
