// Conversions between float, int and uint, and bit casts. Out-of-range float-to-integer
// conversions are undefined in SPIR-V; here they saturate (NaN gives 0) so that no lane can
// trigger C++ undefined behaviour.
#include <cmath>
#include <cstring>
#include <limits>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

struct FToS {
  static int32_t apply(float f) {
    if (!(f == f)) return 0;
    if (f >= 2147483647.0f) return std::numeric_limits<int32_t>::max();
    if (f <= -2147483648.0f) return std::numeric_limits<int32_t>::min();
    return static_cast<int32_t>(f);
  }
};
struct FToU {
  static uint32_t apply(float f) {
    if (!(f > 0.0f)) return 0;
    if (f >= 4294967295.0f) return std::numeric_limits<uint32_t>::max();
    return static_cast<uint32_t>(f);
  }
};
struct SToF { static float apply(int32_t i) { return static_cast<float>(i); } };
struct UToF { static float apply(uint32_t u) { return static_cast<float>(u); } };
struct Copy { static uint32_t apply(uint32_t u) { return u; } };

// Rounds a float to the nearest half-precision value (OpQuantizeToF16): 10 mantissa bits,
// exponent range of binary16, overflow to infinity, subnormals flushed to zero.
struct QuantizeF16 {
  static float apply(float f) {
    if (!std::isfinite(f)) return f;
    float a = std::fabs(f);
    if (a >= 65520.0f) return std::copysign(INFINITY, f);
    if (a < 6.103515625e-05f) return std::copysign(0.0f, f);
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    uint32_t lsb = (bits >> 13) & 1u;
    bits = (bits + 0x0fffu + lsb) & ~0x1fffu;  // round to nearest even at bit 13
    std::memcpy(&f, &bits, 4);
    return f;
  }
};

}  // namespace

bool lowerConversion(Decoder& d, const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpConvertFToS: emitElementwise(d, ri, unaryHandler<float, int32_t, FToS>, 1); return true;
    case spv::OpConvertFToU: emitElementwise(d, ri, unaryHandler<float, uint32_t, FToU>, 1); return true;
    case spv::OpConvertSToF: emitElementwise(d, ri, unaryHandler<int32_t, float, SToF>, 1); return true;
    case spv::OpConvertUToF: emitElementwise(d, ri, unaryHandler<uint32_t, float, UToF>, 1); return true;
    case spv::OpQuantizeToF16:
      emitElementwise(d, ri, unaryHandler<float, float, QuantizeF16>, 1);
      return true;
    case spv::OpBitcast: case spv::OpUConvert: case spv::OpSConvert: case spv::OpFConvert:
      // All scalars are 32-bit (other widths are refused with their types): a plain copy.
      emitElementwise(d, ri, unaryHandler<uint32_t, uint32_t, Copy>, 1);
      return true;
    default:
      return false;
  }
}

}  // namespace pipette::interp
