// GLSL.std.450 packing: pack/unpack of snorm/unorm 4x8 and 2x16, and half 2x16. Packing
// converts with round-to-nearest after clamping, as GLSL specifies.
#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

uint32_t floatToHalf(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  uint32_t sign = (bits >> 16) & 0x8000u;
  int32_t exponent = static_cast<int32_t>((bits >> 23) & 0xffu) - 127 + 15;
  uint32_t mantissa = bits & 0x7fffffu;
  if (((bits >> 23) & 0xffu) == 0xffu) return sign | 0x7c00u | (mantissa ? 0x200u : 0u);
  if (exponent >= 31) return sign | 0x7c00u;
  if (exponent <= 0) {
    if (exponent < -10) return sign;
    mantissa |= 0x800000u;
    uint32_t shift = static_cast<uint32_t>(14 - exponent);
    uint32_t half = mantissa >> shift;
    uint32_t rest = mantissa & ((1u << shift) - 1u), halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (half & 1u))) ++half;
    return sign | half;
  }
  uint32_t half = sign | (static_cast<uint32_t>(exponent) << 10) | (mantissa >> 13);
  uint32_t rest = mantissa & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;
  return half;
}

float halfToFloat(uint32_t h) {
  uint32_t sign = (h & 0x8000u) << 16, exponent = (h >> 10) & 0x1fu, mantissa = h & 0x3ffu;
  float f;
  if (exponent == 0) {
    f = std::ldexp(static_cast<float>(mantissa), -24);
    return sign ? -f : f;
  }
  uint32_t bits = sign | (exponent == 31 ? 0x7f800000u | (mantissa << 13)
                                         : ((exponent + 112) << 23) | (mantissa << 13));
  std::memcpy(&f, &bits, 4);
  return f;
}

// Packs `count` components of `bits` bits each; `snorm` selects the signed mapping.
template <uint32_t kCount, bool kSigned>
void opPackNorm(ExecState& s, const Instruction& in) {
  const float* v = s.creg<float>(in.a);
  constexpr uint32_t kBits = 32 / kCount;
  constexpr float kScale = kSigned ? float((1u << (kBits - 1)) - 1) : float((1u << kBits) - 1);
  writeLanes<uint32_t>(s, in.result, 1, [=](uint32_t, uint32_t l) {
    uint32_t packed = 0;
    for (uint32_t i = 0; i < kCount; ++i) {
      float x = std::clamp(v[i * kLanes + l], kSigned ? -1.0f : 0.0f, 1.0f);
      int32_t q = static_cast<int32_t>(std::nearbyint(x * kScale));
      packed |= (static_cast<uint32_t>(q) & ((1u << kBits) - 1u)) << (i * kBits);
    }
    return packed;
  });
}

template <uint32_t kCount, bool kSigned>
void opUnpackNorm(ExecState& s, const Instruction& in) {
  const uint32_t* p = s.creg<uint32_t>(in.a);
  constexpr uint32_t kBits = 32 / kCount;
  constexpr float kScale = kSigned ? float((1u << (kBits - 1)) - 1) : float((1u << kBits) - 1);
  writeLanes<float>(s, in.result, kCount, [=](uint32_t c, uint32_t l) {
    uint32_t raw = (p[l] >> (c * kBits)) & ((1u << kBits) - 1u);
    if (!kSigned) return static_cast<float>(raw) / kScale;
    int32_t signedValue = static_cast<int32_t>(raw << (32 - kBits)) >> (32 - kBits);
    return std::clamp(static_cast<float>(signedValue) / kScale, -1.0f, 1.0f);
  });
}

void opPackHalf(ExecState& s, const Instruction& in) {
  const float* v = s.creg<float>(in.a);
  writeLanes<uint32_t>(s, in.result, 1, [=](uint32_t, uint32_t l) {
    return floatToHalf(v[l]) | (floatToHalf(v[kLanes + l]) << 16);
  });
}

void opUnpackHalf(ExecState& s, const Instruction& in) {
  const uint32_t* p = s.creg<uint32_t>(in.a);
  writeLanes<float>(s, in.result, 2, [=](uint32_t c, uint32_t l) {
    return halfToFloat((p[l] >> (16 * c)) & 0xffffu);
  });
}

Handler packHandler(uint32_t instruction) {
  switch (instruction) {
    case GLSLstd450PackSnorm4x8: return opPackNorm<4, true>;
    case GLSLstd450PackUnorm4x8: return opPackNorm<4, false>;
    case GLSLstd450PackSnorm2x16: return opPackNorm<2, true>;
    case GLSLstd450PackUnorm2x16: return opPackNorm<2, false>;
    case GLSLstd450PackHalf2x16: return opPackHalf;
    case GLSLstd450UnpackSnorm4x8: return opUnpackNorm<4, true>;
    case GLSLstd450UnpackUnorm4x8: return opUnpackNorm<4, false>;
    case GLSLstd450UnpackSnorm2x16: return opUnpackNorm<2, true>;
    case GLSLstd450UnpackUnorm2x16: return opUnpackNorm<2, false>;
    case GLSLstd450UnpackHalf2x16: return opUnpackHalf;
    default: return nullptr;
  }
}

}  // namespace

bool isPackFunction(uint32_t instruction) { return packHandler(instruction) != nullptr; }

void lowerPackFunction(Decoder& d, const RawInstruction& ri, uint32_t instruction) {
  Instruction& in = d.emit(ri, packHandler(instruction), d.defineResult(ri.operand(1), ri.operand(2)));
  in.a = d.reg(ri.operand(5));
  in.n = d.type(ri.operand(1)).words;
}

}  // namespace pipette::interp
