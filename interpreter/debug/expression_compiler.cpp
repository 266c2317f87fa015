// The expression compiler's core: names become constants holding the recorded values, and
// GLSL's operators become the instructions glslang would emit for them (a vector times a
// scalar is OpVectorTimesScalar, a vector plus a scalar splats the scalar first, int meets
// float by converting the int), so the engine computes what the shader would.
#include "interpreter/debug/expression_compiler.hpp"

#include <algorithm>

#include "interpreter/batch.hpp"

namespace pipette::interp::debug {

namespace {

bool isInteger(ScalarKind k) { return k == ScalarKind::Int || k == ScalarKind::UInt; }

// The index of each component a swizzle names (xyzw, rgba or stpq, not mixed), or empty.
std::vector<uint32_t> swizzleIndices(const std::string& s) {
  static const char* const kSets[] = {"xyzw", "rgba", "stpq"};
  for (const char* set : kSets) {
    std::vector<uint32_t> indices;
    for (char c : s) {
      const char* at = std::strchr(set, c);
      if (!at || !c) break;
      indices.push_back(uint32_t(at - set));
    }
    if (indices.size() == s.size() && !s.empty() && s.size() <= 4) return indices;
  }
  return {};
}

}  // namespace

void ExpressionCompiler::fail(const std::string& message, uint32_t at) const { throw ExpressionError(message, at); }

std::string ExpressionCompiler::suggestion(const std::string& name, const std::vector<std::string>& candidates) const {
  if (!suggest_) return "";
  std::string closest = suggest_(name, candidates);
  return closest.empty() ? "" : "; did you mean '" + closest + "'?";
}

Value ExpressionCompiler::evaluate(const Expr& e) {
  if (std::optional<Value> v = direct(e)) return *v;
  const Operand result = compile(e);
  if (result.type.kind == GlslType::Kind::Opaque || result.type.kind == GlslType::Kind::Void)
    fail("the expression has no value to print", e.position);
  std::vector<uint32_t> words = b_.finish(b_.type(result.type), result.id);
  DecodeResult decoded = decodeModule(words);
  if (decoded.error) fail("internal error: the evaluator wrote SPIR-V the engine refuses: " + decoded.error->message, 0);
  Batch batch(decoded.module);
  RunResult run = batch.run(1u);
  if (!run.ok) fail(run.error, 0);
  const InterfaceVariable& out = decoded.module->outputs.at(0);
  Value value{result.type, std::vector<uint32_t>(result.type.words)};
  for (uint32_t c = 0; c < result.type.words; ++c) value.words[c] = batch.words(out.memoryOffset)[c * kLanes];
  return value;
}

std::optional<Value> ExpressionCompiler::direct(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Name:
      return scope_.valueOf(e.text);
    case Expr::Kind::Member: {
      std::optional<Value> base = direct(e.args[0]);
      if (!base) return std::nullopt;
      const GlslType& t = base->type;
      if (t.kind == GlslType::Kind::Struct) {
        auto it = std::find(t.memberNames.begin(), t.memberNames.end(), e.text);
        if (it == t.memberNames.end()) return std::nullopt;
        const size_t i = size_t(it - t.memberNames.begin());
        return Value{t.members[i], std::vector<uint32_t>(base->words.begin() + t.memberOffsets[i],
                                                         base->words.begin() + t.memberOffsets[i] + t.members[i].words)};
      }
      std::vector<uint32_t> indices = swizzleIndices(e.text);
      if ((t.kind != GlslType::Kind::Vector && t.kind != GlslType::Kind::Scalar) || indices.empty()) return std::nullopt;
      Value v{GlslType::vectorOf(t.scalar, uint32_t(indices.size())), {}};
      for (uint32_t i : indices) {
        if (i >= t.words) return std::nullopt;
        v.words.push_back(base->words[i]);
      }
      return v;
    }
    case Expr::Kind::Index: {
      const Expr& i = e.args[1];
      if (i.kind != Expr::Kind::Literal || (i.literalKind != 2 && i.literalKind != 3)) return std::nullopt;
      std::optional<Value> base = direct(e.args[0]);
      if (!base || base->type.members.empty() || base->type.kind == GlslType::Kind::Struct ||
          i.literal >= base->type.count)
        return std::nullopt;
      const GlslType& element = base->type.element();
      return Value{element, std::vector<uint32_t>(base->words.begin() + i.literal * element.words,
                                                  base->words.begin() + (i.literal + 1) * element.words)};
    }
    default:
      return std::nullopt;
  }
}

