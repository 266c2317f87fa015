// One channel of an image as floats (top row first), and the separable convolution the SSIM
// and FLIP metrics are built on: a 2D kernel k(x, y) = kx(x) ky(y) applied as a horizontal
// then a vertical pass, with coordinates clamped to the edge (as FLIP's reference does).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pipette::grader {

struct Plane {
  uint32_t width = 0, height = 0;
  std::vector<float> values;

  Plane() = default;
  Plane(uint32_t w, uint32_t h, float fill = 0.0f) : width(w), height(h), values(size_t(w) * h, fill) {}
  float& at(uint32_t x, uint32_t y) { return values[size_t(y) * width + x]; }
  float at(uint32_t x, uint32_t y) const { return values[size_t(y) * width + x]; }
};

// A centred kernel of odd length 2r + 1: weights[i] is the weight of offset i - r.
using Kernel1D = std::vector<float>;

// out(x, y) = sum_{i,j} kx[i] ky[j] in(clamp(x + i - rx), clamp(y + j - ry)).
Plane convolveSeparable(const Plane& in, const Kernel1D& kx, const Kernel1D& ky);

// Element-wise product, for the second moments SSIM filters (x*x, y*y, x*y).
Plane multiply(const Plane& a, const Plane& b);

}  // namespace pipette::grader
