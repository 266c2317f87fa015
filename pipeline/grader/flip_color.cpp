// FLIP's colour conversions. The RGB <-> XYZ matrix is sRGB's (ITU-R BT.709 primaries, D65
// white); the white point used for YyCxCz and L*a*b* is that matrix applied to RGB (1, 1, 1),
// so that white maps exactly to Yy = L* = 100 with zero chroma.
#include "pipeline/grader/flip_color.hpp"

#include <cmath>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace pipette::grader::flip {
namespace {

// Rows are X, Y, Z; glm is column-major, so the matrix is built transposed.
const glm::mat3 kRgbToXyz = glm::transpose(glm::mat3(0.4124564f, 0.3575761f, 0.1804375f,  //
                                                     0.2126729f, 0.7151522f, 0.0721750f,  //
                                                     0.0193339f, 0.1191920f, 0.9503041f));
const glm::mat3 kXyzToRgb = glm::inverse(kRgbToXyz);
const glm::vec3 kWhite = kRgbToXyz * glm::vec3(1.0f);

// CIELAB's f(t): the cube root, with the linear segment below (6/29)^3.
float labF(float t) {
  constexpr float d = 6.0f / 29.0f;
  return t > d * d * d ? std::cbrt(t) : t / (3.0f * d * d) + 4.0f / 29.0f;
}

}  // namespace

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

glm::vec3 linearRgbToXyz(glm::vec3 rgb) { return kRgbToXyz * rgb; }
glm::vec3 xyzToLinearRgb(glm::vec3 xyz) { return kXyzToRgb * xyz; }

glm::vec3 xyzToYcxcz(glm::vec3 xyz) {
  glm::vec3 n = xyz / kWhite;
  return {116.0f * n.y - 16.0f, 500.0f * (n.x - n.y), 200.0f * (n.y - n.z)};
}

glm::vec3 ycxczToXyz(glm::vec3 ycc) {
  float y = (ycc.x + 16.0f) / 116.0f;
  float x = ycc.y / 500.0f + y;
  float z = y - ycc.z / 200.0f;
  return glm::vec3(x, y, z) * kWhite;
}

glm::vec3 xyzToLab(glm::vec3 xyz) {
  glm::vec3 n = xyz / kWhite;
  float fx = labF(n.x), fy = labF(n.y), fz = labF(n.z);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

glm::vec3 huntAdjust(glm::vec3 lab) { return {lab.x, 0.01f * lab.x * lab.y, 0.01f * lab.x * lab.z}; }

float hyab(glm::vec3 a, glm::vec3 b) {
  float da = a.y - b.y, db = a.z - b.z;
  return std::fabs(a.x - b.x) + std::sqrt(da * da + db * db);
}

}  // namespace pipette::grader::flip