ExpressionCompiler::Operand ExpressionCompiler::compile(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Literal: return literal(e);
    case Expr::Kind::Name: return name(e);
    case Expr::Kind::Unary: return unary(e);
    case Expr::Kind::Binary: return binary(e);
    case Expr::Kind::Ternary: return ternary(e);
    case Expr::Kind::Call: return call(e);
    case Expr::Kind::Member: return member(e);
    case Expr::Kind::Method: return method(e);
    case Expr::Kind::Index: return index(e);
  }
  fail("unsupported expression", e.position);
}

ExpressionCompiler::Operand ExpressionCompiler::literal(const Expr& e) {
  Operand o = scalarConstant(static_cast<ScalarKind>(e.literalKind), e.literal);
  if (e.literalKind == 2) o.constant = int32_t(e.literal);
  if (e.literalKind == 3) o.constant = e.literal;
  return o;
}

ExpressionCompiler::Operand ExpressionCompiler::name(const Expr& e) {
  std::optional<Value> v = scope_.valueOf(e.text);
  if (!v) {
    if (typeNamed(e.text) || isBuiltinName(e.text))
      fail("'" + e.text + "' is a " + (isBuiltinName(e.text) ? "function" : "type") + "; call it with ( )", e.position);
    fail("no variable '" + e.text + "' here" + suggestion(e.text, scope_.names()), e.position);
  }
  if (v->type.kind == GlslType::Kind::Opaque)
    fail("'" + e.text + "' is a " + v->type.name + ": it can be printed, not computed with", e.position);
  return constantOf(*v);
}

ExpressionCompiler::Operand ExpressionCompiler::unary(const Expr& e) {
  Operand a = compile(e.args[0]);
  const GlslType& t = a.type;
  if (e.text == "+" && t.isNumeric() && t.scalar != ScalarKind::Bool) return a;
  if (e.text == "-" && t.isNumeric() && t.scalar != ScalarKind::Bool) {
    if (t.kind == GlslType::Kind::Matrix) return columnwise("-", scalarConstant(ScalarKind::Float, 0), a, e.position);
    Operand r = emit(t.scalar == ScalarKind::Float ? spv::OpFNegate : spv::OpSNegate, t, {a.id});
    if (a.constant) r.constant = -*a.constant;
    return r;
  }
  if (e.text == "!" && t.kind == GlslType::Kind::Scalar && t.scalar == ScalarKind::Bool)
    return emit(spv::OpLogicalNot, t, {a.id});
  if (e.text == "~" && t.isNumeric() && isInteger(t.scalar) && t.kind != GlslType::Kind::Matrix)
    return emit(spv::OpNot, t, {a.id});
  fail("'" + e.text + "' does not apply to " + t.name, e.position);
}

ExpressionCompiler::Operand ExpressionCompiler::binary(const Expr& e) {
  Operand a = compile(e.args[0]), b = compile(e.args[1]);
  const std::string& op = e.text;
  if (op == "+" || op == "-" || op == "*" || op == "/" || op == "%") return arithmetic(op, a, b, e.position);
  if (op == "&" || op == "|" || op == "^" || op == "<<" || op == ">>") return bitwise(op, a, b, e.position);
  if (op == "<" || op == ">" || op == "<=" || op == ">=") return compare(op, a, b, e.position);
  if (op == "==" || op == "!=") {
    if (a.type.isNumeric() && b.type.isNumeric() && a.type.scalar != b.type.scalar) {
      const ScalarKind k = commonKind(a, b, e.position);
      a = convert(a, k, e.position);
      b = convert(b, k, e.position);
    }
    if (a.type != b.type) fail("cannot compare " + a.type.name + " with " + b.type.name, e.position);
    Operand same = equals(a, b);
    return op == "==" ? same : emit(spv::OpLogicalNot, same.type, {same.id});
  }
  return logical(op, a, b, e.position);
}

