// The GLSL.std.450 extended instruction set: GLSL's built-in functions. Element-wise
// functions are functors over lanes; geometric and matrix functions work per lane across
// components. Precision follows the C library's single-precision functions, which are well
// inside GLSL's required ULP bounds.
#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "interpreter/lane_ops.hpp"
#include "interpreter/vector_math.hpp"

namespace pipette::interp {

namespace {

#define PIPETTE_F1(Name, expr) \
  struct Name { static float apply(float x) { return (expr); } };
#define PIPETTE_F2(Name, expr) \
  struct Name { static float apply(float x, float y) { return (expr); } };
#define PIPETTE_F3(Name, expr) \
  struct Name { static float apply(float x, float y, float z) { return (expr); } };
PIPETTE_F1(Round, std::nearbyint(x))
PIPETTE_F1(Trunc, std::trunc(x))
PIPETTE_F1(FAbs, std::fabs(x))
PIPETTE_F1(FSign, x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f))
PIPETTE_F1(Floor, std::floor(x))
PIPETTE_F1(Ceil, std::ceil(x))
PIPETTE_F1(Fract, x - std::floor(x))
PIPETTE_F1(Radians, x * 0.017453292519943295f)
PIPETTE_F1(Degrees, x * 57.29577951308232f)
PIPETTE_F1(Sqrt, std::sqrt(x))
PIPETTE_F1(InverseSqrt, 1.0f / std::sqrt(x))
// GLSL leaves min/max with a NaN operand undefined; like llvmpipe (and what piglit's NaN
// tests expect), they return the other operand, as IEEE minNum/maxNum do.
// Written as selects rather than std::fmin/fmax, which GCC does not inline (they are libm
// calls per lane); a NaN x gives y, a NaN y gives x, as fmin/fmax do.
PIPETTE_F2(FMin, (y < x || x != x) ? y : x)
PIPETTE_F2(FMax, (x < y || x != x) ? y : x)
PIPETTE_F2(Step, y < x ? 0.0f : 1.0f)  // step(edge = x, value = y)
PIPETTE_F3(FClamp, ([](float v, float lo, float hi) {  // fmin(fmax(v, lo), hi): a NaN v clamps to lo
             float m = (v < lo || v != v) ? lo : v;
             return (hi < m || m != m) ? hi : m;
           }(x, y, z)))
PIPETTE_F3(FMix, x * (1.0f - z) + y * z)
PIPETTE_F3(Fma, std::fma(x, y, z))
PIPETTE_F3(SmoothStep, ([](float e0, float e1, float v) {
             float t = std::clamp((v - e0) / (e1 - e0), 0.0f, 1.0f);
             return t * t * (3.0f - 2.0f * t);
           })(x, y, z))
#undef PIPETTE_F1
#undef PIPETTE_F2
#undef PIPETTE_F3

struct SAbs { static int32_t apply(int32_t x) { return x < 0 ? int32_t(0u - uint32_t(x)) : x; } };
struct SSign { static int32_t apply(int32_t x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); } };
struct SMin { static int32_t apply(int32_t x, int32_t y) { return std::min(x, y); } };
struct SMax { static int32_t apply(int32_t x, int32_t y) { return std::max(x, y); } };
struct UMin { static uint32_t apply(uint32_t x, uint32_t y) { return std::min(x, y); } };
struct UMax { static uint32_t apply(uint32_t x, uint32_t y) { return std::max(x, y); } };
struct SClamp {
  static int32_t apply(int32_t x, int32_t lo, int32_t hi) { return std::min(std::max(x, lo), hi); }
};
struct UClamp {
  static uint32_t apply(uint32_t x, uint32_t lo, uint32_t hi) { return std::min(std::max(x, lo), hi); }
};
struct FindILsb {
  static int32_t apply(uint32_t x) { return x ? std::countr_zero(x) : -1; }
};
struct FindUMsb {
  static int32_t apply(uint32_t x) { return x ? 31 - std::countl_zero(x) : -1; }
};
struct FindSMsb {
  static int32_t apply(int32_t x) {
    uint32_t u = x < 0 ? ~uint32_t(x) : uint32_t(x);
    return u ? 31 - std::countl_zero(u) : -1;
  }
};

