// Derivatives from quad lanes (design decision 4). A quad is lanes 0 1 / 2 3 with lanes 2,3
// one row up: d/dx is the difference along a row, d/dy along a column. Fine derivatives use
// the lane's own row or column; coarse ones use the quad's first row and first column for
// all four lanes (what GPUs do, and what GLSL's dFdx() may return).
#include <cmath>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

enum class Axis { X, Y };

template <Axis kAxis, bool kFine>
inline float difference(const float* v, uint32_t l) {
  const uint32_t q = l & ~3u, x = l & 1u, y = (l >> 1) & 1u;
  if (kAxis == Axis::X) {
    const uint32_t row = kFine ? q + 2 * y : q;
    return v[row + 1] - v[row];
  }
  const uint32_t column = kFine ? q + x : q;
  return v[column + 2] - v[column];
}

// difference() for all lanes of one component, a quad at a time: the same subtractions
// without the per-lane index arithmetic, so the loop compiles to a few vector shuffles.
template <Axis kAxis, bool kFine>
inline void quadDifferences(const float* v, float* out) {
  for (uint32_t q = 0; q < kLanes; q += 4) {
    float d0, d1, d2, d3;
    if (kAxis == Axis::X) {
      d0 = d1 = v[q + 1] - v[q];
      d2 = d3 = kFine ? v[q + 3] - v[q + 2] : d0;
    } else {
      d0 = d2 = v[q + 2] - v[q];
      d1 = d3 = kFine ? v[q + 3] - v[q + 1] : d0;
    }
    out[q] = d0, out[q + 1] = d1, out[q + 2] = d2, out[q + 3] = d3;
  }
}

template <Axis kAxis, bool kFine>
void opDerivative(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  const uint32_t n = in.n < 4 ? in.n : 4;  // derivatives apply to scalars and vectors: n <= 4
  if (!s.divergent) {  // straight into the result (an SSA value, never the operand)
    float* out = s.reg<float>(in.result);
    for (uint32_t c = 0; c < n; ++c) quadDifferences<kAxis, kFine>(a + c * kLanes, out + c * kLanes);
    return;
  }
  float d[4 * kLanes];
  for (uint32_t c = 0; c < n; ++c) quadDifferences<kAxis, kFine>(a + c * kLanes, d + c * kLanes);
  writeLanes<float>(s, in.result, n, [&d](uint32_t c, uint32_t l) { return d[c * kLanes + l]; });
}

template <bool kFine>
void opFwidth(ExecState& s, const Instruction& in) {
  const float* a = s.creg<float>(in.a);
  writeLanes<float>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    return std::fabs(difference<Axis::X, kFine>(a + c * kLanes, l)) +
           std::fabs(difference<Axis::Y, kFine>(a + c * kLanes, l));
  });
}

}  // namespace

bool lowerDerivative(Decoder& d, const RawInstruction& ri) {
  Handler h = nullptr;
  switch (ri.op) {
    // Plain dFdx/dFdy are coarse here, as on most GPUs and in llvmpipe.
    case spv::OpDPdx: case spv::OpDPdxCoarse: h = opDerivative<Axis::X, false>; break;
    case spv::OpDPdy: case spv::OpDPdyCoarse: h = opDerivative<Axis::Y, false>; break;
    case spv::OpDPdxFine: h = opDerivative<Axis::X, true>; break;
    case spv::OpDPdyFine: h = opDerivative<Axis::Y, true>; break;
    case spv::OpFwidth: case spv::OpFwidthCoarse: h = opFwidth<false>; break;
    case spv::OpFwidthFine: h = opFwidth<true>; break;
    default: return false;
  }
  if (d.module().stage != Stage::Fragment) {
    d.refuse(ri, "derivatives exist only in fragment shaders");
    return true;
  }
  d.module().usesDerivatives = true;
  emitElementwise(d, ri, h, 1);
  return true;
}

}  // namespace pipette::interp

// interpolateAtCentroid/AtSample/AtOffset. Pipette rasterizes one sample per pixel at its
// centre, so the first two read the input as interpolated; AtOffset extrapolates linearly
// with the quad's derivatives: v + dFdx(v) * offset.x + dFdy(v) * offset.y.
namespace pipette::interp {

namespace {

void opInterpolateAtOffset(ExecState& s, const Instruction& in) {
  const float* v = s.creg<float>(in.a);
  const float* offset = s.creg<float>(in.b);
  writeLanes<float>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    const float* vc = v + c * kLanes;
    return vc[l] + difference<Axis::X, false>(vc, l) * offset[l] +
           difference<Axis::Y, false>(vc, l) * offset[kLanes + l];
  });
}

void opInterpolateCopy(ExecState& s, const Instruction& in) { copyLanes(s, in.result, in.a, in.n); }

}  // namespace

void lowerInterpolateFunction(Decoder& d, const RawInstruction& ri, uint32_t instruction) {
  auto source = d.staticPointer(ri.operand(5));
  if (!source) {
    d.refuse(ri, "interpolateAt* of a dynamically indexed input is not implemented");
    return;
  }
  bool offset = instruction == 78;  // GLSLstd450InterpolateAtOffset
  Instruction& in = d.emit(ri, offset ? opInterpolateAtOffset : opInterpolateCopy,
                           d.defineResult(ri.operand(1), ri.operand(2)));
  in.a = *source;
  in.n = d.type(ri.operand(1)).words;
  if (offset) in.b = d.reg(ri.operand(6));
}

}  // namespace pipette::interp
