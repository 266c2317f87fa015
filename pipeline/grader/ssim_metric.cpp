// SSIM by the paper's equations. Each local statistic is a Gaussian-weighted moment (Eqs.
// 14-16), computed as a separable convolution of x, y, x^2, y^2 and xy:
//   mu_x = w * x,   sigma_x^2 = w * x^2 - mu_x^2,   sigma_xy = w * (x y) - mu_x mu_y,
// and combined by Eq. (13):
//   SSIM = (2 mu_x mu_y + C1)(2 sigma_xy + C2) / ((mu_x^2 + mu_y^2 + C1)(sigma_x^2 + sigma_y^2 + C2)),
// with C1 = (K1 L)^2 and C2 = (K2 L)^2 (Eq. 7, 9).
#include "pipeline/grader/ssim_metric.hpp"

#include <cmath>

namespace pipette::grader {
namespace {

constexpr int kWindow = 11;
constexpr int kRadius = kWindow / 2;
constexpr double kSigma = 1.5, kK1 = 0.01, kK2 = 0.03, kRange = 1.0;
constexpr double kC1 = (kK1 * kRange) * (kK1 * kRange), kC2 = (kK2 * kRange) * (kK2 * kRange);

// The 2D window is exp(-(i^2 + j^2) / (2 sigma^2)), normalised: it is the product of this
// normalised 1D Gaussian with itself.
Kernel1D gaussianWindow() {
  Kernel1D k(kWindow);
  double sum = 0;
  for (int i = 0; i < kWindow; ++i) sum += k[i] = float(std::exp(-double((i - kRadius) * (i - kRadius)) / (2 * kSigma * kSigma)));
  for (float& v : k) v = float(v / sum);
  return k;
}

double ssimFormula(double mx, double my, double vx, double vy, double cxy) {
  return ((2 * mx * my + kC1) * (2 * cxy + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
}

// Whole-image statistics with uniform weights, for images smaller than the window.
SsimResult globalSsim(const Plane& x, const Plane& y) {
  double n = double(x.values.size()), mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
  for (size_t i = 0; i < x.values.size(); ++i) {
    double a = x.values[i], b = y.values[i];
    mx += a, my += b, xx += a * a, yy += b * b, xy += a * b;
  }
  mx /= n, my /= n;
  SsimResult r;
  r.mean = ssimFormula(mx, my, xx / n - mx * mx, yy / n - my * my, xy / n - mx * my);
  r.map = Plane(x.width, x.height, float(r.mean));
  return r;
}

}  // namespace

Plane lumaOf(const Image& image) {
  Plane p(image.width, image.height);
  for (size_t i = 0; i < p.values.size(); ++i)
    p.values[i] = 0.2989f * image.rgba[i * 4] + 0.5870f * image.rgba[i * 4 + 1] + 0.1140f * image.rgba[i * 4 + 2];
  return p;
}

SsimResult computeSsim(const Plane& x, const Plane& y) {
  if (x.values.empty()) return {};
  if (x.width < uint32_t(kWindow) || x.height < uint32_t(kWindow)) return globalSsim(x, y);
  const Kernel1D w = gaussianWindow();
  Plane mx = convolveSeparable(x, w, w), my = convolveSeparable(y, w, w);
  Plane xx = convolveSeparable(multiply(x, x), w, w), yy = convolveSeparable(multiply(y, y), w, w);
  Plane xy = convolveSeparable(multiply(x, y), w, w);
  SsimResult r;
  r.map = Plane(x.width, x.height, 1.0f);
  double sum = 0;
  size_t count = 0;
  // Only windows that lie wholly inside the image ("valid"), so the edge clamp never enters.
  for (uint32_t py = kRadius; py + kRadius < x.height; ++py) {
    for (uint32_t px = kRadius; px + kRadius < x.width; ++px) {
      double a = mx.at(px, py), b = my.at(px, py);
      double s = ssimFormula(a, b, xx.at(px, py) - a * a, yy.at(px, py) - b * b, xy.at(px, py) - a * b);
      r.map.at(px, py) = float(s);
      sum += s, ++count;
    }
  }
  r.mean = sum / double(count);
  return r;
}

SsimResult computeSsim(const Image& expected, const Image& actual) {
  return computeSsim(lumaOf(expected), lumaOf(actual));
}

}  // namespace pipette::grader