// Transcendentals run over the whole value at once (vector_math.hpp), then land in the
// result through writeLanes like every other handler.
template <void (*kFunction)(const float*, float*, size_t)>
void opVectorUnary(ExecState& s, const Instruction& in) {
  alignas(64) float out[4 * kLanes];
  const float* a = s.creg<float>(in.a);
  for (uint32_t c = 0; c < in.n; c += 4) {
    const uint32_t count = std::min<uint32_t>(4, in.n - c);
    kFunction(a + c * kLanes, out, count * kLanes);
    writeLanes<float>(s, in.result + c * uint32_t(kLanes), count, [&](uint32_t k, uint32_t l) { return out[k * kLanes + l]; });
  }
}

template <void (*kFunction)(const float*, const float*, float*, size_t)>
void opVectorBinary(ExecState& s, const Instruction& in) {
  alignas(64) float out[4 * kLanes];
  const float* a = s.creg<float>(in.a);
  const float* b = s.creg<float>(in.b);
  for (uint32_t c = 0; c < in.n; c += 4) {
    const uint32_t count = std::min<uint32_t>(4, in.n - c);
    kFunction(a + c * kLanes, b + c * kLanes, out, count * kLanes);
    writeLanes<float>(s, in.result + c * uint32_t(kLanes), count, [&](uint32_t k, uint32_t l) { return out[k * kLanes + l]; });
  }
}

// --- Per-lane vector functions. `in.c` is the operand vector size. --------------------

// Per-lane dot product of two `size`-component vectors, lane loop innermost (vectorizes).
inline void dotLanes(const float* a, const float* b, uint32_t size, float* out) {
  for (uint32_t l = 0; l < kLanes; ++l) out[l] = 0.0f;
  for (uint32_t i = 0; i < size; ++i)
    for (uint32_t l = 0; l < kLanes; ++l) out[l] += a[i * kLanes + l] * b[i * kLanes + l];
}

void opLength(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  alignas(64) float d[kLanes];
  dotLanes(a, a, in.c, d);
  writeLanes<float>(s, in.result, 1, [&](uint32_t, uint32_t l) { return std::sqrt(d[l]); });
}

void opDistance(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  const float* b = s.creg<float>(in.b);
  alignas(64) float sum[kLanes] = {};
  for (uint32_t i = 0; i < in.c; ++i)
    for (uint32_t l = 0; l < kLanes; ++l) {
      float d = a[i * kLanes + l] - b[i * kLanes + l];
      sum[l] += d * d;
    }
  writeLanes<float>(s, in.result, 1, [&](uint32_t, uint32_t l) { return std::sqrt(sum[l]); });
}

void opNormalize(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  alignas(64) float inv[kLanes];
  dotLanes(a, a, in.n, inv);
  for (uint32_t l = 0; l < kLanes; ++l) inv[l] = 1.0f / std::sqrt(inv[l]);
  writeLanes<float>(s, in.result, in.n,
                    [&](uint32_t c, uint32_t l) { return a[c * kLanes + l] * inv[l]; });
}

void opCross(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  const float* b = s.creg<float>(in.b);
  alignas(64) float r[3][kLanes];
  for (uint32_t c = 0; c < 3; ++c) {
    const uint32_t i = (c + 1) % 3, j = (c + 2) % 3;
    for (uint32_t l = 0; l < kLanes; ++l)
      r[c][l] = a[i * kLanes + l] * b[j * kLanes + l] - a[j * kLanes + l] * b[i * kLanes + l];
  }
  writeLanes<float>(s, in.result, 3, [&](uint32_t c, uint32_t l) { return r[c][l]; });
}

