// Arithmetic: float and integer element-wise operations, the extended integer ones (carry,
// borrow, 64-bit products), and the linear-algebra instructions (dot, vector/matrix products,
// outer product, transpose). Matrices are
// column-major in the register file: element (column c, row r) is word c*rows + r.
#include <cmath>
#include <limits>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

struct FAdd { static float apply(float a, float b) { return a + b; } };
struct FSub { static float apply(float a, float b) { return a - b; } };
struct FMul { static float apply(float a, float b) { return a * b; } };
struct FDiv { static float apply(float a, float b) { return a / b; } };
// OpFRem: sign of the dividend (C fmod). OpFMod: sign of the divisor (GLSL mod()).
struct FRem { static float apply(float a, float b) { return std::fmod(a, b); } };
struct FMod { static float apply(float a, float b) { return a - b * std::floor(a / b); } };
struct FNeg { static float apply(float a) { return -a; } };

// Integer arithmetic wraps (two's complement) and never faults: division by zero gives 0,
// INT_MIN / -1 gives INT_MIN, as inactive lanes may hold any value (design decision 4).
struct IAdd { static uint32_t apply(uint32_t a, uint32_t b) { return a + b; } };
struct ISub { static uint32_t apply(uint32_t a, uint32_t b) { return a - b; } };
struct IMul { static uint32_t apply(uint32_t a, uint32_t b) { return a * b; } };
struct INeg { static uint32_t apply(uint32_t a) { return 0u - a; } };
struct UDiv { static uint32_t apply(uint32_t a, uint32_t b) { return b ? a / b : 0u; } };
struct UMod { static uint32_t apply(uint32_t a, uint32_t b) { return b ? a % b : 0u; } };
inline bool unsafeSigned(int32_t a, int32_t b) {
  return b == 0 || (a == std::numeric_limits<int32_t>::min() && b == -1);
}
struct SDiv {
  static int32_t apply(int32_t a, int32_t b) { return unsafeSigned(a, b) ? (b ? a : 0) : a / b; }
};
struct SRem {
  static int32_t apply(int32_t a, int32_t b) { return unsafeSigned(a, b) ? 0 : a % b; }
};
struct SMod {  // sign of the divisor
  static int32_t apply(int32_t a, int32_t b) {
    if (unsafeSigned(a, b)) return 0;
    int32_t r = a % b;
    return (r != 0 && ((r < 0) != (b < 0))) ? r + b : r;
  }
};

void opDot(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  const float* b = s.creg<float>(in.b);
  alignas(64) float sum[kLanes] = {};
  for (uint32_t i = 0; i < in.c; ++i)
    for (uint32_t l = 0; l < kLanes; ++l) sum[l] += a[i * kLanes + l] * b[i * kLanes + l];
  writeLanes<float>(s, in.result, 1, [&](uint32_t, uint32_t l) { return sum[l]; });
}

// Matrix (c columns of r rows) times vector (c) -> vector (r): the columns scaled by the
// vector's components and summed.
void opMatrixTimesVector(ExecState& s, const Instruction& in) {
  const float* m = s.creg<float>(in.a);
  const float* v = s.creg<float>(in.b);
  const uint32_t cols = in.c, rows = in.d;
  alignas(64) float sum[4][kLanes] = {};
  for (uint32_t c = 0; c < cols; ++c)
    for (uint32_t r = 0; r < rows; ++r)
      for (uint32_t l = 0; l < kLanes; ++l) sum[r][l] += m[(c * rows + r) * kLanes + l] * v[c * kLanes + l];
  writeLanes<float>(s, in.result, rows, [&](uint32_t r, uint32_t l) { return sum[r][l]; });
}

