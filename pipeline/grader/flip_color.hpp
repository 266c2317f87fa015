// The colour spaces of FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating
// Images", HPG 2020, Section 4.1): sRGB -> linear RGB -> CIE XYZ -> the opponent space YyCxCz
// in which the contrast sensitivity filters act, and back; then CIELAB with the Hunt
// adjustment and the HyAB distance the colour difference is measured with. All relative to
// the D65 white of linear RGB (1, 1, 1).
#pragma once
#include <glm/vec3.hpp>

namespace pipette::grader::flip {

// IEC 61966-2-1's sRGB transfer function, inverted (display value -> linear light).
float srgbToLinear(float c);
glm::vec3 linearRgbToXyz(glm::vec3 rgb);
glm::vec3 xyzToLinearRgb(glm::vec3 xyz);
// YyCxCz (Eq. 1-3): Yy = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn).
glm::vec3 xyzToYcxcz(glm::vec3 xyz);
glm::vec3 ycxczToXyz(glm::vec3 ycc);
// CIE 1976 L*a*b* relative to the same white.
glm::vec3 xyzToLab(glm::vec3 xyz);
// The Hunt effect (Section 4.1.2): chroma scales with lightness, a* and b* times 0.01 L*.
glm::vec3 huntAdjust(glm::vec3 lab);
// HyAB (Eq. 8): |L1 - L2| + sqrt((a1 - a2)^2 + (b1 - b2)^2).
float hyab(glm::vec3 lab1, glm::vec3 lab2);

}  // namespace pipette::grader::flip
