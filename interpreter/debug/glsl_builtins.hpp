// GLSL's built-in functions and operators as the SPIR-V instructions glslang makes of them:
// one table read both ways, by the expression evaluator (name -> instruction, to run exactly
// what the shader ran) and by the diagnoses (instruction -> name, to say which expression
// produced a NaN).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace pipette::interp::debug {

// How a built-in's arguments and result relate (genType: float, vec2, vec3, vec4).
enum class BuiltinShape : uint8_t {
  Unary,          // genType f(genType): sin, sqrt, abs (also ints), normalize
  Binary,         // genType f(genType, genType|scalar): min, max, mod (a scalar is widened)
  BinarySame,     // genType f(genType, genType): pow, atan(y, x), reflect
  Ternary,        // genType f(genType, genType|scalar, genType|scalar): clamp
  Mix,            // genType mix(genType, genType, genType|float|genBType)
  Step,           // genType step(genType|float edge, genType x)
  SmoothStep,     // genType smoothstep(genType|float, genType|float, genType)
  Fma,            // genType fma(genType, genType, genType); faceforward(N, I, Nref)
  ToScalar,       // float f(genType): length
  ToScalar2,      // float f(genType, genType): distance, dot
  Cross,          // vec3 cross(vec3, vec3)
  Refract,        // genType refract(genType I, genType N, float eta)
  Matrix,         // mat f(mat): transpose, inverse, matrixCompMult (two)
  Determinant,    // float determinant(matN)
  OuterProduct,   // matCxR outerProduct(vecR, vecC)
  Compare,        // bvec f(vec, vec): lessThan, equal
  AnyAll,         // bool f(bvec)
  Not,            // bvec not(bvec)
  Classify,       // bool/bvec isnan(genType), isinf
  Bitcast,        // floatBitsToInt and the others
};

struct Builtin {
  std::string_view name;
  BuiltinShape shape;
  // The instruction for float, int and uint operands: a GLSL.std.450 instruction number when
  // ext is set, a core SPIR-V opcode otherwise; 0 where that operand kind is not accepted.
  bool ext;
  uint16_t forFloat, forInt, forUInt;
  uint16_t arguments;
};

std::span<const Builtin> builtins();
const Builtin* findBuiltin(std::string_view name, uint32_t arguments);
bool isBuiltinName(std::string_view name);

// The GLSL spelling of what instruction (opcode, and for OpExtInst its GLSL.std.450 number)
// computes: "normalize", "dot", "/", "-" (negation as "-"); `infix` is set for operators.
std::string operationName(uint32_t opcode, uint32_t extInstruction, bool* infix);

}  // namespace pipette::interp::debug
