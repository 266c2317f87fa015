// The image metrics against their papers: SSIM's closed forms (Wang et al. 2004, Eqs. 7-13)
// and a direct evaluation of the windowed statistics; FLIP's constants and extremes as the
// HPG 2020 paper states them (c_max = 41 from a HyAB distance of 203, dE = 1 for pure green
// against pure blue, 67 pixels per degree, the 21x21 colour window); the tolerance count.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "pipeline/grader/flip_color.hpp"
#include "pipeline/grader/flip_metric.hpp"
#include "pipeline/grader/ssim_metric.hpp"
#include "pipeline/grader/tolerance_metric.hpp"

namespace pipette::grader {
namespace {

Image noise(uint32_t w, uint32_t h, unsigned seed, float lo = 0.0f, float hi = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(lo, hi);
  Image img(w, h);
  for (size_t i = 0; i < img.pixelCount(); ++i) {
    float v = d(rng);
    img.rgba[i * 4] = img.rgba[i * 4 + 1] = img.rgba[i * 4 + 2] = v;
    img.rgba[i * 4 + 3] = 1.0f;
  }
  return img;
}

TEST(ToleranceMetric, CountsPixelsWithAnyChannelBeyondTheTolerance) {
  Image a(4, 4, {0.5f, 0.5f, 0.5f, 1.0f}), b = a;
  b.set(0, 0, {0.5f + 2.0f / 255.0f, 0.5f, 0.5f, 1.0f});   // two steps: within 2/255
  b.set(1, 0, {0.5f, 0.5f + 3.0f / 255.0f, 0.5f, 1.0f});   // three steps: beyond
  b.set(2, 0, {0.5f, 0.5f, 0.5f, 0.0f});                   // alpha only
  ToleranceResult r = compareWithTolerance(a, b, 2.0f / 255.0f, false);
  EXPECT_EQ(r.differing, 1u);
  EXPECT_DOUBLE_EQ(r.fractionDiffering(), 1.0 / 16.0);
  EXPECT_NEAR(r.maxChannelDifference.at(1, 0), 3.0f / 255.0f, 1e-6);
  EXPECT_EQ(compareWithTolerance(a, b, 2.0f / 255.0f, true).differing, 2u);
  EXPECT_EQ(compareWithTolerance(a, b, 0.0f, false).differing, 2u);
}

TEST(Ssim, IdenticalImagesScoreExactlyOne) {
  Image a = noise(40, 30, 1);
  SsimResult r = computeSsim(a, a);
  EXPECT_DOUBLE_EQ(r.mean, 1.0);
}

// Two flat images: the variances and covariance vanish, so Eq. (13) leaves the luminance
// term (2 mu_x mu_y + C1) / (mu_x^2 + mu_y^2 + C1), C1 = (0.01)^2.
TEST(Ssim, FlatImagesGiveTheLuminanceTermOfEquation13) {
  Image a(32, 32, {0.5f, 0.5f, 0.5f, 1}), b(32, 32, {0.25f, 0.25f, 0.25f, 1});
  const double c1 = 1e-4, mx = 0.2989 * 0.5 + 0.587 * 0.5 + 0.114 * 0.5, my = mx / 2;
  EXPECT_NEAR(computeSsim(a, b).mean, (2 * mx * my + c1) / (mx * mx + my * my + c1), 1e-5);
}

// Against one flat image y, sigma_y = sigma_xy = 0: SSIM = l(x, y) * C2 / (sigma_x^2 + C2).
// The local moments are evaluated here directly as 2D Gaussian-weighted sums (Eqs. 14-16),
// not by the separable passes the metric uses.
TEST(Ssim, MapMatchesTheWindowedStatisticsComputedDirectly) {
  Image x = noise(24, 24, 7, 0.2f, 0.8f), y = noise(24, 24, 8, 0.1f, 0.9f);
  SsimResult r = computeSsim(x, y);
  Plane lx = lumaOf(x), ly = lumaOf(y);
  const double c1 = 1e-4, c2 = 9e-4;
  for (uint32_t py : {5u, 11u, 18u}) {
    for (uint32_t px : {5u, 9u, 18u}) {
      double wsum = 0, mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
      for (int j = -5; j <= 5; ++j)
        for (int i = -5; i <= 5; ++i) {
          double w = std::exp(-(i * i + j * j) / (2 * 1.5 * 1.5));
          double a = lx.at(px + i, py + j), b = ly.at(px + i, py + j);
          wsum += w, mx += w * a, my += w * b, xx += w * a * a, yy += w * b * b, xy += w * a * b;
        }
      mx /= wsum, my /= wsum, xx = xx / wsum - mx * mx, yy = yy / wsum - my * my, xy = xy / wsum - mx * my;
      double expected = (2 * mx * my + c1) * (2 * xy + c2) / ((mx * mx + my * my + c1) * (xx + yy + c2));
      EXPECT_NEAR(r.map.at(px, py), expected, 2e-4) << px << "," << py;
    }
  }
  // The mean is over the 14x14 valid positions only, and SSIM is symmetric in x and y.
  double sum = 0;
  for (uint32_t py = 5; py < 19; ++py)
    for (uint32_t px = 5; px < 19; ++px) sum += r.map.at(px, py);
  EXPECT_NEAR(r.mean, sum / 196.0, 1e-9);
  EXPECT_NEAR(computeSsim(y, x).mean, r.mean, 1e-6);
  EXPECT_LT(r.mean, 0.2);  // independent noise fields share no structure
}

TEST(Flip, DefaultViewingConditionIs67PixelsPerDegree) {
  EXPECT_NEAR(defaultPixelsPerDegree(), 67.02f, 0.01f);
}

// Eq. (6) with b_max = 0.04: r = ceil(3 * sqrt(0.04 / (2 pi^2)) * 67) = 10, a 21x21 window;
// the feature Gaussian's sigma is 0.5 * 0.082 * 67 = 2.75 pixels, so r = 9.
TEST(Flip, FilterRadiiFollowThePixelsPerDegree) {
  EXPECT_EQ(flip::csfRadius(defaultPixelsPerDegree()), 10);
  EXPECT_EQ(flip::featureRadius(defaultPixelsPerDegree()), 9);
  EXPECT_EQ(flip::csfRadius(10.0f), 2);
}

// Section 4.1.3: "c_h,max = 203" (green against blue), "c_max = 41" after the power 0.7.
TEST(Flip, MaximumColourDifferenceIsTheGreenBlueDistance) {
  float cmax = flip::maxColorDifference();
  EXPECT_NEAR(std::pow(cmax, 1.0f / 0.7f), 203.0f, 1.0f);
  EXPECT_NEAR(cmax, 41.0f, 0.5f);
  EXPECT_FLOAT_EQ(flip::remapColorDifference(0.0f), 0.0f);
  EXPECT_NEAR(flip::remapColorDifference(0.4f * cmax), 0.95f, 1e-5);
  EXPECT_NEAR(flip::remapColorDifference(cmax), 1.0f, 1e-5);
}

TEST(Flip, ColourSpacesRoundTripAndWhiteIsNeutral) {
  glm::vec3 white = flip::xyzToLab(flip::linearRgbToXyz({1, 1, 1}));
  EXPECT_NEAR(white.x, 100.0f, 1e-3);
  EXPECT_NEAR(white.y, 0.0f, 1e-3);
  EXPECT_NEAR(white.z, 0.0f, 1e-3);
  glm::vec3 rgb(0.2f, 0.6f, 0.9f);
  glm::vec3 back = flip::xyzToLinearRgb(flip::ycxczToXyz(flip::xyzToYcxcz(flip::linearRgbToXyz(rgb))));
  EXPECT_NEAR(back.r, rgb.r, 1e-5);
  EXPECT_NEAR(back.g, rgb.g, 1e-5);
  EXPECT_NEAR(back.b, rgb.b, 1e-5);
  EXPECT_NEAR(flip::srgbToLinear(0.5f), 0.21404f, 1e-4);
}

// Section 4.3: dE = 1 for the blue/green extreme, 0 for identical images.
TEST(Flip, ExtremesAreZeroAndOne) {
  Image green(24, 24, {0, 1, 0, 1}), blue(24, 24, {0, 0, 1, 1});
  FlipResult r = computeFlip(green, blue);
  EXPECT_NEAR(r.mean, 1.0, 1e-4);
  Image a = noise(24, 24, 3);
  EXPECT_DOUBLE_EQ(computeFlip(a, a).mean, 0.0);
}

// Flat black against flat white: no features, HyAB = 100 lightness units, 100^0.7 = 25.1
// is above the knee p_c c_max = 16.5, so dE = 0.95 + (25.1 - 16.5) / (c_max - 16.5) * 0.05.
TEST(Flip, FlatImagesHaveOnlyTheColourTerm) {
  Image black(20, 20, {0, 0, 0, 1}), white(20, 20, {1, 1, 1, 1});
  float cmax = flip::maxColorDifference(), d = std::pow(100.0f, 0.7f);
  double expected = 0.95 + (d - 0.4 * cmax) / (0.6 * cmax) * 0.05;
  EXPECT_NEAR(computeFlip(black, white).mean, expected, 2e-3);
}

// A vertical edge moved by one pixel: the error sits along the edge and vanishes far away,
// and the feature term makes it larger than the colour term alone would.
TEST(Flip, ErrorOfAShiftedEdgeStaysNearTheEdge) {
  Image a(64, 32, {0.1f, 0.1f, 0.1f, 1}), b = a;
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 64; ++x) {
      if (x >= 32) a.set(x, y, {0.9f, 0.9f, 0.9f, 1});
      if (x >= 33) b.set(x, y, {0.9f, 0.9f, 0.9f, 1});
    }
  FlipResult r = computeFlip(a, b);
  EXPECT_GT(r.errorMap.at(32, 16), 0.3f);
  EXPECT_LT(r.errorMap.at(2, 16), 1e-3f);
  EXPECT_LT(r.errorMap.at(62, 16), 1e-3f);
  EXPECT_GT(r.mean, 0.0);
  EXPECT_LT(r.mean, 0.2);
}

}  // namespace
}  // namespace pipette::grader
