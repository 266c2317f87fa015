// Tokenizing: identifiers, numbers (with suffixes and exponents), punctuation one or two
// characters long; // and /* */ comments dropped; backslash-newline treated as a blank.
#include "frontend/glsl_tokens.hpp"

#include <cctype>

namespace pipette::frontend {

namespace {

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Skips blanks and comments starting at i; updates line and the "new line seen" flag.
size_t skipBlanks(std::string_view s, size_t i, int& line, bool& newLine) {
  while (i < s.size()) {
    char c = s[i];
    if (c == '\n') {
      ++line, ++i, newLine = true;
    } else if (c == '\\' && i + 1 < s.size() && s[i + 1] == '\n') {
      ++line, i += 2;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      i += 2;
      while (i < s.size() && !(s[i] == '*' && i + 1 < s.size() && s[i + 1] == '/')) {
        if (s[i] == '\n') ++line;
        ++i;
      }
      i = i < s.size() ? i + 2 : i;
    } else {
      break;
    }
  }
  return i;
}

size_t scanNumber(std::string_view s, size_t i) {
  while (i < s.size()) {
    char c = s[i];
    bool exponentSign = (c == '+' || c == '-') && (s[i - 1] == 'e' || s[i - 1] == 'E');
    if (!isIdentChar(c) && c != '.' && !exponentSign) break;
    ++i;
  }
  return i;
}

}  // namespace

std::vector<GlslToken> tokenizeGlsl(std::string_view s) {
  static constexpr std::string_view kTwoCharPunct[] = {"##", "<<", ">>", "<=", ">=", "==", "!=",
                                                       "&&", "||", "^^", "++", "--", "+=", "-=",
                                                       "*=", "/=", "%=", "&=", "|=", "^="};
  std::vector<GlslToken> tokens;
  int line = 1;
  bool newLine = true;
  size_t i = 0;
  while ((i = skipBlanks(s, i, line, newLine)) < s.size()) {
    GlslToken t;
    t.offset = i, t.line = line, t.firstOnLine = newLine;
    newLine = false;
    size_t end = i + 1;
    if (isIdentStart(s[i])) {
      t.kind = GlslToken::Kind::Identifier;
      while (end < s.size() && isIdentChar(s[end])) ++end;
    } else if (std::isdigit(static_cast<unsigned char>(s[i])) ||
               (s[i] == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      t.kind = GlslToken::Kind::Number;
      end = scanNumber(s, i + 1);
    } else {
      for (std::string_view p : kTwoCharPunct)
        if (s.substr(i, 2) == p) end = i + 2;
    }
    t.text = s.substr(i, end - i);
    tokens.push_back(t);
    i = end;
  }
  return tokens;
}

size_t findIdentifier(std::string_view text, std::string_view word) {
  for (const GlslToken& t : tokenizeGlsl(text))
    if (t.kind == GlslToken::Kind::Identifier && t.text == word) return t.offset;
  return std::string_view::npos;
}

std::vector<std::string> declaredFunctionNames(const std::vector<GlslToken>& tokens, int lastLine) {
  std::vector<std::string> names;
  int depth = 0;
  for (size_t i = 0; i + 1 < tokens.size(); ++i) {
    if (lastLine > 0 && tokens[i].line > lastLine) break;
    depth += tokens[i].text == "{" ? 1 : tokens[i].text == "}" ? -1 : 0;
    if (depth == 0 && i > 0 && tokens[i].kind == GlslToken::Kind::Identifier && tokens[i + 1].text == "(" &&
        tokens[i - 1].kind == GlslToken::Kind::Identifier)
      names.emplace_back(tokens[i].text);
  }
  return names;
}

}  // namespace pipette::frontend
