// LDR-FLIP by the paper's sections and equations:
//  - 4.1.1 spatial filtering: each YyCxCz channel is convolved with the spatial form of its
//    contrast sensitivity function, a sum of Gaussians (Eq. 5)
//      S(x) = a1 sqrt(pi / b1) exp(-pi^2 x^2 / b1) + a2 sqrt(pi / b2) exp(-pi^2 x^2 / b2)
//    with x in degrees (pixel offset / ppd) and Table 1's parameters, normalised to unit sum
//    over the (2r+1)^2 window of Eq. (6). Each Gaussian is separable, so the filter is two
//    separable passes blended by their window mass, which equals the normalised 2D kernel.
//  - 4.1.2 the filtered colours go back to linear RGB, are clamped to [0,1], then to L*a*b*
//    with the Hunt adjustment; 4.1.3 their HyAB distance is raised to q_c = 0.7 and remapped
//    piecewise-linearly with p_c = 0.4, p_t = 0.95 against c_max.
//  - 4.2 features on the achromatic channel, normalised to [0,1] as (Yy + 16) / 116: edges
//    (first derivative of a Gaussian of sigma 0.5 w ppd) and points (second derivative), each
//    kernel's positive and negative weights normalised to +1 and -1; the feature difference
//    Eq. (9) dE_f = (max(| |edge_R| - |edge_T| |, | |point_R| - |point_T| |) / sqrt(2))^q_f, q_f = 0.5.
//  - 4.3 the error, Eq. (10): dE = dE_c^(1 - dE_f).
#include "pipeline/grader/flip_metric.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>

#include "pipeline/grader/flip_color.hpp"

namespace pipette::grader {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kQc = 0.7f, kPc = 0.4f, kPt = 0.95f, kW = 0.082f, kQf = 0.5f;

// Table 1: (a1, b1, a2, b2) for the achromatic, red-green and blue-yellow channels.
struct CsfParameters {
  float a1, b1, a2, b2;
};
constexpr std::array<CsfParameters, 3> kCsf{{{1.0f, 0.0047f, 0.0f, 1e-5f},
                                             {1.0f, 0.0053f, 0.0f, 1e-5f},
                                             {34.1f, 0.04f, 13.5f, 0.025f}}};
constexpr float kWidestB = 0.04f;

// exp(-pi^2 x^2 / b) at x = i / ppd, unnormalised; its sum is returned in `mass`.
Kernel1D csfGaussian(float b, int radius, float ppd, double& mass) {
  Kernel1D k(size_t(2 * radius + 1));
  mass = 0;
  for (int i = -radius; i <= radius; ++i) {
    float x = float(i) / ppd;
    mass += k[size_t(i + radius)] = std::exp(-kPi * kPi * x * x / b);
  }
  for (float& v : k) v = float(v / mass);
  return k;
}

// One channel through its CSF: the amplitude of Gaussian i over the 2D window is
// a_i sqrt(pi / b_i) mass_i^2, and the normalised filter blends the two unit-sum passes by it.
Plane filterChannel(const Plane& channel, const CsfParameters& p, int radius, float ppd) {
  double m1, m2;
  Kernel1D g1 = csfGaussian(p.b1, radius, ppd, m1);
  Plane f1 = convolveSeparable(channel, g1, g1);
  if (p.a2 == 0.0f) return f1;
  Kernel1D g2 = csfGaussian(p.b2, radius, ppd, m2);
  Plane f2 = convolveSeparable(channel, g2, g2);
  double w1 = p.a1 * std::sqrt(kPi / p.b1) * m1 * m1, w2 = p.a2 * std::sqrt(kPi / p.b2) * m2 * m2;
  for (size_t i = 0; i < f1.values.size(); ++i) f1.values[i] = float((w1 * f1.values[i] + w2 * f2.values[i]) / (w1 + w2));
  return f1;
}

struct Ycxcz {
  std::array<Plane, 3> channels;
};

Ycxcz toYcxcz(const Image& image) {
  Ycxcz out;
  for (Plane& p : out.channels) p = Plane(image.width, image.height);
  for (size_t i = 0; i < image.pixelCount(); ++i) {
    glm::vec3 srgb(image.rgba[i * 4], image.rgba[i * 4 + 1], image.rgba[i * 4 + 2]);
    srgb = glm::clamp(srgb, 0.0f, 1.0f);
    glm::vec3 linear(flip::srgbToLinear(srgb.r), flip::srgbToLinear(srgb.g), flip::srgbToLinear(srgb.b));
    glm::vec3 ycc = flip::xyzToYcxcz(flip::linearRgbToXyz(linear));
    for (int c = 0; c < 3; ++c) out.channels[c].values[i] = ycc[c];
  }
  return out;
}

// 4.1.1 + 4.1.2: filtered, clamped to the RGB cube, Hunt-adjusted L*a*b*, per pixel.
std::vector<glm::vec3> perceivedColors(const Ycxcz& ycc, float ppd) {
  const int radius = flip::csfRadius(ppd);
  std::array<Plane, 3> filtered;
  for (int c = 0; c < 3; ++c) filtered[c] = filterChannel(ycc.channels[c], kCsf[c], radius, ppd);
  std::vector<glm::vec3> out(filtered[0].values.size());
  for (size_t i = 0; i < out.size(); ++i) {
    glm::vec3 v(filtered[0].values[i], filtered[1].values[i], filtered[2].values[i]);
    glm::vec3 rgb = glm::clamp(flip::xyzToLinearRgb(flip::ycxczToXyz(v)), 0.0f, 1.0f);
    out[i] = flip::huntAdjust(flip::xyzToLab(flip::linearRgbToXyz(rgb)));
  }
  return out;
}

// The 1D factors of the feature kernels: the Gaussian g (unit sum), its first derivative
// -x g and second derivative (x^2 / sigma^2 - 1) g, each with positive weights summing to 1
// and negative ones to -1 (which makes the 2D kernel k(x) g(y) normalised the same way).
struct FeatureKernels {
  Kernel1D gaussian, edge, point;
};

void normalizeSigned(Kernel1D& k) {
  double pos = 0, neg = 0;
  for (float v : k) (v > 0 ? pos : neg) += v;
  for (float& v : k) v = float(v > 0 ? v / pos : v / -neg);
}

FeatureKernels featureKernels(float ppd) {
  const float sigma = 0.5f * kW * ppd;
  const int radius = flip::featureRadius(ppd);
  FeatureKernels k;
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    float x = float(i), g = std::exp(-x * x / (2 * sigma * sigma));
    k.gaussian.push_back(g), sum += g;
    k.edge.push_back(-x * g);
    k.point.push_back((x * x / (sigma * sigma) - 1.0f) * g);
  }
  for (float& v : k.gaussian) v = float(v / sum);
  normalizeSigned(k.edge);
  normalizeSigned(k.point);
  return k;
}

