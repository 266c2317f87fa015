// Internal to the expression evaluator: gives a parsed expression GLSL's types and writes it as
// SPIR-V (spirv_builder.hpp). expression_compiler.cpp: names, operators, members, indexing,
// conversions. expression_calls.cpp: constructors and built-in functions.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "interpreter/debug/expression.hpp"
#include "interpreter/debug/expression_parser.hpp"
#include "interpreter/debug/glsl_builtins.hpp"
#include "interpreter/debug/spirv_builder.hpp"

namespace pipette::interp::debug {

class ExpressionCompiler {
 public:
  ExpressionCompiler(const NameScope& scope, const NameSuggester& suggest) : scope_(scope), suggest_(suggest) {}

  // The value of `e`, computed by the engine; throws ExpressionError.
  Value evaluate(const Expr& e);

 private:
  struct Operand {
    GlslType type;
    uint32_t id = 0;
    std::optional<int64_t> constant;  // an integer literal's value (for constant indices)
  };

  // Values read without running anything: names, members, swizzles, constant indices.
  std::optional<Value> direct(const Expr& e);

  Operand compile(const Expr& e);
  Operand name(const Expr& e);
  Operand literal(const Expr& e);
  Operand unary(const Expr& e);
  Operand binary(const Expr& e);
  Operand ternary(const Expr& e);
  Operand member(const Expr& e);
  Operand index(const Expr& e);
  Operand method(const Expr& e);

  Operand arithmetic(const std::string& op, Operand a, Operand b, uint32_t at);
  Operand columnwise(const std::string& op, const Operand& a, const Operand& b, uint32_t at);
  Operand bitwise(const std::string& op, Operand a, Operand b, uint32_t at);
  Operand compare(const std::string& op, Operand a, Operand b, uint32_t at);
  Operand equals(const Operand& a, const Operand& b);
  Operand logical(const std::string& op, const Operand& a, const Operand& b, uint32_t at);

  // expression_calls.cpp
  Operand call(const Expr& e);
  std::optional<GlslType> typeNamed(const std::string& name) const;
  Operand construct(const GlslType& type, std::vector<Operand> args, uint32_t at);
  Operand constructVector(const GlslType& type, std::vector<Operand> args, uint32_t at);
  Operand constructMatrix(const GlslType& type, std::vector<Operand> args, uint32_t at);
  Operand constructAggregate(const GlslType& type, std::vector<Operand> args, uint32_t at);
  Operand builtin(const Builtin& f, std::vector<Operand> args, uint32_t at);
  Operand genTypeBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at);
  Operand geometricBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at);
  Operand matrixBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at);
  Operand vectorBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at);
  Operand apply(const Builtin& f, ScalarKind kind, const GlslType& result, const std::vector<Operand>& args);

  // Conversions and pieces.
  Operand constantOf(const Value& v);
  Operand scalarConstant(ScalarKind kind, uint32_t word);
  Operand convert(const Operand& a, ScalarKind to, uint32_t at);
  Operand splat(const Operand& scalar, uint32_t size);
  Operand extract(const Operand& a, uint32_t index);
  Operand select(const Operand& condition, const Operand& a, const Operand& b);
  Operand emit(spv::Op op, const GlslType& type, const std::vector<uint32_t>& operands);
  Operand floatGenType(Operand a, const Builtin& f, uint32_t at);
  ScalarKind commonKind(const Operand& a, const Operand& b, uint32_t at) const;
  [[noreturn]] void fail(const std::string& message, uint32_t at) const;
  std::string suggestion(const std::string& name, const std::vector<std::string>& candidates) const;

  const NameScope& scope_;
  const NameSuggester& suggest_;
  SpirvBuilder b_;
};

}  // namespace pipette::interp::debug