ExpressionCompiler::Operand ExpressionCompiler::ternary(const Expr& e) {
  Operand c = compile(e.args[0]), a = compile(e.args[1]), b = compile(e.args[2]);
  if (c.type.kind != GlslType::Kind::Scalar || c.type.scalar != ScalarKind::Bool)
    fail("the condition of ?: must be a bool, not " + c.type.name, e.position);
  if (a.type.isNumeric() && b.type.isNumeric() && a.type.scalar != b.type.scalar) {
    const ScalarKind k = commonKind(a, b, e.position);
    a = convert(a, k, e.position);
    b = convert(b, k, e.position);
  }
  if (a.type != b.type) fail("the two sides of ?: differ: " + a.type.name + " and " + b.type.name, e.position);
  return select(c, a, b);
}

ExpressionCompiler::Operand ExpressionCompiler::arithmetic(const std::string& op, Operand a, Operand b, uint32_t at) {
  if (!a.type.isNumeric() || !b.type.isNumeric() || a.type.scalar == ScalarKind::Bool || b.type.scalar == ScalarKind::Bool)
    fail("'" + op + "' needs numbers, not " + a.type.name + " and " + b.type.name, at);
  const ScalarKind k = commonKind(a, b, at);
  a = convert(a, k, at);
  b = convert(b, k, at);
  const GlslType::Kind ka = a.type.kind, kb = b.type.kind;
  using K = GlslType::Kind;
  if (op == "%" && k == ScalarKind::Float) fail("'%' is for integers; use mod() for floats", at);
  if (op == "*" && (ka == K::Matrix || kb == K::Matrix)) {
    auto mismatch = [&] { fail("cannot multiply " + a.type.name + " by " + b.type.name, at); };
    if (ka == K::Matrix && kb == K::Matrix) {
      if (a.type.count != b.type.rows) mismatch();
      return emit(spv::OpMatrixTimesMatrix, GlslType::matrixOf(b.type.count, a.type.rows), {a.id, b.id});
    }
    if (ka == K::Matrix && kb == K::Vector) {
      if (b.type.count != a.type.count) mismatch();
      return emit(spv::OpMatrixTimesVector, GlslType::vectorOf(k, a.type.rows), {a.id, b.id});
    }
    if (ka == K::Vector && kb == K::Matrix) {
      if (a.type.count != b.type.rows) mismatch();
      return emit(spv::OpVectorTimesMatrix, GlslType::vectorOf(k, b.type.count), {a.id, b.id});
    }
    if (ka == K::Scalar) return emit(spv::OpMatrixTimesScalar, b.type, {b.id, a.id});
    if (kb == K::Scalar) return emit(spv::OpMatrixTimesScalar, a.type, {a.id, b.id});
  }
  if (ka == K::Matrix || kb == K::Matrix) return columnwise(op, a, b, at);
  if (ka == K::Vector && kb == K::Vector && a.type.count != b.type.count)
    fail("'" + op + "' needs vectors of one size, not " + a.type.name + " and " + b.type.name, at);
  if (op == "*" && k == ScalarKind::Float && ka != kb)  // glslang's form for vector * scalar
    return ka == K::Vector ? emit(spv::OpVectorTimesScalar, a.type, {a.id, b.id})
                           : emit(spv::OpVectorTimesScalar, b.type, {b.id, a.id});
  if (ka == K::Scalar && kb == K::Vector) a = splat(a, b.type.count);
  if (kb == K::Scalar && ka == K::Vector) b = splat(b, a.type.count);
  const bool f = k == ScalarKind::Float, s = k == ScalarKind::Int;
  spv::Op code = op == "+" ? (f ? spv::OpFAdd : spv::OpIAdd)
               : op == "-" ? (f ? spv::OpFSub : spv::OpISub)
               : op == "*" ? (f ? spv::OpFMul : spv::OpIMul)
               : op == "/" ? (f ? spv::OpFDiv : s ? spv::OpSDiv : spv::OpUDiv)
                           : (s ? spv::OpSMod : spv::OpUMod);
  return emit(code, a.type, {a.id, b.id});
}

