// Where and how an actual image differs from the expected one, for the student: the pixels
// beyond a tolerance (how many, their bounding box), the worst few with both colours, a heat
// image of the difference, and an enlarged crop around the worst pixel.
#pragma once
#include <vector>

#include "pipeline/grader/grade_result.hpp"
#include "pipeline/grader/image.hpp"
#include "pipeline/grader/plane.hpp"

namespace pipette::grader {

// Pixels whose largest channel difference exceeds `tolerance`; nullopt when none does.
std::optional<MismatchRegion> findMismatch(const Plane& maxChannelDifference, float tolerance);

// The `count` worst pixels, worst first, each at least `spacing` pixels from the ones before
// (so they show different places); ties go to the lower, then the leftmost pixel.
std::vector<PixelSample> worstPixels(const Image& expected, const Image& actual, const Plane& difference,
                                     size_t count = 3, uint32_t spacing = 12);

// A black -> red -> yellow -> white ramp of `error` scaled so that `full` is white.
Image heatImage(const Plane& error, float full);

// expected | actual around `at` (GL coordinates), `size` pixels square, enlarged `zoom` times,
// side by side with a one-pixel gap.
Image cropPair(const Image& expected, const Image& actual, const PixelSample& at, uint32_t size, uint32_t zoom);

}  // namespace pipette::grader
