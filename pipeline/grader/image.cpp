// Conversions into and out of the grader's top-row-first float image.
#include "pipeline/grader/image.hpp"

#include <algorithm>

#include "pipeline/framebuffer.hpp"
#include "pipeline/assets/image_io.hpp"

namespace pipette::grader {

Image::Image(uint32_t w, uint32_t h, glm::vec4 fill) : width(w), height(h), rgba(size_t(w) * h * 4) {
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int c = 0; c < 4; ++c) rgba[i * 4 + c] = fill[c];
}

std::vector<uint8_t> Image::toRgba8() const {
  std::vector<uint8_t> out(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) out[i] = pipeline::toUnorm8(rgba[i]);
  return out;
}

Image Image::crop(uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) const {
  x0 = std::min(x0, width), y0 = std::min(y0, height);
  w = std::min(w, width - x0), h = std::min(h, height - y0);
  Image out(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) out.set(x, y, at(x0 + x, y0 + y));
  return out;
}

Image Image::enlarged(uint32_t factor) const {
  factor = std::max(factor, 1u);
  Image out(width * factor, height * factor);
  for (uint32_t y = 0; y < out.height; ++y)
    for (uint32_t x = 0; x < out.width; ++x) out.set(x, y, at(x / factor, y / factor));
  return out;
}

Image imageFromColorTarget(const pipeline::ColorTarget& target) {
  Image out(target.width(), target.height());
  std::vector<uint8_t> bytes = target.readRgba8();  // bottom row first
  for (uint32_t y = 0; y < out.height; ++y) {
    const uint8_t* src = &bytes[size_t(out.height - 1 - y) * out.width * 4];
    float* dst = &out.rgba[size_t(y) * out.width * 4];
    for (size_t i = 0; i < size_t(out.width) * 4; ++i) dst[i] = float(src[i]) / 255.0f;
  }
  return out;
}

Image imageFromPng(const pipeline::PngImage& png) {
  Image out(png.width, png.height);
  float scale = 1.0f / float(png.maxValue());
  for (size_t i = 0; i < out.rgba.size(); ++i) out.rgba[i] = float(png.channels[i]) * scale;
  return out;
}

}  // namespace pipette::grader
