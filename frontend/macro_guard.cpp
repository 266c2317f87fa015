// Size arithmetic over macro definitions: an object-like macro costs the size of its body;
// a function-like one costs its body with each parameter replaced by the size of the argument.
// Sizes saturate at the limit and the work is bounded by memoizing on (macro, argument sizes).
#include "frontend/macro_guard.hpp"

#include <map>
#include <set>
#include <span>
#include <vector>

#include "frontend/glsl_tokens.hpp"

namespace pipette::frontend {

namespace {

using Tokens = std::span<const GlslToken>;

struct Macro {
  bool functionLike = false;
  std::vector<std::string_view> params;
  std::vector<GlslToken> body;
};

class ExpansionSizer {
 public:
  std::map<std::string_view, Macro> macros;

  // Size of a token sequence; `i` is advanced past a macro call's arguments as they are read.
  uint64_t sizeOf(Tokens seq, const std::map<std::string_view, uint64_t>& params) {
    uint64_t total = 0;
    for (size_t i = 0; i < seq.size() && total <= kMaxExpandedTokens; ++i)
      total += sizeOfToken(seq, i, params);
    return saturate(total);
  }

  // Cost of the token at seq[i] (a macro call consumes its arguments: i moves to the ')').
  uint64_t sizeOfToken(Tokens seq, size_t& i, const std::map<std::string_view, uint64_t>& params) {
    const GlslToken& t = seq[i];
    if (t.kind != GlslToken::Kind::Identifier) return 1;
    if (auto p = params.find(t.text); p != params.end()) return p->second;
    auto m = macros.find(t.text);
    if (m == macros.end() || active_.count(t.text) || ++steps_ > kMaxSteps) return steps_ > kMaxSteps ? kMaxExpandedTokens + 1 : 1;
    if (!m->second.functionLike) return expand(m->first, m->second, {});
    if (i + 1 >= seq.size() || seq[i + 1].text != "(") return 1;
    std::vector<uint64_t> argSizes;
    size_t end = readArguments(seq, i + 1, params, argSizes);
    i = end;
    return expand(m->first, m->second, argSizes);
  }

 private:
  static constexpr uint64_t kMaxSteps = 2'000'000;
  std::set<std::string_view> active_;  // macros being expanded (not re-expanded, as in cpp)
  std::map<std::pair<std::string_view, std::vector<uint64_t>>, uint64_t> memo_;
  uint64_t steps_ = 0;

  static uint64_t saturate(uint64_t v) { return v > kMaxExpandedTokens ? kMaxExpandedTokens + 1 : v; }

  uint64_t expand(std::string_view name, const Macro& m, const std::vector<uint64_t>& args) {
    auto key = std::make_pair(name, args);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    std::map<std::string_view, uint64_t> params;
    for (size_t p = 0; p < m.params.size(); ++p) params[m.params[p]] = p < args.size() ? args[p] : 0;
    active_.insert(name);
    uint64_t size = sizeOf(m.body, params);
    active_.erase(name);
    memo_[key] = size;
    return size;
  }

  // Reads `( a, b, ... )` starting at the '(' at `open`; returns the index of the ')'.
  size_t readArguments(Tokens seq, size_t open, const std::map<std::string_view, uint64_t>& params,
                       std::vector<uint64_t>& argSizes) {
    int depth = 0;
    size_t argStart = open + 1, i = open;
    for (; i < seq.size(); ++i) {
      std::string_view s = seq[i].text;
      if (s == "(") ++depth;
      if (s == ")" && --depth == 0) break;
      if ((s == "," && depth == 1)) {
        argSizes.push_back(sizeOf(seq.subspan(argStart, i - argStart), params));
        argStart = i + 1;
      }
    }
    size_t end = std::min(i, seq.size());
    argSizes.push_back(sizeOf(seq.subspan(argStart, end - argStart), params));
    return end < seq.size() ? end : seq.size() - 1;
  }
};

// Parses `#define NAME(params) body` starting at the '#'; returns the index after the line.
size_t readDefine(const std::vector<GlslToken>& t, size_t i, ExpansionSizer& sizer) {
  int line = t[i].line;
  size_t j = i + 2;
  if (j >= t.size() || t[j].line != line) return j;
  std::string_view name = t[j].text;
  Macro m;
  ++j;
  if (j < t.size() && t[j].line == line && t[j].text == "(" && t[j].offset == t[j - 1].offset + name.size()) {
    m.functionLike = true;
    for (++j; j < t.size() && t[j].line == line && t[j].text != ")"; ++j)
      if (t[j].text != ",") m.params.push_back(t[j].text);
    ++j;
  }
  for (; j < t.size() && t[j].line == line; ++j) m.body.push_back(t[j]);
  sizer.macros[name] = std::move(m);
  return j;
}

size_t skipDirective(const std::vector<GlslToken>& t, size_t i, ExpansionSizer& sizer) {
  if (i + 1 < t.size() && t[i + 1].line == t[i].line) {
    if (t[i + 1].text == "define") return readDefine(t, i, sizer);
    if (t[i + 1].text == "undef" && i + 2 < t.size()) sizer.macros.erase(t[i + 2].text);
  }
  int line = t[i].line;
  while (i < t.size() && t[i].line == line) ++i;
  return i;
}

}  // namespace

std::optional<Diagnostic> checkMacroExpansion(const SourceText& source, const std::string& path) {
  std::vector<GlslToken> tokens = tokenizeGlsl(source.text());
  ExpansionSizer sizer;
  std::map<std::string_view, uint64_t> noParams;
  uint64_t total = 0;
  for (size_t i = 0; i < tokens.size();) {
    if (tokens[i].text == "#" && tokens[i].firstOnLine) {
      i = skipDirective(tokens, i, sizer);
      continue;
    }
    size_t start = i;
    uint64_t size = sizer.sizeOfToken(tokens, i, noParams);
    total += size;
    if (size > kMaxExpandedTokens || total > kMaxExpandedTokens) {
      SourcePosition pos = source.positionOf(tokens[start].offset);
      Diagnostic d{Severity::Error, path, pos.line, pos.column,
                   "macro expansion of '" + std::string(tokens[start].text) + "' makes the shader longer than " +
                       std::to_string(kMaxExpandedTokens) + " tokens; Pipette refuses it (is a macro doubling itself?)",
                   std::string(source.line(pos.line))};
      return d;
    }
    ++i;
  }
  return std::nullopt;
}

}  // namespace pipette::frontend
