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

void ColorTarget::clear(const glm::vec4& color) {
  if (isUnorm()) {
    const uint8_t c[4] = {toUnorm8(color.r), toUnorm8(color.g), toUnorm8(color.b), toUnorm8(color.a)};
    uint32_t pixel;  // the four bytes as one word: the loop becomes wide stores
    std::memcpy(&pixel, c, 4);
    uint8_t* out = bytes_.data();
    for (size_t i = 0; i < bytes_.size(); i += 4) std::memcpy(out + i, &pixel, 4);
  } else {
    for (size_t i = 0; i < floats_.size(); i += 4)
      for (int c = 0; c < 4; ++c) floats_[i + c] = color[c];
  }
}

glm::vec4 ColorTarget::loadPixel(uint32_t x, uint32_t y) const {
  size_t i = index(x, y);
  if (isUnorm())
    return glm::vec4(bytes_[i], bytes_[i + 1], bytes_[i + 2], bytes_[i + 3]) / 255.0f;
  return glm::vec4(floats_[i], floats_[i + 1], floats_[i + 2], floats_[i + 3]);
}

std::vector<uint8_t> ColorTarget::readRgba8() const {
  if (isUnorm()) return bytes_;
  std::vector<uint8_t> out(floats_.size());
  std::transform(floats_.begin(), floats_.end(), out.begin(), toUnorm8);
  return out;
}

DepthBuffer::DepthBuffer(uint32_t width, uint32_t height)
    : width_(width), height_(height), depth_(size_t(width) * height, 1.0f) {}

void DepthBuffer::clear(float depth) { std::fill(depth_.begin(), depth_.end(), std::clamp(depth, 0.0f, 1.0f)); }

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