// Matrix +, -, / (and with a scalar): column by column, as glslang emits them.
ExpressionCompiler::Operand ExpressionCompiler::columnwise(const std::string& op, const Operand& a, const Operand& b,
                                                           uint32_t at) {
  const GlslType& m = a.type.kind == GlslType::Kind::Matrix ? a.type : b.type;
  if (a.type.kind == GlslType::Kind::Matrix && b.type.kind == GlslType::Kind::Matrix && a.type != b.type)
    fail("'" + op + "' needs matrices of one size, not " + a.type.name + " and " + b.type.name, at);
  if (a.type.kind == GlslType::Kind::Vector || b.type.kind == GlslType::Kind::Vector)
    fail("'" + op + "' does not combine " + a.type.name + " and " + b.type.name, at);
  std::vector<uint32_t> columns;
  for (uint32_t c = 0; c < m.count; ++c) {
    Operand ca = a.type.kind == GlslType::Kind::Matrix ? extract(a, c) : splat(a, m.rows);
    Operand cb = b.type.kind == GlslType::Kind::Matrix ? extract(b, c) : splat(b, m.rows);
    columns.push_back(arithmetic(op == "*" ? "*" : op, ca, cb, at).id);
  }
  return emit(spv::OpCompositeConstruct, m, columns);
}

ExpressionCompiler::Operand ExpressionCompiler::bitwise(const std::string& op, Operand a, Operand b, uint32_t at) {
  auto integer = [](const Operand& o) {
    return (o.type.kind == GlslType::Kind::Scalar || o.type.kind == GlslType::Kind::Vector) && isInteger(o.type.scalar);
  };
  if (!integer(a) || !integer(b)) fail("'" + op + "' needs integers, not " + a.type.name + " and " + b.type.name, at);
  const bool shift = op == "<<" || op == ">>";
  if (!shift && a.type.scalar != b.type.scalar) {
    const ScalarKind k = commonKind(a, b, at);
    a = convert(a, k, at);
    b = convert(b, k, at);
  }
  if (a.type.kind == GlslType::Kind::Vector && b.type.kind == GlslType::Kind::Scalar) b = splat(b, a.type.count);
  if (!shift && a.type.kind == GlslType::Kind::Scalar && b.type.kind == GlslType::Kind::Vector) a = splat(a, b.type.count);
  if (a.type.count != b.type.count) fail("'" + op + "' needs operands of one size", at);
  spv::Op code = op == "&" ? spv::OpBitwiseAnd : op == "|" ? spv::OpBitwiseOr : op == "^" ? spv::OpBitwiseXor
               : op == "<<" ? spv::OpShiftLeftLogical
               : a.type.scalar == ScalarKind::Int ? spv::OpShiftRightArithmetic : spv::OpShiftRightLogical;
  return emit(code, a.type, {a.id, b.id});
}

