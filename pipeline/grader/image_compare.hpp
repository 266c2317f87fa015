// One scene test's picture judged: the chosen metric's value and credit, a one-line summary a
// student understands, the expected/actual/difference images, and the mismatch explanation
// (region, worst pixels, crop). Probes are judged here too.
#pragma once
#include <string>
#include <vector>

#include "pipeline/grader/assignment.hpp"
#include "pipeline/grader/grade_result.hpp"
#include "pipeline/grader/image.hpp"

namespace pipette::grader {

struct ImageVerdict {
  double value = 0;   // the metric's value
  double credit = 0;  // share of the points
  std::string summary;
  std::string details;  // the region and worst pixels in words
  std::vector<LabeledImage> images;
  Explanation explanation;
};

// `expected` and `actual` the same size (a size mismatch is the caller's error message).
ImageVerdict judgeImage(const Comparison& compare, const Image& expected, const Image& actual);
// Probes against the actual image; a probe outside it fails.
ImageVerdict judgeProbes(const Comparison& compare, const std::vector<Probe>& probes, const Image& actual);

// "(0.38, 0.67, 0.64, 1.00)"
std::string formatColor(glm::vec4 c);

}  // namespace pipette::grader
