// Colour targets, depth buffer and the framebuffer that groups them: storage, clears,
// per-pixel load/store with the unorm8 conversion.
#include "pipeline/framebuffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pipette::pipeline {


ColorTarget::ColorTarget(uint32_t width, uint32_t height, ColorFormat format)
    : width_(width), height_(height), format_(format) {
  size_t n = size_t(width) * height * 4;
  if (isUnorm())
    bytes_.assign(n, 0);
  else
    floats_.assign(n, 0.0f);
}

void ColorTarget::clearRect(const glm::vec4& color, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
  resolve();  // an older recorded clear first: this one covers only the rectangle
  fillRect(color, x0, y0, x1, y1);
}

void ColorTarget::fillRect(const glm::vec4& color, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) const {
  if (isUnorm()) {
    const uint8_t c[4] = {toUnorm8(color.r), toUnorm8(color.g), toUnorm8(color.b), toUnorm8(color.a)};
    uint32_t pixel;  // the four bytes as one word: the loop becomes wide stores
    std::memcpy(&pixel, c, 4);
    for (uint32_t y = y0; y <= y1; ++y) {
      uint8_t* out = bytes_.data() + index(x0, y);
      for (uint32_t x = x0; x <= x1; ++x, out += 4) std::memcpy(out, &pixel, 4);
    }
  } else {
    for (uint32_t y = y0; y <= y1; ++y) {
      float* out = floats_.data() + index(x0, y);
      for (uint32_t x = x0; x <= x1; ++x, out += 4)
        for (int c = 0; c < 4; ++c) out[c] = color[c];
    }
  }
}

void ColorTarget::resolvePending() const {
  const glm::vec4 color = *pendingClear_;
  pendingClear_.reset();
  if (width_ && height_) fillRect(color, 0, 0, width_ - 1, height_ - 1);
}

glm::vec4 ColorTarget::loadPixel(uint32_t x, uint32_t y) const {
  resolve();
  size_t i = index(x, y);
  if (isUnorm())
    return glm::vec4(bytes_[i], bytes_[i + 1], bytes_[i + 2], bytes_[i + 3]) / 255.0f;
  return glm::vec4(floats_[i], floats_[i + 1], floats_[i + 2], floats_[i + 3]);
}

std::vector<uint8_t> ColorTarget::readRgba8() const {
  resolve();
  if (isUnorm()) return std::vector<uint8_t>(bytes_.begin(), bytes_.end());
  std::vector<uint8_t> out(floats_.size());
  std::transform(floats_.begin(), floats_.end(), out.begin(), toUnorm8);
  return out;
}

DepthBuffer::DepthBuffer(uint32_t width, uint32_t height)
    : width_(width), height_(height), depth_(size_t(width) * height, 1.0f) {}

void DepthBuffer::clearRect(float depth, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
  resolve();
  for (uint32_t y = y0; y <= y1; ++y) std::fill_n(depth_.data() + size_t(y) * width_ + x0, x1 - x0 + 1, depth);
}

Framebuffer::Framebuffer(const FramebufferDesc& desc) : width_(desc.width), height_(desc.height) {
  for (ColorFormat f : desc.colorFormats) colors_.emplace_back(width_, height_, f);
  if (desc.hasDepth) depth_.emplace(width_, height_);
}

void Framebuffer::clearColor(const glm::vec4& color) {
  for (ColorTarget& t : colors_) t.clear(color);
}

void Framebuffer::clearDepth(float depth) {
  if (depth_) depth_->clear(depth);
}

}  // namespace pipette::pipeline
