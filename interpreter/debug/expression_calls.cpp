// The expression compiler's calls: constructors (float(i), vec3(v.xy, 1.0), mat3(1.0),
// Light(p, c), float[3](...)) and GLSL's built-in functions, lowered to the instructions
// glslang emits for them (a scalar argument of min(vec3, float) is splatted first, dot of two
// floats is a multiplication, and so on).
#include <algorithm>
#include <bit>

#include <spirv/unified1/GLSL.std.450.h>

#include "interpreter/debug/expression_compiler.hpp"

namespace pipette::interp::debug {

namespace {

bool isGenType(const GlslType& t) {
  return (t.kind == GlslType::Kind::Scalar || t.kind == GlslType::Kind::Vector) && t.scalar != ScalarKind::Bool;
}

// Functions a shader can call that `print` cannot: they need the quad, a texture or the program.
bool needsMoreThanValues(const std::string& name) {
  static const char* const kNames[] = {"texture", "texture2D", "textureCube", "texture3D", "textureLod", "textureProj",
                                       "textureGrad", "textureOffset", "texelFetch", "textureSize", "textureQueryLod",
                                       "dFdx", "dFdy", "fwidth", "dFdxFine", "dFdyFine", "dFdxCoarse", "dFdyCoarse",
                                       "interpolateAtCentroid", "interpolateAtSample", "interpolateAtOffset"};
  return std::find(std::begin(kNames), std::end(kNames), name) != std::end(kNames);
}

std::string argumentList(const std::vector<GlslType>& types) {
  std::string out;
  for (size_t i = 0; i < types.size(); ++i) out += (i ? ", " : "") + types[i].name;
  return out;
}

}  // namespace

std::optional<GlslType> ExpressionCompiler::typeNamed(const std::string& name) const {
  if (name == "float") return GlslType::scalarOf(ScalarKind::Float);
  if (name == "int") return GlslType::scalarOf(ScalarKind::Int);
  if (name == "uint") return GlslType::scalarOf(ScalarKind::UInt);
  if (name == "bool") return GlslType::scalarOf(ScalarKind::Bool);
  for (ScalarKind k : {ScalarKind::Float, ScalarKind::Int, ScalarKind::UInt, ScalarKind::Bool})
    for (uint32_t n = 2; n <= 4; ++n)
      if (name == std::string(vectorPrefix(k)) + "vec" + std::to_string(n)) return GlslType::vectorOf(k, n);
  for (uint32_t c = 2; c <= 4; ++c)
    for (uint32_t r = 2; r <= 4; ++r)
      if (name == GlslType::matrixOf(c, r).name || name == "mat" + std::to_string(c) + "x" + std::to_string(r))
        return GlslType::matrixOf(c, r);
  if (const GlslType* s = scope_.structType(name)) return *s;
  return std::nullopt;
}

ExpressionCompiler::Operand ExpressionCompiler::call(const Expr& e) {
  if (needsMoreThanValues(e.text))
    fail(e.text + "() needs the quad or a texture, which print does not have (see `info quad`)", e.position);
  std::vector<Operand> args;
  for (const Expr& a : e.args) args.push_back(compile(a));
  if (std::optional<GlslType> type = typeNamed(e.text)) {
    if (e.arraySize < 0) return construct(*type, std::move(args), e.position);
    const uint32_t length = e.arraySize ? uint32_t(e.arraySize) : uint32_t(args.size());
    return constructAggregate(GlslType::arrayOf(*type, length), std::move(args), e.position);
  }
  if (e.arraySize >= 0) fail("'" + e.text + "' is not a type", e.position);
  if (const Builtin* f = findBuiltin(e.text, uint32_t(args.size()))) return builtin(*f, std::move(args), e.position);
  if (isBuiltinName(e.text))
    fail(e.text + "() does not take " + std::to_string(args.size()) + " argument" + (args.size() == 1 ? "" : "s"),
         e.position);
  std::vector<std::string> known;
  for (const Builtin& b : builtins()) known.emplace_back(b.name);
  fail("no function '" + e.text + "' to call here (print computes with GLSL's built-in functions, "
       "not the shader's own)" + suggestion(e.text, known), e.position);
}

ExpressionCompiler::Operand ExpressionCompiler::construct(const GlslType& type, std::vector<Operand> args, uint32_t at) {
  if (args.empty()) fail(type.name + "() needs arguments", at);
  switch (type.kind) {
    case GlslType::Kind::Scalar: {
      if (args.size() != 1 || !args[0].type.isNumeric())
        fail(type.name + "() takes one number or vector, not (" + argumentList({args[0].type}) + ")", at);
      Operand first = args[0].type.kind == GlslType::Kind::Scalar ? args[0]
                    : args[0].type.kind == GlslType::Kind::Matrix ? extract(extract(args[0], 0), 0)
                                                                  : extract(args[0], 0);
      return convert(first, type.scalar, at);
    }
    case GlslType::Kind::Vector: return constructVector(type, std::move(args), at);
    case GlslType::Kind::Matrix: return constructMatrix(type, std::move(args), at);
    default: return constructAggregate(type, std::move(args), at);
  }
}

// vecN(s) repeats s; otherwise the arguments' components are taken in order (column by column
// for a matrix) until N are there: vec4(v.xyz, 1.0), vec2(v4).
ExpressionCompiler::Operand ExpressionCompiler::constructVector(const GlslType& type, std::vector<Operand> args,
                                                                uint32_t at) {
  if (args.size() == 1 && args[0].type.kind == GlslType::Kind::Scalar)
    return splat(convert(args[0], type.scalar, at), type.count);
  std::vector<uint32_t> components;
  for (size_t i = 0; i < args.size(); ++i) {
    const Operand& a = args[i];
    if (!a.type.isNumeric()) fail(type.name + "() takes numbers and vectors, not " + a.type.name, at);
    if (components.size() >= type.count) fail("too many arguments to " + type.name + "()", at);
    for (uint32_t c = 0; c < a.type.components() && components.size() < type.count; ++c) {
      Operand part = a.type.kind == GlslType::Kind::Scalar ? a
                   : a.type.kind == GlslType::Kind::Vector ? extract(a, c)
                                                           : extract(extract(a, c / a.type.rows), c % a.type.rows);
      components.push_back(convert(part, type.scalar, at).id);
    }
  }
  if (components.size() < type.count)
    fail(type.name + "() needs " + std::to_string(type.count) + " components, the arguments have " +
             std::to_string(components.size()), at);
  return emit(spv::OpCompositeConstruct, type, components);
}

// matN(s) is s on the diagonal; matN(m) takes m's overlap and the identity elsewhere;
// otherwise the components fill the columns in order.
ExpressionCompiler::Operand ExpressionCompiler::constructMatrix(const GlslType& type, std::vector<Operand> args,
                                                                uint32_t at) {
  const uint32_t cols = type.count, rows = type.rows;
  const GlslType column = type.element();
  std::vector<uint32_t> columns;
  if (args.size() == 1 && (args[0].type.kind == GlslType::Kind::Scalar || args[0].type.kind == GlslType::Kind::Matrix)) {
    const Operand a = args[0].type.kind == GlslType::Kind::Scalar ? convert(args[0], ScalarKind::Float, at) : args[0];
    const Operand zero = scalarConstant(ScalarKind::Float, 0), one = scalarConstant(ScalarKind::Float, std::bit_cast<uint32_t>(1.0f));
    for (uint32_t c = 0; c < cols; ++c) {
      std::vector<uint32_t> parts;
      for (uint32_t r = 0; r < rows; ++r) {
        if (a.type.kind == GlslType::Kind::Scalar) parts.push_back(c == r ? a.id : zero.id);
        else if (c < a.type.count && r < a.type.rows) parts.push_back(extract(extract(a, c), r).id);
        else parts.push_back(c == r ? one.id : zero.id);
      }
      columns.push_back(emit(spv::OpCompositeConstruct, column, parts).id);
    }
    return emit(spv::OpCompositeConstruct, type, columns);
  }
  std::vector<Operand> flat;
  for (const Operand& a : args) {
    if (a.type.kind != GlslType::Kind::Scalar && a.type.kind != GlslType::Kind::Vector)
      fail(type.name + "() takes numbers and vectors here, not " + a.type.name, at);
    for (uint32_t c = 0; c < a.type.components(); ++c)
      flat.push_back(convert(a.type.kind == GlslType::Kind::Scalar ? a : extract(a, c), ScalarKind::Float, at));
  }
  if (flat.size() != cols * rows)
    fail(type.name + "() needs " + std::to_string(cols * rows) + " components, the arguments have " +
             std::to_string(flat.size()), at);
  for (uint32_t c = 0; c < cols; ++c) {
    std::vector<uint32_t> parts;
    for (uint32_t r = 0; r < rows; ++r) parts.push_back(flat[c * rows + r].id);
    columns.push_back(emit(spv::OpCompositeConstruct, column, parts).id);
  }
  return emit(spv::OpCompositeConstruct, type, columns);
}

// Light(p, c) and float[3](a, b, c): one argument per member or element, of its type.
ExpressionCompiler::Operand ExpressionCompiler::constructAggregate(const GlslType& type, std::vector<Operand> args,
                                                                   uint32_t at) {
  const bool isStruct = type.kind == GlslType::Kind::Struct;
  const size_t wanted = isStruct ? type.members.size() : type.count;
  if (args.size() != wanted)
    fail(type.name + "() takes " + std::to_string(wanted) + " arguments, not " + std::to_string(args.size()), at);
  std::vector<uint32_t> parts;
  for (size_t i = 0; i < args.size(); ++i) {
    const GlslType& want = isStruct ? type.members[i] : type.element();
    Operand a = args[i];
    if (a.type.isNumeric() && want.isNumeric() && a.type.scalar != want.scalar && a.type.count == want.count)
      a = convert(a, want.scalar, at);
    if (a.type != want)
      fail("argument " + std::to_string(i + 1) + " of " + type.name + "() must be " + want.name + ", not " + a.type.name, at);
    parts.push_back(a.id);
  }
  return emit(spv::OpCompositeConstruct, type, parts);
}

// ---- Built-in functions ------------------------------------------------------------------

ExpressionCompiler::Operand ExpressionCompiler::apply(const Builtin& f, ScalarKind kind, const GlslType& result,
                                                      const std::vector<Operand>& args) {
  const uint32_t code = kind == ScalarKind::Int ? f.forInt : kind == ScalarKind::UInt ? f.forUInt : f.forFloat;
  std::vector<uint32_t> ids;
  for (const Operand& a : args) ids.push_back(a.id);
  if (f.ext) return Operand{result, b_.ext(b_.type(result), code, ids), std::nullopt};
  return emit(static_cast<spv::Op>(code), result, ids);
}

// A float genType argument: ints and uints convert (sqrt(4) is sqrt(4.0)).
ExpressionCompiler::Operand ExpressionCompiler::floatGenType(Operand a, const Builtin& f, uint32_t at) {
  if (!isGenType(a.type)) fail(std::string(f.name) + "() takes a float or a vector, not " + a.type.name, at);
  return convert(a, ScalarKind::Float, at);
}

ExpressionCompiler::Operand ExpressionCompiler::builtin(const Builtin& f, std::vector<Operand> args, uint32_t at) {
  switch (f.shape) {
    case BuiltinShape::Unary: case BuiltinShape::Binary: case BuiltinShape::BinarySame:
    case BuiltinShape::Ternary: case BuiltinShape::Fma:
      return genTypeBuiltin(f, std::move(args), at);
    case BuiltinShape::Matrix: case BuiltinShape::Determinant: case BuiltinShape::OuterProduct:
      return matrixBuiltin(f, std::move(args), at);
    case BuiltinShape::Compare: case BuiltinShape::AnyAll: case BuiltinShape::Not: case BuiltinShape::Classify:
    case BuiltinShape::Bitcast:
      return vectorBuiltin(f, std::move(args), at);
    default:
      return geometricBuiltin(f, std::move(args), at);
  }
}

// f(x, y, z) where x is a genType and, for min/max/mod/clamp, the others may be scalars
// (widened to x's size). Integer overloads where GLSL has them, else the float one.
ExpressionCompiler::Operand ExpressionCompiler::genTypeBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at) {
  std::vector<GlslType> types;
  for (const Operand& a : args) types.push_back(a.type);
  ScalarKind kind = args[0].type.scalar;
  for (const Operand& a : args) {
    if (!isGenType(a.type)) fail(std::string(f.name) + "(" + argumentList(types) + "): no such overload", at);
    if (a.type.scalar != kind) kind = commonKind(args[0], a, at);
  }
  const uint16_t code = kind == ScalarKind::Int ? f.forInt : kind == ScalarKind::UInt ? f.forUInt : f.forFloat;
  if (!code) kind = ScalarKind::Float;
  const uint32_t size = args[0].type.count;
  const bool scalarsWiden = f.shape == BuiltinShape::Binary || f.shape == BuiltinShape::Ternary;
  for (Operand& a : args) {
    a = convert(a, kind, at);
    if (scalarsWiden && a.type.kind == GlslType::Kind::Scalar && size > 1) a = splat(a, size);
    if (a.type.count != size) fail(std::string(f.name) + "(" + argumentList(types) + "): the sizes differ", at);
  }
  return apply(f, kind, args[0].type, args);
}