ExpressionCompiler::Operand ExpressionCompiler::compare(const std::string& op, Operand a, Operand b, uint32_t at) {
  if (a.type.kind != GlslType::Kind::Scalar || b.type.kind != GlslType::Kind::Scalar ||
      a.type.scalar == ScalarKind::Bool || b.type.scalar == ScalarKind::Bool)
    fail("'" + op + "' compares numbers, not " + a.type.name + " and " + b.type.name +
             " (lessThan() and the others compare vectors)", at);
  const ScalarKind k = commonKind(a, b, at);
  a = convert(a, k, at);
  b = convert(b, k, at);
  const int which = op == "<" ? 0 : op == ">" ? 1 : op == "<=" ? 2 : 3;
  static const spv::Op kFloat[] = {spv::OpFOrdLessThan, spv::OpFOrdGreaterThan, spv::OpFOrdLessThanEqual, spv::OpFOrdGreaterThanEqual};
  static const spv::Op kInt[] = {spv::OpSLessThan, spv::OpSGreaterThan, spv::OpSLessThanEqual, spv::OpSGreaterThanEqual};
  static const spv::Op kUInt[] = {spv::OpULessThan, spv::OpUGreaterThan, spv::OpULessThanEqual, spv::OpUGreaterThanEqual};
  const spv::Op code = k == ScalarKind::Float ? kFloat[which] : k == ScalarKind::Int ? kInt[which] : kUInt[which];
  return emit(code, GlslType::scalarOf(ScalarKind::Bool), {a.id, b.id});
}

// a == b for any two values of one type: component by component, all of them.
ExpressionCompiler::Operand ExpressionCompiler::equals(const Operand& a, const Operand& b) {
  const GlslType boolean = GlslType::scalarOf(ScalarKind::Bool);
  const GlslType& t = a.type;
  if (t.kind == GlslType::Kind::Scalar || t.kind == GlslType::Kind::Vector) {
    const spv::Op code = t.scalar == ScalarKind::Float ? spv::OpFOrdEqual
                       : t.scalar == ScalarKind::Bool ? spv::OpLogicalEqual : spv::OpIEqual;
    Operand each = emit(code, GlslType::vectorOf(ScalarKind::Bool, t.count), {a.id, b.id});
    return t.kind == GlslType::Kind::Scalar ? each : emit(spv::OpAll, boolean, {each.id});
  }
  const uint32_t parts = t.kind == GlslType::Kind::Struct ? uint32_t(t.members.size()) : t.count;
  Operand all = scalarConstant(ScalarKind::Bool, 1);
  for (uint32_t i = 0; i < parts; ++i) {
    Operand same = equals(extract(a, i), extract(b, i));
    all = emit(spv::OpLogicalAnd, boolean, {all.id, same.id});
  }
  return all;
}

ExpressionCompiler::Operand ExpressionCompiler::logical(const std::string& op, const Operand& a, const Operand& b,
                                                        uint32_t at) {
  const GlslType boolean = GlslType::scalarOf(ScalarKind::Bool);
  if (a.type != boolean || b.type != boolean)
    fail("'" + op + "' needs two bools, not " + a.type.name + " and " + b.type.name, at);
  const spv::Op code = op == "&&" ? spv::OpLogicalAnd : op == "||" ? spv::OpLogicalOr : spv::OpLogicalNotEqual;
  return emit(code, boolean, {a.id, b.id});
}

ExpressionCompiler::Operand ExpressionCompiler::member(const Expr& e) {
  Operand base = compile(e.args[0]);
  const GlslType& t = base.type;
  if (t.kind == GlslType::Kind::Struct) {
    auto it = std::find(t.memberNames.begin(), t.memberNames.end(), e.text);
    if (it == t.memberNames.end())
      fail(t.name + " has no member '" + e.text + "'" + suggestion(e.text, t.memberNames), e.position);
    return extract(base, uint32_t(it - t.memberNames.begin()));
  }
  if (t.kind != GlslType::Kind::Vector && t.kind != GlslType::Kind::Scalar)
    fail(t.name + " has no members or components ('." + e.text + "')", e.position);
  std::vector<uint32_t> indices = swizzleIndices(e.text);
  if (indices.empty()) fail("'." + e.text + "' is not a swizzle (use x y z w, r g b a or s t p q)", e.position);
  for (uint32_t i : indices)
    if (i >= std::max<uint32_t>(t.count, 1)) fail(t.name + " has no component '" + e.text + "'", e.position);
  if (indices.size() == 1) return t.kind == GlslType::Kind::Scalar ? base : extract(base, indices[0]);
  if (t.kind == GlslType::Kind::Scalar) return splat(base, uint32_t(indices.size()));
  std::vector<uint32_t> operands = {base.id, base.id};
  operands.insert(operands.end(), indices.begin(), indices.end());
  return emit(spv::OpVectorShuffle, GlslType::vectorOf(t.scalar, uint32_t(indices.size())), operands);
}

