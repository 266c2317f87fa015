// The grader's picture: RGBA in [0,1], top row first (the order of a PNG file and of a
// screen), converted from what the renderer writes (bottom row first) or from a PNG. Every
// metric, the difference images and the report work on this one type.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace pipette::pipeline {
class ColorTarget;
struct PngImage;
}  // namespace pipette::pipeline

namespace pipette::grader {

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;  // 4 floats a pixel, row y = 0 at the top

  Image() = default;
  Image(uint32_t w, uint32_t h, glm::vec4 fill = glm::vec4(0.0f));

  bool empty() const { return width == 0 || height == 0; }
  size_t pixelCount() const { return size_t(width) * height; }
  glm::vec4 at(uint32_t x, uint32_t y) const {
    const float* p = &rgba[(size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  void set(uint32_t x, uint32_t y, glm::vec4 c) {
    float* p = &rgba[(size_t(y) * width + x) * 4];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
  }
  // 8-bit RGBA, top row first (rounded to nearest, clamped to [0,1]).
  std::vector<uint8_t> toRgba8() const;
  // The rectangle x0..x0+w-1, y0..y0+h-1 (clipped to the image).
  Image crop(uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) const;
  // Each pixel repeated `factor` times in both directions (so a small crop stays visible).
  Image enlarged(uint32_t factor) const;
};

// A colour target as the grader sees it (rows flipped to top-first, bytes b/255).
Image imageFromColorTarget(const pipeline::ColorTarget& target);
// A decoded PNG, normalised to [0,1] whatever its bit depth.
Image imageFromPng(const pipeline::PngImage& png);

}  // namespace pipette::grader