ExpressionCompiler::Operand ExpressionCompiler::geometricBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at) {
  std::vector<GlslType> types;
  for (Operand& a : args) types.push_back(a.type);
  const std::string overload = std::string(f.name) + "(" + argumentList(types) + ")";
  const GlslType scalar = GlslType::scalarOf(ScalarKind::Float);
  if (f.shape == BuiltinShape::Mix && !args[2].type.isNumeric()) fail(overload + ": no such overload", at);
  if (f.shape == BuiltinShape::Mix && args[2].type.scalar == ScalarKind::Bool) {  // mix(x, y, bvec) selects
    Operand x = floatGenType(args[0], f, at), y = floatGenType(args[1], f, at);
    if (x.type != y.type || args[2].type.count != x.type.count) fail(overload + ": the sizes differ", at);
    return select(args[2], y, x);
  }
  for (Operand& a : args) a = floatGenType(a, f, at);
  // Which argument gives the result its size, and which may be scalars widened to it.
  size_t main = f.shape == BuiltinShape::Step || f.shape == BuiltinShape::SmoothStep ? args.size() - 1 : 0;
  const uint32_t size = args[main].type.count;
  for (size_t i = 0; i < args.size(); ++i) {
    const bool widen = (f.shape == BuiltinShape::Mix && i == 2) || (f.shape == BuiltinShape::Step && i == 0) ||
                       (f.shape == BuiltinShape::SmoothStep && i < 2);
    if (widen && args[i].type.kind == GlslType::Kind::Scalar) args[i] = splat(args[i], size);
    const bool isEta = f.shape == BuiltinShape::Refract && i == 2;
    if (isEta ? args[i].type != scalar : args[i].type.count != size) fail(overload + ": no such overload", at);
  }
  switch (f.shape) {
    case BuiltinShape::ToScalar:
      return apply(f, ScalarKind::Float, scalar, args);
    case BuiltinShape::ToScalar2:  // dot of two floats is their product
      if (f.name == "dot" && size == 1) return emit(spv::OpFMul, scalar, {args[0].id, args[1].id});
      return apply(f, ScalarKind::Float, scalar, args);
    case BuiltinShape::Cross:
      if (size != 3) fail(overload + ": cross() takes two vec3", at);
      return apply(f, ScalarKind::Float, args[0].type, args);
    default:
      return apply(f, ScalarKind::Float, args[main].type, args);
  }
}

