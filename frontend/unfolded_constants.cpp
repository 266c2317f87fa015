// The retry for const initializers glslang cannot fold: find the declaration on the student's
// tokens, enable GL_ARB_shading_language_420pack around its lines (so glslang makes it a
// read-only variable, as GLSL 4.20 does), parse again, and check on the AST that what became
// read-only is still a GLSL 1.20 constant expression. One declaration per retry, since glslang
// stops at the first such error.
#include "frontend/unfolded_constants.hpp"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <map>
#include <set>

#include "frontend/source_text.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

namespace {

constexpr int kMaxRetries = 32;
constexpr const char* kExtension = "GL_ARB_shading_language_420pack";

const Diagnostic* firstError(const std::vector<Diagnostic>& ds) {
  for (const Diagnostic& d : ds)
    if (d.severity == Severity::Error) return &d;
  return nullptr;
}

bool isBlank(std::string_view s) { return s.find_first_not_of(" \t\r\f\v") == std::string_view::npos; }

size_t lineStartOf(std::string_view text, size_t offset) {
  size_t newline = offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
  return newline == std::string_view::npos ? 0 : newline + 1;
}

size_t lineEndOf(std::string_view text, size_t offset) {
  size_t newline = text.find('\n', offset);
  return newline == std::string_view::npos ? text.size() : newline;
}

// Nothing but blanks before the statement on its first line and after it on its last (a //
// comment is fine), and no backslash joining either line to its neighbour.
bool ownsItsLines(std::string_view text, size_t start, size_t end) {
  size_t first = lineStartOf(text, start), last = lineEndOf(text, end);
  if (!isBlank(text.substr(first, start - first))) return false;
  std::string_view after = text.substr(end, last - end);
  size_t comment = after.find("//");
  if (!isBlank(after.substr(0, comment))) return false;
  if (comment == std::string_view::npos && after.find("/*") != std::string_view::npos) return false;
  if (first >= 2 && text[first - 2] == '\\') return false;
  return !(last > 0 && text[last - 1] == '\\');
}

// Identifiers a declaration statement declares: the name before each top-level '=' (or its [size]).
std::set<std::string, std::less<>> declaredNames(std::span<const GlslToken> tokens, const ConstDeclarationLines& d) {
  std::set<std::string, std::less<>> names;
  int depth = 0;
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].offset < d.startOffset || tokens[i].offset >= d.endOffset) continue;
    std::string_view t = tokens[i].text;
    if (t == "(" || t == "[" || t == "{") ++depth;
    if (t == ")" || t == "]" || t == "}") --depth;
    if (depth != 0 || t != "=") continue;
    size_t k = i;
    while (k > 0 && tokens[k - 1].text == "]") {  // skip back over `[...]`
      int nested = 0;
      do {
        --k;
        if (tokens[k].text == "]") ++nested;
        if (tokens[k].text == "[") --nested;
      } while (k > 0 && nested > 0);
    }
    if (k > 0 && tokens[k - 1].kind == GlslToken::Kind::Identifier) names.emplace(tokens[k - 1].text);
  }
  return names;
}

// --- the AST check ------------------------------------------------------------------------

bool inDeclarations(int line, std::span<const ConstDeclarationLines> ds) {
  return std::any_of(ds.begin(), ds.end(), [&](const ConstDeclarationLines& d) { return line >= d.first && line <= d.last; });
}

// The initializers glslang turned into read-only variables on the retried lines.
class DemotedCollector : public glslang::TIntermTraverser {
 public:
  explicit DemotedCollector(std::span<const ConstDeclarationLines> ds) : declarations_(ds) {}
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    glslang::TIntermSymbol* s = node->getLeft()->getAsSymbolNode();
    if (node->getOp() == glslang::EOpAssign && s && s->getQualifier().storage == glslang::EvqConstReadOnly &&
        inDeclarations(s->getLoc().line, declarations_))
      initializers[s->getId()] = node->getRight();
    return true;
  }
  std::map<long long, glslang::TIntermTyped*> initializers;

 private:
  std::span<const ConstDeclarationLines> declarations_;
};