// |gradient| of the edge and the point detector at every pixel.
struct Features {
  Plane edge, point;
};

Features detectFeatures(const Plane& achromatic, const FeatureKernels& k) {
  Plane ex = convolveSeparable(achromatic, k.edge, k.gaussian), ey = convolveSeparable(achromatic, k.gaussian, k.edge);
  Plane px = convolveSeparable(achromatic, k.point, k.gaussian), py = convolveSeparable(achromatic, k.gaussian, k.point);
  Features f{Plane(achromatic.width, achromatic.height), Plane(achromatic.width, achromatic.height)};
  for (size_t i = 0; i < ex.values.size(); ++i) {
    f.edge.values[i] = std::hypot(ex.values[i], ey.values[i]);
    f.point.values[i] = std::hypot(px.values[i], py.values[i]);
  }
  return f;
}

Plane normalizedAchromatic(const Plane& yy) {
  Plane out(yy.width, yy.height);
  for (size_t i = 0; i < out.values.size(); ++i) out.values[i] = (yy.values[i] + 16.0f) / 116.0f;
  return out;
}

}  // namespace

float defaultPixelsPerDegree() { return 0.7f * (3840.0f / 0.7f) * (kPi / 180.0f); }

namespace flip {

int csfRadius(float ppd) { return int(std::ceil(3.0f * std::sqrt(kWidestB / (2.0f * kPi * kPi)) * ppd)); }
int featureRadius(float ppd) { return int(std::ceil(3.0f * 0.5f * kW * ppd)); }

float maxColorDifference() {
  auto lab = [](glm::vec3 rgb) { return huntAdjust(xyzToLab(linearRgbToXyz(rgb))); };
  return std::pow(hyab(lab({0, 1, 0}), lab({0, 0, 1})), kQc);
}

float remapColorDifference(float d) {
  const float cmax = maxColorDifference(), knee = kPc * cmax;
  if (d < knee) return kPt / knee * d;
  return std::min(1.0f, kPt + (d - knee) / (cmax - knee) * (1.0f - kPt));
}

}  // namespace flip

FlipResult computeFlip(const Image& reference, const Image& test, float ppd) {
  FlipResult r;
  r.errorMap = Plane(reference.width, reference.height);
  if (reference.empty()) return r;
  Ycxcz refYcc = toYcxcz(reference), testYcc = toYcxcz(test);
  std::vector<glm::vec3> refColor = perceivedColors(refYcc, ppd), testColor = perceivedColors(testYcc, ppd);
  FeatureKernels kernels = featureKernels(ppd);
  Features refF = detectFeatures(normalizedAchromatic(refYcc.channels[0]), kernels);
  Features testF = detectFeatures(normalizedAchromatic(testYcc.channels[0]), kernels);
  double sum = 0;
  for (size_t i = 0; i < refColor.size(); ++i) {
    float color = flip::remapColorDifference(std::pow(flip::hyab(refColor[i], testColor[i]), kQc));
    float edge = std::fabs(refF.edge.values[i] - testF.edge.values[i]);
    float point = std::fabs(refF.point.values[i] - testF.point.values[i]);
    float feature = std::pow(std::max(edge, point) / std::sqrt(2.0f), kQf);
    float e = std::pow(color, 1.0f - feature);
    r.errorMap.values[i] = e;
    sum += e;
  }
  r.mean = sum / double(refColor.size());
  return r;
}

}  // namespace pipette::grader