// faceforward(N, I, Nref) = dot(Nref, I) < 0 ? N : -N
void opFaceForward(ExecState& s, const Instruction& in) {
  const float* n = s.creg<float>(in.a);
  alignas(64) float d[kLanes];
  dotLanes(s.creg<float>(in.c), s.creg<float>(in.b), in.n, d);
  writeLanes<float>(s, in.result, in.n, [&](uint32_t c, uint32_t l) {
    return d[l] < 0.0f ? n[c * kLanes + l] : -n[c * kLanes + l];
  });
}

// reflect(I, N) = I - 2 dot(N, I) N
void opReflect(ExecState& s, const Instruction& in) {
  const float* i = s.creg<float>(in.a);
  const float* n = s.creg<float>(in.b);
  alignas(64) float d[kLanes];
  dotLanes(n, i, in.n, d);
  writeLanes<float>(s, in.result, in.n, [&](uint32_t c, uint32_t l) {
    return i[c * kLanes + l] - 2.0f * d[l] * n[c * kLanes + l];
  });
}

// refract(I, N, eta): k = 1 - eta^2 (1 - dot(N,I)^2); 0 if k < 0,
// else eta I - (eta dot(N,I) + sqrt(k)) N
void opRefract(ExecState& s, const Instruction& in) {
  const float* i = s.creg<float>(in.a);
  const float* n = s.creg<float>(in.b);
  const float* eta = s.creg<float>(in.c);
  alignas(64) float d[kLanes];
  dotLanes(n, i, in.n, d);
  writeLanes<float>(s, in.result, in.n, [&](uint32_t c, uint32_t l) {
    float e = eta[l];
    float k = 1.0f - e * e * (1.0f - d[l] * d[l]);
    if (k < 0.0f) return 0.0f;
    return e * i[c * kLanes + l] - (e * d[l] + std::sqrt(k)) * n[c * kLanes + l];
  });
}

// ldexp(x, exp) with an int exponent per component.
void opLdexp(ExecState& s, const Instruction& in) {
  const float* x = s.creg<float>(in.a);
  const int32_t* e = s.creg<int32_t>(in.b);
  writeLanes<float>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    size_t i = c * kLanes + l;  // size_t: a uint32_t index could wrap, which stops vectorization
    return std::ldexp(x[i], std::clamp(e[i], -300, 300));
  });
}

// modf / frexp in their struct forms: result words [0, n) the float part, [n, 2n) the other.
template <bool kFrexp>
void opSplitStruct(ExecState& s, const Instruction& in) {
  const float* x = s.creg<float>(in.a);
  const uint32_t n = in.c;
  writeLanes<uint32_t>(s, in.result, 2 * n, [=](uint32_t c, uint32_t l) {
    float v = x[(c % n) * kLanes + l];
    float whole = 0.0f, part;
    int exponent = 0;
    if (kFrexp) part = std::frexp(v, &exponent);
    else part = std::modf(v, &whole);
    uint32_t bits;
    if (c < n) std::memcpy(&bits, &part, 4);
    else if (kFrexp) bits = static_cast<uint32_t>(exponent);
    else std::memcpy(&bits, &whole, 4);
    return bits;
  });
}

// The pointer forms (modf(x, out i), frexp(x, out e)): value result, second part stored.
template <bool kFrexp>
void opSplitPointer(ExecState& s, const Instruction& in) {
  const float* x = s.creg<float>(in.a);
  uint32_t* out = s.reg<uint32_t>(in.b);  // static pointer target
  for (uint32_t c = 0; c < in.n; ++c)
    for (uint32_t l = 0; l < kLanes; ++l) {
      if (!laneIn(s.active, l)) continue;
      float v = x[c * kLanes + l], whole = 0.0f;
      int exponent = 0;
      if (kFrexp) {
        std::frexp(v, &exponent);
        out[c * kLanes + l] = static_cast<uint32_t>(exponent);
      } else {
        std::modf(v, &whole);
        std::memcpy(&out[c * kLanes + l], &whole, 4);
      }
    }
  writeLanes<float>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    float v = x[c * kLanes + l], whole;
    int exponent;
    return kFrexp ? std::frexp(v, &exponent) : std::modf(v, &whole);
  });
}

}  // namespace

