// Candidates come from the tokens (`A / B` with A and B decimal integer literals, A not the right
// operand of a tighter or equal operator, and A % B != 0); each is confirmed on the AST: glslang
// folds `A / B` into a constant at A's location, and converting it to float folds again at the
// same place, so a float constant there means the truncated value is used as a float. Directly
// in a constructor (`vec3(1/3)`, `ivec3(10/3)`) the constructor's type says, since its own fold
// hides the division.
#include "frontend/integer_division.hpp"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <charconv>
#include <cstdio>
#include <iterator>
#include <map>
#include <regex>

#include "frontend/glsl_tokens.hpp"

namespace pipette::frontend {

namespace {

struct Division {
  size_t offset = 0;  // of A in the student's text
  long long a = 0, b = 0;
  std::string text;   // "1/2"
};

// A decimal integer literal (an optional u suffix); octal and hexadecimal are left alone.
bool decimalInteger(std::string_view t, long long& value) {
  if (t.ends_with("u") || t.ends_with("U")) t.remove_suffix(1);
  if (t.empty() || (t.size() > 1 && t[0] == '0')) return false;
  auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  return error == std::errc() && end == t.data() + t.size();
}

std::vector<Division> truncatingDivisions(const std::vector<GlslToken>& tokens) {
  std::vector<Division> out;
  int preprocessorLine = 0;
  for (size_t i = 0; i + 2 < tokens.size(); ++i) {
    if (tokens[i].text == "#" && tokens[i].firstOnLine) preprocessorLine = tokens[i].line;
    if (tokens[i].line == preprocessorLine || tokens[i + 1].text != "/") continue;
    std::string_view before = i > 0 ? tokens[i - 1].text : "";
    if (before == "*" || before == "/" || before == "%" || before == "." || before == "++" || before == "--") continue;
    if (i + 3 < tokens.size() && (tokens[i + 3].text == "." || tokens[i + 3].text == "[")) continue;
    Division d;
    if (!decimalInteger(tokens[i].text, d.a) || !decimalInteger(tokens[i + 2].text, d.b)) continue;
    if (d.b == 0 || d.a % d.b == 0) continue;
    d.offset = tokens[i].offset;
    d.text = std::string(tokens[i].text) + "/" + std::string(tokens[i + 2].text);
    out.push_back(d);
  }
  return out;
}

// Column of the student's byte `offset` in the text glslang read: the edits before it on its line
// shift it (rewritten float literals, inserted braces).
int glslangColumn(const SourceText& text, std::span<const SourceInsertion> insertions, size_t offset) {
  SourcePosition p = text.positionOf(offset);
  size_t lineStart = offset - size_t(p.column - 1);
  long shift = 0;
  for (const SourceInsertion& in : insertions)
    if (in.offset >= lineStart && in.offset < offset && in.text.find('\n') == std::string::npos)
      shift += long(in.text.size()) - long(in.replaced);
  return p.column + int(shift);
}

// (line, column) -> whether the constant glslang folded there is floating-point.
class ConstantCollector : public glslang::TIntermTraverser {
 public:
  void visitConstantUnion(glslang::TIntermConstantUnion* node) override {
    glslang::TBasicType t = node->getBasicType();
    bool floating = t == glslang::EbtFloat || t == glslang::EbtDouble || t == glslang::EbtFloat16;
    constants[{node->getLoc().line, node->getLoc().column}] = floating;
  }
  std::map<std::pair<int, int>, bool> constants;
};

enum class Context { FloatConstructor, IntegerConstructor, Other };

// The constructor whose parentheses directly hold the division, if any: vec3(1/3), ivec3(10/3).
Context enclosingConstructor(const std::vector<GlslToken>& tokens, size_t offset) {
  static const std::regex kFloatType(R"(float|double|d?vec[234]|d?mat[234](x[234])?)");
  static const std::regex kIntegerType(R"(u?int|[iu]vec[234])");
  int depth = 0;
  for (size_t i = tokens.size(); i-- > 0;) {
    if (tokens[i].offset >= offset) continue;
    std::string_view t = tokens[i].text;
    if (t == ")") ++depth;
    if (t == ";" || t == "{" || t == "}") return Context::Other;
    if (t != "(" || depth-- != 0) continue;
    std::string name = i > 0 ? std::string(tokens[i - 1].text) : "";
    return std::regex_match(name, kFloatType)     ? Context::FloatConstructor
           : std::regex_match(name, kIntegerType) ? Context::IntegerConstructor
                                                  : Context::Other;
  }
  return Context::Other;
}

// The first offset of the statement holding `offset` (just after the previous ';', '{' or '}').
size_t statementStart(const std::vector<GlslToken>& tokens, size_t offset) {
  size_t start = 0;
  for (const GlslToken& t : tokens) {
    if (t.offset >= offset) break;
    if (t.text == ";" || t.text == "{" || t.text == "}") start = t.offset + 1;
  }
  return start;
}

// Whether the truncated value is used as a float. The folded constant at A's place says so; when
// the whole expression around it was constant too (3.14 + 1/2), the fold that swallowed it sits
// at the expression's leftmost operand, the nearest constant before A in the same statement.
bool usedAsFloat(const std::map<std::pair<int, int>, bool>& constants, const std::vector<GlslToken>& tokens,
                 const SourceText& text, std::span<const SourceInsertion> insertions, const Division& d) {
  Context context = enclosingConstructor(tokens, d.offset);
  if (context != Context::Other) return context == Context::FloatConstructor;
  int line = text.positionOf(d.offset).line, column = glslangColumn(text, insertions, d.offset);
  if (auto at = constants.find({line, column}); at != constants.end()) return at->second;
  size_t start = statementStart(tokens, d.offset);
  int from = text.positionOf(start).line == line ? glslangColumn(text, insertions, start) : 1;
  auto after = constants.upper_bound({line, column});
  if (after == constants.begin()) return false;
  auto before = std::prev(after);
  return before->first.first == line && before->first.second >= from && before->second;
}

std::string decimal(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

std::vector<Diagnostic> findTruncatingDivisions(const glslang::TIntermediate& intermediate, const SourceText& text,
                                                std::span<const SourceInsertion> insertions, const std::string& path) {
  std::vector<GlslToken> tokens = tokenizeGlsl(text.text());
  std::vector<Division> divisions = truncatingDivisions(tokens);
  std::vector<Diagnostic> out;
  if (divisions.empty() || !intermediate.getTreeRoot()) return out;
  ConstantCollector collector;
  intermediate.getTreeRoot()->traverse(&collector);
  for (const Division& d : divisions) {
    if (!usedAsFloat(collector.constants, tokens, text, insertions, d)) continue;
    SourcePosition p = text.positionOf(d.offset);
    std::string a = std::to_string(d.a), b = std::to_string(d.b);
    out.push_back({Severity::Warning, path, p.line, p.column,
                   "'" + d.text + "' divides two integers, so it is " + std::to_string(d.a / d.b) + ", not " +
                       decimal(double(d.a) / double(d.b)) + ", before it becomes a float; write " + a + ".0/" + b + ".0",
                   std::string(text.line(p.line))});
  }
  return out;
}

}  // namespace pipette::frontend
