// LDR-FLIP (Andersson, Nilsson, Akenine-Moller, Oskarsson, Astrom, Fairchild, "FLIP: A
// Difference Evaluator for Alternating Images", HPG 2020): a per-pixel perceptual error in
// [0, 1] between a reference and a test image seen at `pixelsPerDegree`, from a colour
// pipeline (contrast sensitivity filters in YyCxCz, Hunt-adjusted HyAB, Section 4.1) and a
// feature pipeline (edges and points on the achromatic channel, Section 4.2), combined by
// Eq. (10). The mean of the map is the usual single-number gate.
#pragma once
#include "pipeline/grader/image.hpp"
#include "pipeline/grader/plane.hpp"

namespace pipette::grader {

// The paper's default viewing condition: a 0.7 m wide 3840-pixel monitor seen from 0.7 m,
// 0.7 * (3840 / 0.7) * pi / 180 = 67.02 pixels per degree.
float defaultPixelsPerDegree();

struct FlipResult {
  double mean = 0.0;
  Plane errorMap;  // per pixel, top row first
};

// Both images sRGB-encoded in [0,1] (alpha ignored), the same size.
FlipResult computeFlip(const Image& reference, const Image& test, float pixelsPerDegree = defaultPixelsPerDegree());

namespace flip {
// The pieces, exposed for the tests that check them against the paper's numbers.
// Radius in pixels of the colour (CSF) filters: ceil(3 sigma_max ppd), Eq. (6), where sigma_max
// = sqrt(b_max / (2 pi^2)) from the widest Gaussian of Table 1 (b = 0.04).
int csfRadius(float ppd);
// Radius of the feature filters: ceil(3 sigma), sigma = 0.5 w ppd with w = 0.082 degrees.
int featureRadius(float ppd);
// c_max, Section 4.1.3: the Hunt-adjusted HyAB distance between pure green and pure blue,
// raised to q_c = 0.7 (the paper: 203 before the power, 41 after).
float maxColorDifference();
// The remapping of a colour distance (already raised to q_c) to [0, 1], Section 4.1.3.
float remapColorDifference(float distance);
}  // namespace flip

}  // namespace pipette::grader