void lowerMatrixFunction(Decoder& d, const RawInstruction& ri, uint32_t instruction);
void lowerPackFunction(Decoder& d, const RawInstruction& ri, uint32_t instruction);
bool isMatrixFunction(uint32_t instruction);
bool isPackFunction(uint32_t instruction);
void lowerInterpolateFunction(Decoder& d, const RawInstruction& ri, uint32_t instruction);

namespace {

Handler elementwise450(uint32_t op, int* operands) {
  *operands = 1;
  switch (op) {
    case GLSLstd450Round: case GLSLstd450RoundEven: return unaryHandler<float, float, Round>;
    case GLSLstd450Trunc: return unaryHandler<float, float, Trunc>;
    case GLSLstd450FAbs: return unaryHandler<float, float, FAbs>;
    case GLSLstd450SAbs: return unaryHandler<int32_t, int32_t, SAbs>;
    case GLSLstd450FSign: return unaryHandler<float, float, FSign>;
    case GLSLstd450SSign: return unaryHandler<int32_t, int32_t, SSign>;
    case GLSLstd450Floor: return unaryHandler<float, float, Floor>;
    case GLSLstd450Ceil: return unaryHandler<float, float, Ceil>;
    case GLSLstd450Fract: return unaryHandler<float, float, Fract>;
    case GLSLstd450Radians: return unaryHandler<float, float, Radians>;
    case GLSLstd450Degrees: return unaryHandler<float, float, Degrees>;
    case GLSLstd450Sin: return opVectorUnary<vmath::sin>;
    case GLSLstd450Cos: return opVectorUnary<vmath::cos>;
    case GLSLstd450Tan: return opVectorUnary<vmath::tan>;
    case GLSLstd450Asin: return opVectorUnary<vmath::asin>;
    case GLSLstd450Acos: return opVectorUnary<vmath::acos>;
    case GLSLstd450Atan: return opVectorUnary<vmath::atan>;
    case GLSLstd450Sinh: return opVectorUnary<vmath::sinh>;
    case GLSLstd450Cosh: return opVectorUnary<vmath::cosh>;
    case GLSLstd450Tanh: return opVectorUnary<vmath::tanh>;
    case GLSLstd450Asinh: return opVectorUnary<vmath::asinh>;
    case GLSLstd450Acosh: return opVectorUnary<vmath::acosh>;
    case GLSLstd450Atanh: return opVectorUnary<vmath::atanh>;
    case GLSLstd450Exp: return opVectorUnary<vmath::exp>;
    case GLSLstd450Log: return opVectorUnary<vmath::log>;
    case GLSLstd450Exp2: return opVectorUnary<vmath::exp2>;
    case GLSLstd450Log2: return opVectorUnary<vmath::log2>;
    case GLSLstd450Sqrt: return unaryHandler<float, float, Sqrt>;
    case GLSLstd450InverseSqrt: return unaryHandler<float, float, InverseSqrt>;
    case GLSLstd450FindILsb: return unaryHandler<uint32_t, int32_t, FindILsb>;
    case GLSLstd450FindUMsb: return unaryHandler<uint32_t, int32_t, FindUMsb>;
    case GLSLstd450FindSMsb: return unaryHandler<int32_t, int32_t, FindSMsb>;
    default: break;
  }
  *operands = 2;
  switch (op) {
    case GLSLstd450Atan2: return opVectorBinary<vmath::atan2>;
    case GLSLstd450Pow: return opVectorBinary<vmath::pow>;
    case GLSLstd450FMin: return binaryHandler<float, float, FMin>;
    case GLSLstd450FMax: return binaryHandler<float, float, FMax>;
    case GLSLstd450NMin: return binaryHandler<float, float, FMin>;
    case GLSLstd450NMax: return binaryHandler<float, float, FMax>;
    case GLSLstd450SMin: return binaryHandler<int32_t, int32_t, SMin>;
    case GLSLstd450SMax: return binaryHandler<int32_t, int32_t, SMax>;
    case GLSLstd450UMin: return binaryHandler<uint32_t, uint32_t, UMin>;
    case GLSLstd450UMax: return binaryHandler<uint32_t, uint32_t, UMax>;
    case GLSLstd450Step: return binaryHandler<float, float, Step>;
    default: break;
  }
  *operands = 3;
  switch (op) {
    case GLSLstd450FClamp: return ternaryHandler<float, float, FClamp>;
    case GLSLstd450NClamp: return ternaryHandler<float, float, FClamp>;
    case GLSLstd450SClamp: return ternaryHandler<int32_t, int32_t, SClamp>;
    case GLSLstd450UClamp: return ternaryHandler<uint32_t, uint32_t, UClamp>;
    case GLSLstd450FMix: return ternaryHandler<float, float, FMix>;
    case GLSLstd450Fma: return ternaryHandler<float, float, Fma>;
    case GLSLstd450SmoothStep: return ternaryHandler<float, float, SmoothStep>;
    default: break;
  }
  return nullptr;
}

// "result = f(operands)" where the extended instruction's operands start at word 5.
Instruction& emitExt(Decoder& d, const RawInstruction& ri, Handler h, int operands) {
  Instruction& in = d.emit(ri, h, d.defineResult(ri.operand(1), ri.operand(2)));
  in.n = d.type(ri.operand(1)).words;
  if (operands > 0) in.a = d.reg(ri.operand(5));
  if (operands > 1) in.b = d.reg(ri.operand(6));
  if (operands > 2) in.c = d.reg(ri.operand(7));
  return in;
}

}  // namespace

