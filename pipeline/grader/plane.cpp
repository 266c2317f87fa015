// Separable convolution with clamp-to-edge addressing.
#include "pipeline/grader/plane.hpp"

#include <algorithm>

namespace pipette::grader {
namespace {

// One pass along x (horizontal = true) or y.
Plane pass(const Plane& in, const Kernel1D& k, bool horizontal) {
  Plane out(in.width, in.height);
  const int r = int(k.size() / 2);
  const int w = int(in.width), h = int(in.height);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float sum = 0.0f;
      for (int i = -r; i <= r; ++i) {
        int sx = horizontal ? std::clamp(x + i, 0, w - 1) : x;
        int sy = horizontal ? y : std::clamp(y + i, 0, h - 1);
        sum += k[size_t(i + r)] * in.values[size_t(sy) * w + sx];
      }
      out.values[size_t(y) * w + x] = sum;
    }
  }
  return out;
}

}  // namespace

Plane convolveSeparable(const Plane& in, const Kernel1D& kx, const Kernel1D& ky) {
  if (in.values.empty()) return in;
  return pass(pass(in, kx, true), ky, false);
}

Plane multiply(const Plane& a, const Plane& b) {
  Plane out(a.width, a.height);
  for (size_t i = 0; i < out.values.size(); ++i) out.values[i] = a.values[i] * b.values[i];
  return out;
}

}  // namespace pipette::grader
