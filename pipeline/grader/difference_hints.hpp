// Reading a mismatch the way a teaching assistant would, from the two pictures alone: is the
// student's picture darker or brighter where it differs, did the highlight move, shrink or
// vanish, and are there black pixels where the expected picture has colour (which is what
// NaN becomes on the way to an 8-bit target). Each hint is one sentence; none when the
// pictures do not suggest one.
#pragma once
#include <string>
#include <vector>

#include "pipeline/grader/image.hpp"
#include "pipeline/grader/plane.hpp"

namespace pipette::grader {

std::vector<std::string> differenceHints(const Image& expected, const Image& actual, const Plane& maxChannelDifference,
                                         float tolerance);

}  // namespace pipette::grader