ExpressionCompiler::Operand ExpressionCompiler::matrixBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at) {
  const GlslType& m = args[0].type;
  if (f.shape == BuiltinShape::OuterProduct) {
    Operand c = floatGenType(args[0], f, at), r = floatGenType(args[1], f, at);
    if (c.type.count < 2 || r.type.count < 2) fail("outerProduct() takes two vectors", at);
    return apply(f, ScalarKind::Float, GlslType::matrixOf(r.type.count, c.type.count), {c, r});
  }
  if (m.kind != GlslType::Kind::Matrix) fail(std::string(f.name) + "() takes a matrix, not " + m.name, at);
  if (f.name == "transpose") return apply(f, ScalarKind::Float, GlslType::matrixOf(m.rows, m.count), args);
  if (f.name == "matrixCompMult") {
    if (args[1].type != m) fail("matrixCompMult() takes two matrices of one size", at);
    std::vector<uint32_t> columns;
    for (uint32_t c = 0; c < m.count; ++c)
      columns.push_back(emit(spv::OpFMul, m.element(), {extract(args[0], c).id, extract(args[1], c).id}).id);
    return emit(spv::OpCompositeConstruct, m, columns);
  }
  if (m.count != m.rows) fail(std::string(f.name) + "() takes a square matrix, not " + m.name, at);
  return apply(f, ScalarKind::Float, f.shape == BuiltinShape::Determinant ? GlslType::scalarOf(ScalarKind::Float) : m, args);
}

