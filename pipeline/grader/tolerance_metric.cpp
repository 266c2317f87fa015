// The per-channel tolerance comparison.
#include "pipeline/grader/tolerance_metric.hpp"

#include <algorithm>
#include <cmath>

namespace pipette::grader {

ToleranceResult compareWithTolerance(const Image& expected, const Image& actual, float tolerance, bool compareAlpha) {
  ToleranceResult r;
  r.total = expected.pixelCount();
  r.maxChannelDifference = Plane(expected.width, expected.height);
  // Half an 8-bit step of slack, so "tolerance = 2/255" accepts exactly two steps even
  // after the byte -> float division rounds.
  const float limit = tolerance + 0.5f / 255.0f;
  const int channels = compareAlpha ? 4 : 3;
  for (size_t i = 0; i < r.total; ++i) {
    float worst = 0.0f;
    for (int c = 0; c < channels; ++c) {
      float d = std::fabs(expected.rgba[i * 4 + c] - actual.rgba[i * 4 + c]);
      worst = std::isnan(d) ? 1.0f : std::max(worst, d);
    }
    r.maxChannelDifference.values[i] = worst;
    if (worst > limit) ++r.differing;
  }
  return r;
}

}  // namespace pipette::grader
