// Finding `do <simple statement> ; while` on tokens: the statement runs to the first ';' outside
// parentheses, and must be followed by the `while` of its loop.
#include "frontend/do_while_scope.hpp"

#include <string_view>

namespace pipette::frontend {

namespace {

bool isDirectiveLine(std::span<const GlslToken> tokens, size_t i) {
  size_t first = i;
  while (first > 0 && !tokens[first].firstOnLine) --first;
  return tokens[first].text.starts_with("#");
}

// Tokens that make the body more than one simple statement.
bool endsSimpleStatement(std::string_view t) {
  return t == "{" || t == "}" || t == "do" || t == "while" || t == "for" || t == "if" || t == "else" ||
         t == "switch" || t == "case" || t == "default" || t.starts_with("#");
}

}  // namespace

std::vector<SourceInsertion> scopeDoWhileBodies(std::span<const GlslToken> tokens) {
  std::vector<SourceInsertion> out;
  for (size_t i = 0; i + 1 < tokens.size(); ++i) {
    if (tokens[i].kind != GlslToken::Kind::Identifier || tokens[i].text != "do" || isDirectiveLine(tokens, i)) continue;
    int depth = 0;
    size_t end = i + 1;
    for (; end < tokens.size(); ++end) {
      std::string_view t = tokens[end].text;
      if (t == "(" || t == "[") ++depth;
      if (t == ")" || t == "]") --depth;
      if (endsSimpleStatement(t) || depth < 0 || (depth == 0 && t == ";")) break;
    }
    bool simple = end < tokens.size() && tokens[end].text == ";" && end > i + 1;
    if (!simple || end + 1 >= tokens.size() || tokens[end + 1].text != "while") continue;
    out.push_back({tokens[i + 1].offset, "{"});
    out.push_back({tokens[end].offset + 1, "}"});
  }
  return out;
}

}  // namespace pipette::frontend