bool lowerGlslStd450(Decoder& d, const RawInstruction& ri) {
  if (ri.op != spv::OpExtInst || ri.operand(3) != d.glslStd450Set) return false;
  const uint32_t op = ri.operand(4);
  d.module().typeOfId[ri.operand(2)] = ri.operand(1);
  int operands = 0;
  if (Handler h = elementwise450(op, &operands)) {
    emitExt(d, ri, h, operands);
    return true;
  }
  if (isMatrixFunction(op)) {
    lowerMatrixFunction(d, ri, op);
    return true;
  }
  if (isPackFunction(op)) {
    lowerPackFunction(d, ri, op);
    return true;
  }
  switch (op) {
    case GLSLstd450Length: emitExt(d, ri, opLength, 1).c = d.wordsOf(ri.operand(5)); return true;
    case GLSLstd450Distance: emitExt(d, ri, opDistance, 2).c = d.wordsOf(ri.operand(5)); return true;
    case GLSLstd450Normalize: emitExt(d, ri, opNormalize, 1); return true;
    case GLSLstd450Cross: emitExt(d, ri, opCross, 2); return true;
    case GLSLstd450FaceForward: emitExt(d, ri, opFaceForward, 3); return true;
    case GLSLstd450Reflect: emitExt(d, ri, opReflect, 2); return true;
    case GLSLstd450Refract: emitExt(d, ri, opRefract, 3); return true;
    case GLSLstd450Ldexp: emitExt(d, ri, opLdexp, 2); return true;
    case GLSLstd450ModfStruct: case GLSLstd450FrexpStruct:
      emitExt(d, ri, op == GLSLstd450FrexpStruct ? opSplitStruct<true> : opSplitStruct<false>, 1)
          .c = d.wordsOf(ri.operand(5));
      return true;
    case GLSLstd450Modf: case GLSLstd450Frexp: {
      auto target = d.staticPointer(ri.operand(6));
      if (!target) {
        d.refuse(ri, "modf/frexp into a dynamically indexed variable is not implemented");
        return true;
      }
      Instruction& in = emitExt(d, ri, op == GLSLstd450Frexp ? opSplitPointer<true> : opSplitPointer<false>, 1);
      in.b = *target;
      return true;
    }
    case GLSLstd450InterpolateAtCentroid: case GLSLstd450InterpolateAtSample:
    case GLSLstd450InterpolateAtOffset:
      lowerInterpolateFunction(d, ri, op);
      return true;
    default:
      d.refuse(ri, "GLSL.std.450 instruction " + std::to_string(op) + " is not implemented");
      return true;
  }
}

}  // namespace pipette::interp
