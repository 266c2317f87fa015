// PNG files in and out, through libpng: writing a colour target (or raw RGBA8) with GL's
// bottom-left origin at the bottom of the image, writing a depth buffer as a viewable grey
// image, and reading any PNG (8 or 16 bits, any colour type) expanded to RGBA.
#pragma once
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/framebuffer.hpp"

namespace pipette::pipeline {

// Every failure; what() names the file: "out.png: cannot open for writing (No such file ...)".
class ImageIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A decoded PNG: RGBA, 4 channels a pixel, TOP row first (file order). 8-bit files hold
// 0..255 and 16-bit files 0..65535 in `channels`; maxValue() tells which.
struct PngImage {
  uint32_t width = 0, height = 0;
  uint32_t bitDepth = 8;  // 8 or 16
  std::vector<uint16_t> channels;
  uint32_t maxValue() const { return bitDepth == 16 ? 65535u : 255u; }
  // Channel c of the pixel at column x, row `row` from the top, normalised to [0,1].
  float normalized(uint32_t x, uint32_t row, uint32_t c) const {
    return float(channels[(size_t(row) * width + x) * 4 + c]) / float(maxValue());
  }
};

// Writes RGBA8 pixels given BOTTOM row first (as a ColorTarget stores them).
void writePngRgba8(const std::string& path, uint32_t width, uint32_t height,
                   std::span<const uint8_t> rgbaBottomUp);
// Writes a colour target (float targets are converted with toUnorm8).
void writePng(const std::string& path, const ColorTarget& target);
// Writes depth as 8-bit grey: pixels still at `backgroundDepth` (the clear value) are black;
// the others are stretched over the range they span, nearest 255 and farthest 48, so that
// perspective depth bunched near 1 is still readable.
void writeDepthPng(const std::string& path, const DepthBuffer& depth, float backgroundDepth);
// The grey levels writeDepthPng writes, bottom row first (for tests and the grader).
std::vector<uint8_t> depthToGrey(const DepthBuffer& depth, float backgroundDepth);

PngImage readPng(const std::string& path);

}  // namespace pipette::pipeline
