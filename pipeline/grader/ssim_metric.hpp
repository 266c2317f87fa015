// SSIM, the structural similarity index of Wang, Bovik, Sheikh and Simoncelli, "Image
// Quality Assessment: From Error Visibility to Structural Similarity", IEEE TIP 13(4), 2004.
// Computed on luma, with the paper's parameters: an 11x11 circular-symmetric Gaussian window
// of sigma 1.5 (normalised to unit sum), K1 = 0.01, K2 = 0.03, dynamic range L = 1.
#pragma once
#include "pipeline/grader/image.hpp"
#include "pipeline/grader/plane.hpp"

namespace pipette::grader {

struct SsimResult {
  double mean = 1.0;  // MSSIM, Eq. (17): the mean of the map over every full window
  // SSIM at each pixel whose 11x11 window lies inside the image (the paper's and its
  // reference code's "valid" region); other pixels hold 1. Full image size, top row first.
  Plane map;
};

// The luma the paper's reference code uses for colour input (rgb2gray: ITU-R BT.601).
Plane lumaOf(const Image& image);

// Both planes the same size. Images under 11 pixels in a direction are compared as one
// window covering the whole image (the reference code refuses them).
SsimResult computeSsim(const Plane& x, const Plane& y);
SsimResult computeSsim(const Image& expected, const Image& actual);

}  // namespace pipette::grader
