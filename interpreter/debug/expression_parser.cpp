// A recursive-descent parser for GLSL expressions, with GLSL's operator precedence (the
// GLSL 4.60 specification, section 5.1): ?: below ||, ^^, &&, |, ^, &, equality, relational,
// shifts, additive, multiplicative, then the unary operators and postfix . [] ().
#include "interpreter/debug/expression_parser.hpp"

#include <bit>
#include <cctype>
#include <cstdlib>

namespace pipette::interp::debug {

namespace {

struct Token {
  enum class Kind : uint8_t { End, Name, Number, Punct } kind = Kind::End;
  std::string text;
  uint32_t position = 0;
};

std::vector<Token> tokenize(std::string_view s) {
  static const char* const kPunct[] = {"<<=", ">>=", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^",
                                       "++", "--", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^="};
  std::vector<Token> out;
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (std::isspace(c)) { ++i; continue; }
    Token t;
    t.position = static_cast<uint32_t>(i);
    if (std::isalpha(c) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      if (j < s.size() && s[j] == '@')  // name@LINE: the variable of that name declared on LINE
        for (++j; j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]));) ++j;
      t = {Token::Kind::Name, std::string(s.substr(i, j - i)), t.position};
      i = j;
    } else if (std::isdigit(c) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
                              ((s[j] == '+' || s[j] == '-') && (s[j - 1] == 'e' || s[j - 1] == 'E') &&
                               s.substr(i, 2) != "0x")))
        ++j;
      t = {Token::Kind::Number, std::string(s.substr(i, j - i)), t.position};
      i = j;
    } else {
      std::string punct(1, s[i]);
      for (const char* p : kPunct)
        if (s.substr(i, std::char_traits<char>::length(p)) == p) {
          punct = p;
          break;
        }
      if (std::string_view("+-*/%<>=!~&|^?:()[].,").find(s[i]) == std::string_view::npos)
        throw ExpressionError(std::string("unexpected character '") + s[i] + "'", t.position);
      t = {Token::Kind::Punct, punct, t.position};
      i += punct.size();
    }
    out.push_back(std::move(t));
  }
  out.push_back({Token::Kind::End, "", static_cast<uint32_t>(s.size())});
  return out;
}