ExpressionCompiler::Operand ExpressionCompiler::vectorBuiltin(const Builtin& f, std::vector<Operand> args, uint32_t at) {
  const GlslType& t = args[0].type;
  const std::string overload = std::string(f.name) + "(" + t.name + (args.size() > 1 ? ", " + args[1].type.name : "") + ")";
  const bool vector = t.kind == GlslType::Kind::Vector;
  switch (f.shape) {
    case BuiltinShape::Compare: {
      Operand a = args[0], b = args[1];
      if (!vector || b.type.kind != GlslType::Kind::Vector || a.type.count != b.type.count) fail(overload + ": no such overload", at);
      if (a.type.scalar == ScalarKind::Bool || b.type.scalar == ScalarKind::Bool) {
        if (a.type != b.type || (f.name != "equal" && f.name != "notEqual")) fail(overload + ": no such overload", at);
        return emit(f.name == "equal" ? spv::OpLogicalEqual : spv::OpLogicalNotEqual, a.type, {a.id, b.id});
      }
      const ScalarKind k = commonKind(a, b, at);
      a = convert(a, k, at);
      b = convert(b, k, at);
      return apply(f, k, GlslType::vectorOf(ScalarKind::Bool, t.count), {a, b});
    }
    case BuiltinShape::AnyAll: case BuiltinShape::Not:
      if (!vector || t.scalar != ScalarKind::Bool) fail(overload + ": takes a bvec", at);
      return apply(f, ScalarKind::Float, f.shape == BuiltinShape::Not ? t : GlslType::scalarOf(ScalarKind::Bool), args);
    case BuiltinShape::Classify:
      if (!isGenType(t) || t.scalar != ScalarKind::Float) fail(overload + ": takes a float or a vec", at);
      return apply(f, ScalarKind::Float, GlslType::vectorOf(ScalarKind::Bool, t.count), args);
    default: {  // bit casts between float and int or uint words
      const bool fromFloat = f.name.substr(0, 5) == "float";
      const ScalarKind from = fromFloat ? ScalarKind::Float : f.name[0] == 'i' ? ScalarKind::Int : ScalarKind::UInt;
      const ScalarKind to = !fromFloat ? ScalarKind::Float : f.name == "floatBitsToInt" ? ScalarKind::Int : ScalarKind::UInt;
      if (!isGenType(t) || t.scalar != from) fail(overload + ": no such overload", at);
      return emit(spv::OpBitcast, GlslType::vectorOf(to, t.count), {args[0].id});
    }
  }
}

}  // namespace pipette::interp::debug