// GLSL 1.20 4.3.3: literals, constant variables, operators and constructors on constant
// expressions, and built-in functions of them other than texture lookups (also, as everywhere,
// not derivatives, noise or interpolation, whose values depend on the invocation).
bool constantOperator(const glslang::TIntermOperator& node) {
  glslang::TOperator op = node.getOp();
  if (op == glslang::EOpFunctionCall || op == glslang::EOpComma || op == glslang::EOpConstructTextureSampler ||
      op == glslang::EOpNoise || node.modifiesState() || node.isTexture() || node.isImage() || node.isSparseTexture())
    return false;
  if (op >= glslang::EOpDPdx && op <= glslang::EOpFwidthCoarse) return false;
  return !(op >= glslang::EOpInterpolateAtCentroid && op <= glslang::EOpInterpolateAtVertex);
}

class ConstantExpressionCheck : public glslang::TIntermTraverser {
 public:
  explicit ConstantExpressionCheck(const std::map<long long, glslang::TIntermTyped*>& demoted) : demoted_(demoted) {}
  void visitSymbol(glslang::TIntermSymbol* s) override { ok = ok && demoted_.count(s->getId()) > 0; }
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* n) override { return check(*n); }
  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* n) override { return check(*n); }
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* n) override { return check(*n); }
  bool visitLoop(glslang::TVisit, glslang::TIntermLoop*) override { return ok = false; }
  bool visitBranch(glslang::TVisit, glslang::TIntermBranch*) override { return ok = false; }
  bool visitSwitch(glslang::TVisit, glslang::TIntermSwitch*) override { return ok = false; }
  bool ok = true;

 private:
  bool check(const glslang::TIntermOperator& n) { return ok = ok && constantOperator(n); }
  const std::map<long long, glslang::TIntermTyped*>& demoted_;
};

bool demotedInitializersAreConstant(const GlslangSession& session, std::span<const ConstDeclarationLines> ds,
                                    bool noTreeIsFine) {
  const glslang::TIntermediate* intermediate = session.intermediate();
  TIntermNode* root = intermediate ? intermediate->getTreeRoot() : nullptr;
  if (!root) return noTreeIsFine;
  DemotedCollector collector(ds);
  root->traverse(&collector);
  ConstantExpressionCheck check(collector.initializers);
  for (const auto& [id, initializer] : collector.initializers) initializer->traverse(&check);
  return check.ok;
}

// --- the retries ------------------------------------------------------------------------

ParsedShader parseOnce(const ShaderSource& source, const SourceText& text, const LoweringPlan& plan, bool debugInfo,
                       GlslangTarget target, std::vector<Diagnostic>& diagnostics) {
  ParsedShader p;
  p.plan = std::make_unique<LoweringPlan>(plan);
  p.session = std::make_unique<GlslangSession>(source, text, *p.plan, debugInfo, target);
  p.ok = p.session->parse(diagnostics);
  return p;
}

// Whether an error of a failed retry may come from a demoted const (it names one on its line,
// e.g. as an array size): then the first parse's error is the one to show.
bool mayComeFromDemotion(const std::vector<Diagnostic>& ds, const SourceText& text,
                         const std::set<std::string, std::less<>>& demoted) {
  for (const Diagnostic& d : ds) {
    if (d.severity != Severity::Error) continue;
    if (d.line <= 0 || d.line > text.lineCount()) return true;
    for (const GlslToken& t : tokenizeGlsl(text.line(d.line)))
      if (demoted.count(t.text)) return true;
  }
  return false;
}

void append(std::vector<Diagnostic>& to, std::vector<Diagnostic>& from) {
  to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

}  // namespace

bool isUnfoldedConstError(const Diagnostic& d) {
  return d.message.find("'non-constant initializer'") != std::string::npos &&
         d.message.find("not supported for this version") != std::string::npos;
}

