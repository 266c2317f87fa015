// GLSL expressions as a debugger's `print`, watch and hover take them: literals, names (and
// `name@LINE` for one of two shadowing variables), members, swizzles, indexing, calls and
// constructors, and every GLSL operator with GLSL's precedence. Parsing only; the expression
// compiler (expression_compiler.hpp) gives the tree its types and runs it.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pipette::interp::debug {

struct Expr {
  enum class Kind : uint8_t {
    Literal,   // text: as written; literal holds the word, literalKind its scalar kind
    Name,      // text: the name (with any @LINE)
    Unary,     // text: "-", "+", "!", "~"; args[0]
    Binary,    // text: the operator; args[0], args[1]
    Ternary,   // args: condition, then, else
    Call,      // text: function or type name; arraySize for T[N](...) (0: T[](...), -1: no []); args
    Member,    // text: member or swizzle; args[0]
    Method,    // text: "length"; args[0]
    Index,     // args[0][args[1]]
  };
  Kind kind = Kind::Literal;
  std::string text;
  std::vector<Expr> args;
  uint32_t position = 0;  // offset in the source text, for messages
  uint32_t literal = 0;
  uint8_t literalKind = 0;  // 1 bool, 2 int, 3 uint, 4 float (as ScalarKind)
  int32_t arraySize = -1;
};

// A parse error, or a type error the compiler finds, with where it is.
struct ExpressionError : std::runtime_error {
  ExpressionError(const std::string& message, uint32_t position)
      : std::runtime_error(message), position(position) {}
  uint32_t position;
};

// Throws ExpressionError.
Expr parseExpression(std::string_view text);

}  // namespace pipette::interp::debug
