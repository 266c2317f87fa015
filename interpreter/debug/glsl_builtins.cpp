// The table of GLSL built-in functions, as glslang lowers them to SPIR-V.
#include "interpreter/debug/glsl_builtins.hpp"

#include "interpreter/decoder.hpp"  // opcodeName

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

namespace pipette::interp::debug {

namespace {

using S = BuiltinShape;
constexpr uint16_t E(GLSLstd450 op) { return static_cast<uint16_t>(op); }
constexpr uint16_t C(spv::Op op) { return static_cast<uint16_t>(op); }

constexpr Builtin kBuiltins[] = {
    {"radians", S::Unary, true, E(GLSLstd450Radians), 0, 0, 1},
    {"degrees", S::Unary, true, E(GLSLstd450Degrees), 0, 0, 1},
    {"sin", S::Unary, true, E(GLSLstd450Sin), 0, 0, 1},
    {"cos", S::Unary, true, E(GLSLstd450Cos), 0, 0, 1},
    {"tan", S::Unary, true, E(GLSLstd450Tan), 0, 0, 1},
    {"asin", S::Unary, true, E(GLSLstd450Asin), 0, 0, 1},
    {"acos", S::Unary, true, E(GLSLstd450Acos), 0, 0, 1},
    {"atan", S::Unary, true, E(GLSLstd450Atan), 0, 0, 1},
    {"atan", S::BinarySame, true, E(GLSLstd450Atan2), 0, 0, 2},
    {"sinh", S::Unary, true, E(GLSLstd450Sinh), 0, 0, 1},
    {"cosh", S::Unary, true, E(GLSLstd450Cosh), 0, 0, 1},
    {"tanh", S::Unary, true, E(GLSLstd450Tanh), 0, 0, 1},
    {"asinh", S::Unary, true, E(GLSLstd450Asinh), 0, 0, 1},
    {"acosh", S::Unary, true, E(GLSLstd450Acosh), 0, 0, 1},
    {"atanh", S::Unary, true, E(GLSLstd450Atanh), 0, 0, 1},
    {"pow", S::BinarySame, true, E(GLSLstd450Pow), 0, 0, 2},
    {"exp", S::Unary, true, E(GLSLstd450Exp), 0, 0, 1},
    {"log", S::Unary, true, E(GLSLstd450Log), 0, 0, 1},
    {"exp2", S::Unary, true, E(GLSLstd450Exp2), 0, 0, 1},
    {"log2", S::Unary, true, E(GLSLstd450Log2), 0, 0, 1},
    {"sqrt", S::Unary, true, E(GLSLstd450Sqrt), 0, 0, 1},
    {"inversesqrt", S::Unary, true, E(GLSLstd450InverseSqrt), 0, 0, 1},
    {"abs", S::Unary, true, E(GLSLstd450FAbs), E(GLSLstd450SAbs), 0, 1},
    {"sign", S::Unary, true, E(GLSLstd450FSign), E(GLSLstd450SSign), 0, 1},
    {"floor", S::Unary, true, E(GLSLstd450Floor), 0, 0, 1},
    {"trunc", S::Unary, true, E(GLSLstd450Trunc), 0, 0, 1},
    {"round", S::Unary, true, E(GLSLstd450Round), 0, 0, 1},
    {"roundEven", S::Unary, true, E(GLSLstd450RoundEven), 0, 0, 1},
    {"ceil", S::Unary, true, E(GLSLstd450Ceil), 0, 0, 1},
    {"fract", S::Unary, true, E(GLSLstd450Fract), 0, 0, 1},
    {"mod", S::Binary, false, C(spv::OpFMod), 0, 0, 2},
    {"min", S::Binary, true, E(GLSLstd450FMin), E(GLSLstd450SMin), E(GLSLstd450UMin), 2},
    {"max", S::Binary, true, E(GLSLstd450FMax), E(GLSLstd450SMax), E(GLSLstd450UMax), 2},
    {"clamp", S::Ternary, true, E(GLSLstd450FClamp), E(GLSLstd450SClamp), E(GLSLstd450UClamp), 3},
    {"mix", S::Mix, true, E(GLSLstd450FMix), 0, 0, 3},
    {"step", S::Step, true, E(GLSLstd450Step), 0, 0, 2},
    {"smoothstep", S::SmoothStep, true, E(GLSLstd450SmoothStep), 0, 0, 3},
    {"fma", S::Fma, true, E(GLSLstd450Fma), 0, 0, 3},
    {"length", S::ToScalar, true, E(GLSLstd450Length), 0, 0, 1},
    {"distance", S::ToScalar2, true, E(GLSLstd450Distance), 0, 0, 2},
    {"dot", S::ToScalar2, false, C(spv::OpDot), 0, 0, 2},
    {"cross", S::Cross, true, E(GLSLstd450Cross), 0, 0, 2},
    {"normalize", S::Unary, true, E(GLSLstd450Normalize), 0, 0, 1},
    {"faceforward", S::Fma, true, E(GLSLstd450FaceForward), 0, 0, 3},
    {"reflect", S::BinarySame, true, E(GLSLstd450Reflect), 0, 0, 2},
    {"refract", S::Refract, true, E(GLSLstd450Refract), 0, 0, 3},
    {"transpose", S::Matrix, false, C(spv::OpTranspose), 0, 0, 1},
    {"inverse", S::Matrix, true, E(GLSLstd450MatrixInverse), 0, 0, 1},
    {"matrixCompMult", S::Matrix, false, C(spv::OpFMul), 0, 0, 2},
    {"determinant", S::Determinant, true, E(GLSLstd450Determinant), 0, 0, 1},
    {"outerProduct", S::OuterProduct, false, C(spv::OpOuterProduct), 0, 0, 2},
    {"lessThan", S::Compare, false, C(spv::OpFOrdLessThan), C(spv::OpSLessThan), C(spv::OpULessThan), 2},
    {"lessThanEqual", S::Compare, false, C(spv::OpFOrdLessThanEqual), C(spv::OpSLessThanEqual),
     C(spv::OpULessThanEqual), 2},
    {"greaterThan", S::Compare, false, C(spv::OpFOrdGreaterThan), C(spv::OpSGreaterThan),
     C(spv::OpUGreaterThan), 2},
    {"greaterThanEqual", S::Compare, false, C(spv::OpFOrdGreaterThanEqual), C(spv::OpSGreaterThanEqual),
     C(spv::OpUGreaterThanEqual), 2},
    {"equal", S::Compare, false, C(spv::OpFOrdEqual), C(spv::OpIEqual), C(spv::OpIEqual), 2},
    {"notEqual", S::Compare, false, C(spv::OpFUnordNotEqual), C(spv::OpINotEqual), C(spv::OpINotEqual), 2},
    {"any", S::AnyAll, false, C(spv::OpAny), 0, 0, 1},
    {"all", S::AnyAll, false, C(spv::OpAll), 0, 0, 1},
    {"not", S::Not, false, C(spv::OpLogicalNot), 0, 0, 1},
    {"isnan", S::Classify, false, C(spv::OpIsNan), 0, 0, 1},
    {"isinf", S::Classify, false, C(spv::OpIsInf), 0, 0, 1},
    {"floatBitsToInt", S::Bitcast, false, C(spv::OpBitcast), 0, 0, 1},
    {"floatBitsToUint", S::Bitcast, false, C(spv::OpBitcast), 0, 0, 1},
    {"intBitsToFloat", S::Bitcast, false, 0, C(spv::OpBitcast), 0, 1},
    {"uintBitsToFloat", S::Bitcast, false, 0, 0, C(spv::OpBitcast), 1},
};

}  // namespace

std::span<const Builtin> builtins() { return kBuiltins; }

const Builtin* findBuiltin(std::string_view name, uint32_t arguments) {
  for (const Builtin& b : kBuiltins)
    if (b.name == name && b.arguments == arguments) return &b;
  return nullptr;
}

bool isBuiltinName(std::string_view name) {
  for (const Builtin& b : kBuiltins)
    if (b.name == name) return true;
  return false;
}

std::string operationName(uint32_t opcode, uint32_t extInstruction, bool* infix) {
  *infix = true;
  switch (static_cast<spv::Op>(opcode)) {
    case spv::OpFAdd: case spv::OpIAdd: return "+";
    case spv::OpFSub: case spv::OpISub: case spv::OpFNegate: case spv::OpSNegate: return "-";
    case spv::OpFMul: case spv::OpIMul: case spv::OpVectorTimesScalar: case spv::OpMatrixTimesScalar:
    case spv::OpMatrixTimesVector: case spv::OpVectorTimesMatrix: case spv::OpMatrixTimesMatrix:
      return "*";
    case spv::OpFDiv: case spv::OpSDiv: case spv::OpUDiv: return "/";
    case spv::OpFRem: case spv::OpSRem: case spv::OpSMod: case spv::OpUMod: return "%";
    default: break;
  }
  *infix = false;
  switch (static_cast<spv::Op>(opcode)) {
    case spv::OpFMod: return "mod";
    case spv::OpConvertSToF: case spv::OpConvertUToF: return "float";
    case spv::OpConvertFToS: return "int";
    case spv::OpConvertFToU: return "uint";
    case spv::OpBitcast: return "bitcast";
    case spv::OpImageSampleImplicitLod: case spv::OpImageSampleExplicitLod:
    case spv::OpImageSampleDrefImplicitLod: case spv::OpImageSampleDrefExplicitLod:
    case spv::OpImageSampleProjImplicitLod: case spv::OpImageSampleProjExplicitLod:
      return "texture";
    case spv::OpDPdx: case spv::OpDPdxFine: case spv::OpDPdxCoarse: return "dFdx";
    case spv::OpDPdy: case spv::OpDPdyFine: case spv::OpDPdyCoarse: return "dFdy";
    case spv::OpFwidth: case spv::OpFwidthFine: case spv::OpFwidthCoarse: return "fwidth";
    default: break;
  }
  const bool ext = opcode == spv::OpExtInst;
  for (const Builtin& b : kBuiltins) {
    if (b.ext != ext || b.shape == BuiltinShape::Compare) continue;
    const uint32_t wanted = ext ? extInstruction : opcode;
    if (b.forFloat == wanted || b.forInt == wanted || b.forUInt == wanted) return std::string(b.name);
  }
  return ext ? "GLSL.std.450 #" + std::to_string(extInstruction) : opcodeName(opcode);
}

}  // namespace pipette::interp::debug