ExpressionCompiler::Operand ExpressionCompiler::method(const Expr& e) {
  Operand base = compile(e.args[0]);
  const GlslType& t = base.type;
  if (t.kind != GlslType::Kind::Array && t.kind != GlslType::Kind::Vector && t.kind != GlslType::Kind::Matrix)
    fail(t.name + " has no length()", e.position);
  return scalarConstant(ScalarKind::Int, t.count);
}

// a[i]: a constant index is a fixed part; a computed one reads a vector component directly
// and an array element or matrix column through a variable, as glslang does.
ExpressionCompiler::Operand ExpressionCompiler::index(const Expr& e) {
  Operand base = compile(e.args[0]), i = compile(e.args[1]);
  const GlslType& t = base.type;
  if (t.kind != GlslType::Kind::Array && t.kind != GlslType::Kind::Vector && t.kind != GlslType::Kind::Matrix)
    fail(t.name + " cannot be indexed", e.position);
  if (i.type.kind != GlslType::Kind::Scalar || !isInteger(i.type.scalar))
    fail("an index must be an int or a uint, not " + i.type.name, e.args[1].position);
  if (i.constant) {
    if (*i.constant < 0 || *i.constant >= int64_t(t.count))
      fail("index " + std::to_string(*i.constant) + " is out of range for " + t.name, e.args[1].position);
    return extract(base, uint32_t(*i.constant));
  }
  const GlslType& element = t.element();
  if (t.kind == GlslType::Kind::Vector) return emit(spv::OpVectorExtractDynamic, element, {base.id, i.id});
  const uint32_t variable = b_.localVariable(b_.type(t));
  b_.opWithoutResult(spv::OpStore, {variable, base.id});
  const uint32_t pointer = b_.op(spv::OpAccessChain, b_.pointerType(spv::StorageClassFunction, b_.type(element)),
                                 {variable, i.id});
  return emit(spv::OpLoad, element, {pointer});
}

// ---- Conversions and pieces --------------------------------------------------------------

ExpressionCompiler::Operand ExpressionCompiler::emit(spv::Op op, const GlslType& type,
                                                     const std::vector<uint32_t>& operands) {
  return Operand{type, b_.op(op, b_.type(type), operands), std::nullopt};
}

ExpressionCompiler::Operand ExpressionCompiler::constantOf(const Value& v) {
  return Operand{v.type, b_.constant(v.type, v.words), std::nullopt};
}

ExpressionCompiler::Operand ExpressionCompiler::scalarConstant(ScalarKind kind, uint32_t word) {
  return Operand{GlslType::scalarOf(kind), b_.constantScalar(kind, word), std::nullopt};
}

// GLSL's implicit conversions: int to uint, and either to float.
ScalarKind ExpressionCompiler::commonKind(const Operand& a, const Operand& b, uint32_t at) const {
  const ScalarKind x = a.type.scalar, y = b.type.scalar;
  if (x == y) return x;
  if (x == ScalarKind::Bool || y == ScalarKind::Bool)
    fail("a bool does not mix with " + std::string(x == ScalarKind::Bool ? b.type.name : a.type.name) +
             " (convert it: float(b))", at);
  if (x == ScalarKind::Float || y == ScalarKind::Float) return ScalarKind::Float;
  return ScalarKind::UInt;
}