// GLSL numeric literals: 1, 0x1F, 017 (octal), 1u; 1.0, .5, 1e3, 2.5f.
Expr numberLiteral(const Token& t) {
  Expr e;
  e.kind = Expr::Kind::Literal;
  e.text = t.text;
  e.position = t.position;
  std::string text = t.text;
  const bool hex = text.size() > 1 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const bool isFloat = !hex && text.find_first_of(".eEfF") != std::string::npos;
  if (isFloat) {
    while (!text.empty() && (text.back() == 'f' || text.back() == 'F')) text.pop_back();
    if (text.size() > 1 && (text.substr(text.size() - 2) == "lf" || text.substr(text.size() - 2) == "LF"))
      text.resize(text.size() - 2);
    char* end = nullptr;
    const float f = std::strtof(text.c_str(), &end);
    if (end != text.c_str() + text.size()) throw ExpressionError("'" + t.text + "' is not a number", t.position);
    e.literal = std::bit_cast<uint32_t>(f);
    e.literalKind = 4;
    return e;
  }
  const bool isUnsigned = !text.empty() && (text.back() == 'u' || text.back() == 'U');
  if (isUnsigned) text.pop_back();
  char* end = nullptr;
  const int base = hex ? 16 : (text.size() > 1 && text[0] == '0') ? 8 : 10;
  const unsigned long long value = std::strtoull(text.c_str() + (hex ? 2 : 0), &end, base);
  if (end != text.c_str() + text.size() || value > 0xffffffffull)
    throw ExpressionError("'" + t.text + "' is not a 32-bit integer", t.position);
  e.literal = static_cast<uint32_t>(value);
  e.literalKind = isUnsigned ? 3 : 2;
  return e;
}

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  Expr parseAll() {
    Expr e = expression();
    if (peek().kind != Token::Kind::End)
      throw ExpressionError("unexpected '" + peek().text + "' after the expression", peek().position);
    return e;
  }

 private:
  const Token& peek() const { return tokens_[at_]; }
  bool accept(std::string_view punct) {
    if (peek().kind != Token::Kind::Punct || peek().text != punct) return false;
    ++at_;
    return true;
  }
  void expect(std::string_view punct) {
    if (!accept(punct))
      throw ExpressionError("expected '" + std::string(punct) + "'" +
                                (peek().kind == Token::Kind::End ? " at the end" : " before '" + peek().text + "'"),
                            peek().position);
  }

  Expr expression() {
    if (tokens_.size() > 1 && peek().kind == Token::Kind::End) throw ExpressionError("empty expression", 0);
    Expr condition = binary(0);
    if (peek().kind == Token::Kind::Punct && peek().text.back() == '=' && peek().text != "==" &&
        peek().text != "!=" && peek().text != "<=" && peek().text != ">=")
      throw ExpressionError("an expression to print cannot assign ('" + peek().text + "')", peek().position);
    if (!accept("?")) return condition;
    Expr e;
    e.kind = Expr::Kind::Ternary;
    e.position = condition.position;
    Expr then = expression();
    expect(":");
    Expr otherwise = expression();
    e.args = {std::move(condition), std::move(then), std::move(otherwise)};
    return e;
  }

  // Binary operators by precedence level, loosest first.
  static int precedence(const std::string& op) {
    static const char* const kLevels[][4] = {{"||"}, {"^^"}, {"&&"}, {"|"}, {"^"}, {"&"}, {"==", "!="},
                                             {"<", ">", "<=", ">="}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
    for (int level = 0; level < 11; ++level)
      for (const char* o : kLevels[level])
        if (o && op == o) return level;
    return -1;
  }

  Expr binary(int level) {
    if (level == 11) return unary();
    Expr left = binary(level + 1);
    while (peek().kind == Token::Kind::Punct && precedence(peek().text) == level) {
      Expr e;
      e.kind = Expr::Kind::Binary;
      e.text = peek().text;
      e.position = peek().position;
      ++at_;
      e.args = {std::move(left), binary(level + 1)};
      left = std::move(e);
    }
    return left;
  }

  Expr unary() {
    const Token& t = peek();
    if (t.kind == Token::Kind::Punct && (t.text == "++" || t.text == "--"))
      throw ExpressionError("an expression to print cannot change a variable ('" + t.text + "')", t.position);
    if (t.kind == Token::Kind::Punct && (t.text == "-" || t.text == "+" || t.text == "!" || t.text == "~")) {
      Expr e;
      e.kind = Expr::Kind::Unary;
      e.text = t.text;
      e.position = t.position;
      ++at_;
      e.args = {unary()};
      return e;
    }
    return postfix(primary());
  }

  std::vector<Expr> arguments() {
    std::vector<Expr> args;
    if (accept(")")) return args;
    if (peek().kind == Token::Kind::Name && peek().text == "void" && tokens_[at_ + 1].text == ")") {
      at_ += 2;
      return args;
    }
    do args.push_back(expression());
    while (accept(","));
    expect(")");
    return args;
  }

  Expr primary() {
    const Token t = peek();
    if (t.kind == Token::Kind::Number) {
      ++at_;
      return numberLiteral(t);
    }
    if (t.kind == Token::Kind::Name) {
      ++at_;
      Expr e;
      e.position = t.position;
      e.text = t.text;
      if (t.text == "true" || t.text == "false") {
        e.kind = Expr::Kind::Literal;
        e.literal = t.text == "true";
        e.literalKind = 1;
        return e;
      }
      // T[N](...) and T[](...): an array constructor.
      if (peek().text == "[" && (tokens_[at_ + 1].text == "]" ||
                                 (tokens_[at_ + 1].kind == Token::Kind::Number && tokens_[at_ + 2].text == "]" &&
                                  tokens_[at_ + 3].text == "("))) {
        ++at_;
        e.arraySize = accept("]") ? 0 : int32_t(numberLiteral(tokens_[at_++]).literal);
        if (e.arraySize) expect("]");
        expect("(");
        e.kind = Expr::Kind::Call;
        e.args = arguments();
        return e;
      }
      if (accept("(")) {
        e.kind = Expr::Kind::Call;
        e.args = arguments();
        return e;
      }
      e.kind = Expr::Kind::Name;
      return e;
    }
    if (accept("(")) {
      Expr e = expression();
      expect(")");
      return e;
    }
    if (t.kind == Token::Kind::End) throw ExpressionError("the expression ends too early", t.position);
    throw ExpressionError("unexpected '" + t.text + "'", t.position);
  }

  Expr postfix(Expr e) {
    for (;;) {
      const uint32_t position = peek().position;
      if (accept(".")) {
        if (peek().kind != Token::Kind::Name) throw ExpressionError("expected a member name after '.'", peek().position);
        Expr m;
        m.kind = Expr::Kind::Member;
        m.text = peek().text;
        m.position = position;
        ++at_;
        if (accept("(")) {
          if (m.text != "length" || !accept(")"))
            throw ExpressionError("the only method GLSL has is length()", position);
          m.kind = Expr::Kind::Method;
        }
        m.args = {std::move(e)};
        e = std::move(m);
      } else if (accept("[")) {
        Expr index;
        index.kind = Expr::Kind::Index;
        index.position = position;
        index.args = {std::move(e), expression()};
        expect("]");
        e = std::move(index);
      } else if (peek().text == "++" || peek().text == "--") {
        throw ExpressionError("an expression to print cannot change a variable ('" + peek().text + "')", position);
      } else {
        return e;
      }
    }
  }

  std::vector<Token> tokens_;
  size_t at_ = 0;
};

}  // namespace

Expr parseExpression(std::string_view text) {
  std::vector<Token> tokens = tokenize(text);
  if (tokens.size() == 1) throw ExpressionError("empty expression", 0);
  return Parser(std::move(tokens)).parseAll();
}

}  // namespace pipette::interp::debug
