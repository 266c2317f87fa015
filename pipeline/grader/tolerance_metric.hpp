// piglit's comparison, made an image metric: a pixel differs when any channel is off by more
// than a tolerance; a test passes while at most a given fraction of the pixels differ.
#pragma once
#include <cstdint>

#include "pipeline/grader/image.hpp"
#include "pipeline/grader/plane.hpp"

namespace pipette::grader {

struct ToleranceResult {
  uint64_t differing = 0;   // pixels with some channel off by more than the tolerance
  uint64_t total = 0;
  double fractionDiffering() const { return total ? double(differing) / double(total) : 0.0; }
  // Per pixel, the largest channel difference |expected - actual| (in [0,1]).
  Plane maxChannelDifference;
};

// `tolerance` in [0,1] units of a channel (2/255 = two 8-bit steps). Alpha is compared only
// when `compareAlpha`. The images must have the same size.
ToleranceResult compareWithTolerance(const Image& expected, const Image& actual, float tolerance, bool compareAlpha);

}  // namespace pipette::grader