// Vector (r) times matrix (c columns of r rows) -> vector (c): v dotted with each column.
void opVectorTimesMatrix(ExecState& s, const Instruction& in) {
  const float* v = s.creg<float>(in.a);
  const float* m = s.creg<float>(in.b);
  const uint32_t cols = in.c, rows = in.d;
  writeLanes<float>(s, in.result, cols, [=](uint32_t c, uint32_t l) {
    float sum = 0.0f;
    for (uint32_t r = 0; r < rows; ++r) sum += v[r * kLanes + l] * m[(c * rows + r) * kLanes + l];
    return sum;
  });
}

// A (k columns of r rows) times B (c columns of k rows) -> c columns of r rows.
void opMatrixTimesMatrix(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  const float* b = s.creg<float>(in.b);
  const uint32_t rows = in.c, inner = in.d;
  writeLanes<float>(s, in.result, in.n, [=](uint32_t word, uint32_t l) {
    uint32_t c = word / rows, r = word % rows;
    float sum = 0.0f;
    for (uint32_t k = 0; k < inner; ++k)
      sum += a[(k * rows + r) * kLanes + l] * b[(c * inner + k) * kLanes + l];
    return sum;
  });
}

// a (r) outer b (c) -> c columns of r rows: element (c, r) = a[r] * b[c].
void opOuterProduct(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  const float* b = s.creg<float>(in.b);
  const uint32_t rows = in.c;
  writeLanes<float>(s, in.result, in.n, [=](uint32_t word, uint32_t l) {
    return a[(word % rows) * kLanes + l] * b[(word / rows) * kLanes + l];
  });
}

// Source has c columns of r rows; the result has r columns of c rows.
void opTranspose(ExecState& s, const Instruction& in) {
  const uint32_t* m = s.creg<uint32_t>(in.a);
  const uint32_t srcRows = in.c, srcCols = in.d;
  writeLanes<uint32_t>(s, in.result, in.n, [=](uint32_t word, uint32_t l) {
    uint32_t r = word / srcCols, c = word % srcCols;  // result column r, row c
    return m[(c * srcRows + r) * kLanes + l];
  });
}

// OpIAddCarry, OpISubBorrow, OpUMulExtended, OpSMulExtended: the result is a struct of two
// members of the operands' type, flattened as member 0's components then member 1's; word w of
// the result is `low` of component w, or `high` of component w - half.
struct AddCarry {
  static uint32_t low(uint32_t a, uint32_t b) { return a + b; }
  static uint32_t high(uint32_t a, uint32_t b) { return a + b < a ? 1u : 0u; }  // wrapped: carry out
};
struct SubBorrow {
  static uint32_t low(uint32_t a, uint32_t b) { return a - b; }
  static uint32_t high(uint32_t a, uint32_t b) { return a < b ? 1u : 0u; }
};
struct UMulExtended {  // the 64-bit product's low and high words
  static uint32_t low(uint32_t a, uint32_t b) { return a * b; }
  static uint32_t high(uint32_t a, uint32_t b) { return uint32_t((uint64_t(a) * b) >> 32); }
};
struct SMulExtended {
  static uint32_t low(uint32_t a, uint32_t b) { return a * b; }
  static uint32_t high(uint32_t a, uint32_t b) {
    int64_t product = int64_t(int32_t(a)) * int64_t(int32_t(b));
    return uint32_t(uint64_t(product) >> 32);
  }
};

template <class Op>
void opExtendedPair(ExecState& s, const Instruction& in) {
  const uint32_t* a = s.creg<uint32_t>(in.a);
  const uint32_t* b = s.creg<uint32_t>(in.b);
  const uint32_t half = in.n / 2;
  writeLanes<uint32_t>(s, in.result, in.n, [=](uint32_t word, uint32_t l) {
    size_t i = size_t(word % half) * kLanes + l;
    return word < half ? Op::low(a[i], b[i]) : Op::high(a[i], b[i]);
  });
}

