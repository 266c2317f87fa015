// Relational, logical and bitwise instructions, and OpSelect. Booleans are words holding
// 0 or 1. Ordered float comparisons are false when either side is NaN, unordered ones true.
#include <bit>
#include <cmath>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

#define PIPETTE_CMP(Name, T, expr) \
  struct Name { static uint32_t apply(T a, T b) { return (expr) ? 1u : 0u; } };
PIPETTE_CMP(FOrdEq, float, a == b)
PIPETTE_CMP(FOrdNe, float, a < b || a > b)
PIPETTE_CMP(FOrdLt, float, a < b)
PIPETTE_CMP(FOrdGt, float, a > b)
PIPETTE_CMP(FOrdLe, float, a <= b)
PIPETTE_CMP(FOrdGe, float, a >= b)
PIPETTE_CMP(FUnordEq, float, !(a < b || a > b))
PIPETTE_CMP(FUnordNe, float, !(a == b))
PIPETTE_CMP(FUnordLt, float, !(a >= b))
PIPETTE_CMP(FUnordGt, float, !(a <= b))
PIPETTE_CMP(FUnordLe, float, !(a > b))
PIPETTE_CMP(FUnordGe, float, !(a < b))
PIPETTE_CMP(IEq, uint32_t, a == b)
PIPETTE_CMP(INe, uint32_t, a != b)
PIPETTE_CMP(ULt, uint32_t, a < b)
PIPETTE_CMP(UGt, uint32_t, a > b)
PIPETTE_CMP(ULe, uint32_t, a <= b)
PIPETTE_CMP(UGe, uint32_t, a >= b)
PIPETTE_CMP(SLt, int32_t, a < b)
PIPETTE_CMP(SGt, int32_t, a > b)
PIPETTE_CMP(SLe, int32_t, a <= b)
PIPETTE_CMP(SGe, int32_t, a >= b)
#undef PIPETTE_CMP

struct And { static uint32_t apply(uint32_t a, uint32_t b) { return a & b; } };
struct Or { static uint32_t apply(uint32_t a, uint32_t b) { return a | b; } };
struct Xor { static uint32_t apply(uint32_t a, uint32_t b) { return a ^ b; } };
struct Not { static uint32_t apply(uint32_t a) { return ~a; } };
struct LogicalNot { static uint32_t apply(uint32_t a) { return a ^ 1u; } };
// GLSL leaves shifts by >= 32 undefined; masking the count keeps them harmless.
struct Shl { static uint32_t apply(uint32_t a, uint32_t b) { return a << (b & 31u); } };
struct ShrL { static uint32_t apply(uint32_t a, uint32_t b) { return a >> (b & 31u); } };
struct ShrA {
  static uint32_t apply(uint32_t a, uint32_t b) {
    return static_cast<uint32_t>(static_cast<int32_t>(a) >> (b & 31u));
  }
};
struct IsNan {
  static uint32_t apply(float a) { return std::isnan(a) ? 1u : 0u; }
};
struct IsInf {
  static uint32_t apply(float a) { return std::isinf(a) ? 1u : 0u; }
};
struct BitReverse {
  static uint32_t apply(uint32_t v) {
    v = ((v >> 1) & 0x55555555u) | ((v & 0x55555555u) << 1);
    v = ((v >> 2) & 0x33333333u) | ((v & 0x33333333u) << 2);
    v = ((v >> 4) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4);
    v = ((v >> 8) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8);
    return (v >> 16) | (v << 16);
  }
};
struct BitCount { static uint32_t apply(uint32_t v) { return std::popcount(v); } };

// Condition is either one word (applies to the whole value) or one per component.
void opSelect(ExecState& s, const Instruction& in) {
  const uint32_t* cond = s.creg<uint32_t>(in.a);
  const uint32_t* a = s.creg<uint32_t>(in.b);
  const uint32_t* b = s.creg<uint32_t>(in.c);
  const size_t condStride = in.d ? kLanes : 0;
  writeLanes<uint32_t>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    size_t i = c * kLanes + l;  // size_t: a uint32_t index could wrap, which stops vectorization
    return cond[c * condStride + l] ? a[i] : b[i];
  });
}

template <bool kAll>
void opAnyAll(ExecState& s, const Instruction& in) {
  const uint32_t* a = s.creg<uint32_t>(in.a);
  const uint32_t size = in.c;
  writeLanes<uint32_t>(s, in.result, 1, [=](uint32_t, uint32_t l) {
    uint32_t acc = kAll ? 1u : 0u;
    for (uint32_t i = 0; i < size; ++i) acc = kAll ? (acc & a[i * kLanes + l]) : (acc | a[i * kLanes + l]);
    return acc;
  });
}

// bitfieldInsert(base, insert, offset, count): offset and count are scalars.
void opBitFieldInsert(ExecState& s, const Instruction& in) {
  const uint32_t* base = s.creg<uint32_t>(in.a);
  const uint32_t* insert = s.creg<uint32_t>(in.b);
  const uint32_t* offset = s.creg<uint32_t>(in.c);
  const uint32_t* count = s.creg<uint32_t>(in.d);
  writeLanes<uint32_t>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    uint32_t o = offset[l] & 31u, n = count[l];
    uint32_t mask = n >= 32 ? ~0u : ((1u << n) - 1u) << o;
    size_t i = c * kLanes + l;  // size_t: a uint32_t index could wrap, which stops vectorization
    return (base[i] & ~mask) | ((insert[i] << o) & mask);
  });
}