std::optional<ConstDeclarationLines> constDeclarationAt(std::span<const GlslToken> tokens, std::string_view text,
                                                        int line) {
  size_t at = 0;
  while (at < tokens.size() && tokens[at].line < line) ++at;
  if (at == tokens.size()) return std::nullopt;
  size_t start = at;
  while (start > 0 && tokens[start - 1].text != ";" && tokens[start - 1].text != "{" && tokens[start - 1].text != "}")
    --start;
  if (tokens[start].text != "const" || !tokens[start].firstOnLine) return std::nullopt;
  int braces = 0;
  for (size_t i = 0; i < start; ++i) braces += tokens[i].text == "{" ? 1 : tokens[i].text == "}" ? -1 : 0;
  if (braces <= 0) return std::nullopt;  // a global const
  int depth = 0;
  for (size_t i = start; i < tokens.size(); ++i) {
    std::string_view t = tokens[i].text;
    if (t == "(" || t == "[" || t == "{") ++depth;
    if (t == ")" || t == "]" || t == "}") --depth;
    if (depth < 0 || t.starts_with("#")) return std::nullopt;
    if (depth > 0 || t != ";") continue;
    ConstDeclarationLines d{tokens[start].line, tokens[i].line, tokens[start].offset, tokens[i].offset + 1};
    if (line > d.last || !ownsItsLines(text, d.startOffset, d.endOffset)) return std::nullopt;
    return d;
  }
  return std::nullopt;
}

std::vector<SourceInsertion> readOnlyConstInsertions(std::string_view text, std::span<const ConstDeclarationLines> ds,
                                                     bool lineNamesNextLine) {
  std::vector<SourceInsertion> out;
  const std::string extension(kExtension);
  const int shift = lineNamesNextLine ? 0 : -1;
  for (const ConstDeclarationLines& d : ds) {
    out.push_back({lineStartOf(text, d.startOffset),
                   "#extension " + extension + " : enable\n#line " + std::to_string(d.first + shift) + "\n"});
    out.push_back({lineEndOf(text, d.endOffset),
                   "\n#extension " + extension + " : disable\n#line " + std::to_string(d.last + 1 + shift)});
  }
  return out;
}

ParsedShader parseShader(const ShaderSource& source, const SourceText& text, const LoweringPlan& plan, bool debugInfo,
                         GlslangTarget target, std::vector<Diagnostic>& diagnostics) {
  std::vector<Diagnostic> firstDiagnostics;
  ParsedShader first = parseOnce(source, text, plan, debugInfo, target, firstDiagnostics);
  const Diagnostic* error = firstError(firstDiagnostics);
  if (first.ok || plan.es || !error || !isUnfoldedConstError(*error)) {
    append(diagnostics, firstDiagnostics);
    return first;
  }
  std::vector<GlslToken> tokens = tokenizeGlsl(text.text());
  const VersionDirective written = findVersionDirective(text);
  const bool lineNamesNextLine = plan.forceVersion || written.es || written.number >= 330;
  std::vector<ConstDeclarationLines> declarations;
  std::set<std::string, std::less<>> demoted;
  std::vector<Diagnostic> latest = firstDiagnostics;
  for (int retry = 0; retry < kMaxRetries; ++retry) {
    error = firstError(latest);
    std::optional<ConstDeclarationLines> d = constDeclarationAt(tokens, text.text(), error->line);
    if (!d || std::find(declarations.begin(), declarations.end(), *d) != declarations.end()) break;
    declarations.push_back(*d);
    demoted.merge(declaredNames(tokens, *d));
    LoweringPlan retried = plan;
    std::vector<SourceInsertion> more = readOnlyConstInsertions(text.text(), declarations, lineNamesNextLine);
    retried.insertions.insert(retried.insertions.end(), more.begin(), more.end());
    latest.clear();
    ParsedShader next = parseOnce(source, text, retried, debugInfo, target, latest);
    error = firstError(latest);
    if (!next.ok && error && isUnfoldedConstError(*error)) continue;  // the next declaration
    if (!next.ok && (!error || mayComeFromDemotion(latest, text, demoted))) break;
    // Checked on what was parsed; a parse that failed elsewhere may have no tree to check, and
    // its error is the student's either way.
    if (!demotedInitializersAreConstant(*next.session, declarations, !next.ok)) break;
    append(diagnostics, latest);
    return next;
  }
  append(diagnostics, firstDiagnostics);
  return first;
}

}  // namespace pipette::frontend