Handler elementwiseHandler(spv::Op op) {
  switch (op) {
    case spv::OpFAdd: return binaryHandler<float, float, FAdd>;
    case spv::OpFSub: return binaryHandler<float, float, FSub>;
    case spv::OpFMul: return binaryHandler<float, float, FMul>;
    case spv::OpFDiv: return binaryHandler<float, float, FDiv>;
    case spv::OpFRem: return binaryHandler<float, float, FRem>;
    case spv::OpFMod: return binaryHandler<float, float, FMod>;
    case spv::OpIAdd: return binaryHandler<uint32_t, uint32_t, IAdd>;
    case spv::OpISub: return binaryHandler<uint32_t, uint32_t, ISub>;
    case spv::OpIMul: return binaryHandler<uint32_t, uint32_t, IMul>;
    case spv::OpUDiv: return binaryHandler<uint32_t, uint32_t, UDiv>;
    case spv::OpUMod: return binaryHandler<uint32_t, uint32_t, UMod>;
    case spv::OpSDiv: return binaryHandler<int32_t, int32_t, SDiv>;
    case spv::OpSRem: return binaryHandler<int32_t, int32_t, SRem>;
    case spv::OpSMod: return binaryHandler<int32_t, int32_t, SMod>;
    case spv::OpIAddCarry: return opExtendedPair<AddCarry>;
    case spv::OpISubBorrow: return opExtendedPair<SubBorrow>;
    case spv::OpUMulExtended: return opExtendedPair<UMulExtended>;
    case spv::OpSMulExtended: return opExtendedPair<SMulExtended>;
    default: return nullptr;
  }
}

}  // namespace

bool lowerArithmetic(Decoder& d, const RawInstruction& ri) {
  auto columnsOf = [&](uint32_t id) { return d.type(d.typeOf(id)).count; };
  auto rowsOf = [&](uint32_t id) { return d.type(d.type(d.typeOf(id)).element).count; };
  switch (ri.op) {
    case spv::OpFNegate: emitElementwise(d, ri, unaryHandler<float, float, FNeg>, 1); return true;
    case spv::OpSNegate:
      emitElementwise(d, ri, unaryHandler<uint32_t, uint32_t, INeg>, 1);
      return true;
    case spv::OpVectorTimesScalar:
    case spv::OpMatrixTimesScalar:
      emitElementwise(d, ri, binaryScalarHandler<float, float, FMul>, 2);
      return true;
    case spv::OpDot: {
      Instruction& in = emitElementwise(d, ri, opDot, 2);
      in.c = d.wordsOf(ri.operand(3));
      return true;
    }
    case spv::OpMatrixTimesVector: {
      Instruction& in = emitElementwise(d, ri, opMatrixTimesVector, 2);
      in.c = columnsOf(ri.operand(3));
      in.d = rowsOf(ri.operand(3));
      return true;
    }
    case spv::OpVectorTimesMatrix: {
      Instruction& in = emitElementwise(d, ri, opVectorTimesMatrix, 2);
      in.c = columnsOf(ri.operand(4));
      in.d = rowsOf(ri.operand(4));
      return true;
    }
    case spv::OpMatrixTimesMatrix: {
      Instruction& in = emitElementwise(d, ri, opMatrixTimesMatrix, 2);
      in.c = rowsOf(ri.operand(3));
      in.d = columnsOf(ri.operand(3));
      return true;
    }
    case spv::OpOuterProduct: {
      Instruction& in = emitElementwise(d, ri, opOuterProduct, 2);
      in.c = d.wordsOf(ri.operand(3));
      return true;
    }
    case spv::OpTranspose: {
      Instruction& in = emitElementwise(d, ri, opTranspose, 1);
      in.c = rowsOf(ri.operand(3));
      in.d = columnsOf(ri.operand(3));
      return true;
    }
    default:
      break;
  }
  if (Handler h = elementwiseHandler(ri.op)) {
    emitElementwise(d, ri, h, 2);
    return true;
  }
  return false;
}

}  // namespace pipette::interp