template <bool kSigned>
void opBitFieldExtract(ExecState& s, const Instruction& in) {
  const uint32_t* base = s.creg<uint32_t>(in.a);
  const uint32_t* offset = s.creg<uint32_t>(in.b);
  const uint32_t* count = s.creg<uint32_t>(in.c);
  writeLanes<uint32_t>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    uint32_t o = offset[l] & 31u, n = count[l];
    if (n == 0) return 0u;
    if (n > 32 - o) n = 32 - o;
    uint32_t v = base[c * kLanes + l] >> o;
    if (n == 32) return v;
    uint32_t mask = (1u << n) - 1u;
    v &= mask;
    if (kSigned && (v >> (n - 1)) & 1u) v |= ~mask;
    return v;
  });
}

Handler binaryLogicHandler(spv::Op op) {
  switch (op) {
    case spv::OpFOrdEqual: return binaryHandler<float, uint32_t, FOrdEq>;
    case spv::OpFOrdNotEqual: return binaryHandler<float, uint32_t, FOrdNe>;
    case spv::OpFOrdLessThan: return binaryHandler<float, uint32_t, FOrdLt>;
    case spv::OpFOrdGreaterThan: return binaryHandler<float, uint32_t, FOrdGt>;
    case spv::OpFOrdLessThanEqual: return binaryHandler<float, uint32_t, FOrdLe>;
    case spv::OpFOrdGreaterThanEqual: return binaryHandler<float, uint32_t, FOrdGe>;
    case spv::OpFUnordEqual: return binaryHandler<float, uint32_t, FUnordEq>;
    case spv::OpFUnordNotEqual: return binaryHandler<float, uint32_t, FUnordNe>;
    case spv::OpFUnordLessThan: return binaryHandler<float, uint32_t, FUnordLt>;
    case spv::OpFUnordGreaterThan: return binaryHandler<float, uint32_t, FUnordGt>;
    case spv::OpFUnordLessThanEqual: return binaryHandler<float, uint32_t, FUnordLe>;
    case spv::OpFUnordGreaterThanEqual: return binaryHandler<float, uint32_t, FUnordGe>;
    case spv::OpIEqual: case spv::OpLogicalEqual: return binaryHandler<uint32_t, uint32_t, IEq>;
    case spv::OpINotEqual: case spv::OpLogicalNotEqual:
      return binaryHandler<uint32_t, uint32_t, INe>;
    case spv::OpULessThan: return binaryHandler<uint32_t, uint32_t, ULt>;
    case spv::OpUGreaterThan: return binaryHandler<uint32_t, uint32_t, UGt>;
    case spv::OpULessThanEqual: return binaryHandler<uint32_t, uint32_t, ULe>;
    case spv::OpUGreaterThanEqual: return binaryHandler<uint32_t, uint32_t, UGe>;
    case spv::OpSLessThan: return binaryHandler<int32_t, uint32_t, SLt>;
    case spv::OpSGreaterThan: return binaryHandler<int32_t, uint32_t, SGt>;
    case spv::OpSLessThanEqual: return binaryHandler<int32_t, uint32_t, SLe>;
    case spv::OpSGreaterThanEqual: return binaryHandler<int32_t, uint32_t, SGe>;
    case spv::OpLogicalAnd: case spv::OpBitwiseAnd: return binaryHandler<uint32_t, uint32_t, And>;
    case spv::OpLogicalOr: case spv::OpBitwiseOr: return binaryHandler<uint32_t, uint32_t, Or>;
    case spv::OpBitwiseXor: return binaryHandler<uint32_t, uint32_t, Xor>;
    case spv::OpShiftLeftLogical: return binaryHandler<uint32_t, uint32_t, Shl>;
    case spv::OpShiftRightLogical: return binaryHandler<uint32_t, uint32_t, ShrL>;
    case spv::OpShiftRightArithmetic: return binaryHandler<uint32_t, uint32_t, ShrA>;
    default: return nullptr;
  }
}

}  // namespace

bool lowerLogic(Decoder& d, const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpLogicalNot: emitElementwise(d, ri, unaryHandler<uint32_t, uint32_t, LogicalNot>, 1); return true;
    case spv::OpNot: emitElementwise(d, ri, unaryHandler<uint32_t, uint32_t, Not>, 1); return true;
    case spv::OpIsNan: emitElementwise(d, ri, unaryHandler<float, uint32_t, IsNan>, 1); return true;
    case spv::OpIsInf: emitElementwise(d, ri, unaryHandler<float, uint32_t, IsInf>, 1); return true;
    case spv::OpBitReverse:
      emitElementwise(d, ri, unaryHandler<uint32_t, uint32_t, BitReverse>, 1);
      return true;
    case spv::OpBitCount:
      emitElementwise(d, ri, unaryHandler<uint32_t, uint32_t, BitCount>, 1);
      return true;
    case spv::OpAny: case spv::OpAll: {
      Instruction& in = emitElementwise(d, ri, ri.op == spv::OpAll ? opAnyAll<true> : opAnyAll<false>, 1);
      in.c = d.wordsOf(ri.operand(3));
      return true;
    }
    case spv::OpSelect: {
      Instruction& in = emitElementwise(d, ri, opSelect, 3);
      in.d = d.wordsOf(ri.operand(3)) > 1 ? 1 : 0;
      return true;
    }
    case spv::OpBitFieldInsert: {
      Instruction& in = emitElementwise(d, ri, opBitFieldInsert, 3);
      in.d = d.reg(ri.operand(6));
      return true;
    }
    case spv::OpBitFieldSExtract:
      emitElementwise(d, ri, opBitFieldExtract<true>, 3);
      return true;
    case spv::OpBitFieldUExtract:
      emitElementwise(d, ri, opBitFieldExtract<false>, 3);
      return true;
    default:
      break;
  }
  if (Handler h = binaryLogicHandler(ri.op)) {
    emitElementwise(d, ri, h, 2);
    return true;
  }
  return false;
}

}  // namespace pipette::interp