ExpressionCompiler::Operand ExpressionCompiler::convert(const Operand& a, ScalarKind to, uint32_t at) {
  const ScalarKind from = a.type.scalar;
  if (from == to) return a;
  if (!a.type.isNumeric() || (a.type.kind == GlslType::Kind::Matrix))
    fail("cannot convert " + a.type.name + " to " + scalarName(to), at);
  const GlslType type = GlslType::vectorOf(to, a.type.count);
  if (to == ScalarKind::Bool) {  // b = x != 0
    Operand zero = splat(scalarConstant(from, 0), a.type.count);
    return emit(from == ScalarKind::Float ? spv::OpFUnordNotEqual : spv::OpINotEqual, type, {a.id, zero.id});
  }
  if (from == ScalarKind::Bool) {  // b ? 1 : 0
    const uint32_t one = to == ScalarKind::Float ? std::bit_cast<uint32_t>(1.0f) : 1u;
    return select(a, splat(scalarConstant(to, one), a.type.count), splat(scalarConstant(to, 0), a.type.count));
  }
  spv::Op code = to == ScalarKind::Float ? (from == ScalarKind::Int ? spv::OpConvertSToF : spv::OpConvertUToF)
               : from == ScalarKind::Float ? (to == ScalarKind::Int ? spv::OpConvertFToS : spv::OpConvertFToU)
                                           : spv::OpBitcast;
  Operand r = emit(code, type, {a.id});
  if (a.constant && from != ScalarKind::Float && to != ScalarKind::Float) r.constant = a.constant;
  return r;
}

ExpressionCompiler::Operand ExpressionCompiler::splat(const Operand& scalar, uint32_t size) {
  if (size <= 1) return scalar;
  return emit(spv::OpCompositeConstruct, GlslType::vectorOf(scalar.type.scalar, size),
              std::vector<uint32_t>(size, scalar.id));
}

ExpressionCompiler::Operand ExpressionCompiler::extract(const Operand& a, uint32_t index) {
  const GlslType& t = a.type;
  const GlslType& part = t.kind == GlslType::Kind::Struct ? t.members[index] : t.element();
  return emit(spv::OpCompositeExtract, part, {a.id, index});
}

ExpressionCompiler::Operand ExpressionCompiler::select(const Operand& condition, const Operand& a, const Operand& b) {
  return emit(spv::OpSelect, a.type, {condition.id, a.id, b.id});
}

// ---- The evaluator's entry points --------------------------------------------------------

Evaluation evaluateExpression(std::string_view text, const NameScope& scope, const NameSuggester& suggest) {
  Evaluation result;
  try {
    Expr e = parseExpression(text);
    ExpressionCompiler compiler(scope, suggest);
    result.value = compiler.evaluate(e);
    result.ok = true;
  } catch (const ExpressionError& error) {
    result.error = error.what();
  }
  return result;
}

std::optional<Value> RecordingScope::valueOf(std::string_view name) const {
  const int32_t v = r_.resolveName(name, step_);
  if (v < 0) return std::nullopt;
  return r_.valueAt(uint32_t(v), step_);
}

std::vector<std::string> RecordingScope::names() const {
  std::vector<std::string> out;
  for (const ScopedVariable& v : r_.variablesInScope(step_)) out.push_back(r_.debugInfo().variables[v.variable].name);
  return out;
}

const GlslType* RecordingScope::structType(std::string_view name) const {
  for (const Variable& v : r_.debugInfo().variables) {
    // Struct types anywhere in a variable's type (a member, an array's element) count too.
    std::vector<const GlslType*> stack = {&v.type};
    while (!stack.empty()) {
      const GlslType* t = stack.back();
      stack.pop_back();
      if (t->kind == GlslType::Kind::Struct && t->name == name) return t;
      for (const GlslType& m : t->members) stack.push_back(&m);
    }
  }
  return nullptr;
}

}  // namespace pipette::interp::debug
