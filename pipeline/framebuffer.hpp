// The render targets of a draw: one or more colour targets (RGBA8 unorm or RGBA32F) and an
// optional float depth buffer, all the same size, stored bottom row first (GL window
// coordinates: pixel (0,0) is the bottom-left). Clears and read-back; no blending here.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec4.hpp>

namespace pipette::pipeline {

enum class ColorFormat : uint8_t { Rgba8Unorm, Rgba32Float };

// Clamp to [0, 1], then round to nearest; NaN (which GL leaves undefined) gives 0 so output
// stays deterministic. Inline: it runs for every channel of every fragment.
inline uint8_t toUnorm8(float value) {
  if (!(value > 0.0f)) return 0;
  if (value >= 1.0f) return 255;
  return uint8_t(value * 255.0f + 0.5f);
}

// One colour attachment. RGBA8 stores bytes, RGBA32F stores floats; both are addressed by
// window coordinates (x right, y up).
class ColorTarget {
 public:
  ColorTarget(uint32_t width, uint32_t height, ColorFormat format);

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  ColorFormat format() const { return format_; }
  bool isUnorm() const { return format_ == ColorFormat::Rgba8Unorm; }

  // Every pixel to `color` (converted as by storePixel).
  void clear(const glm::vec4& color);
  // The stored value as floats: unorm bytes become b/255.
  glm::vec4 loadPixel(uint32_t x, uint32_t y) const;
  // Stores `color`; RGBA8 clamps to [0,1] and rounds to nearest (toUnorm8).
  void storePixel(uint32_t x, uint32_t y, const glm::vec4& color) {
    size_t i = index(x, y);
    if (isUnorm()) {
      for (int c = 0; c < 4; ++c) bytes_[i + c] = toUnorm8(color[c]);
    } else {
      for (int c = 0; c < 4; ++c) floats_[i + c] = color[c];
    }
  }

  // RGBA8 targets: the 4 bytes of pixel (x, y), for the renderer's plain-store fast path.
  uint8_t* rgba8At(uint32_t x, uint32_t y) { return bytes_.data() + index(x, y); }

  // Raw storage, bottom row first, 4 channels a pixel. Only the one matching format() is filled.
  std::span<const uint8_t> bytes() const { return bytes_; }
  std::span<const float> floats() const { return floats_; }
  // The whole target as RGBA8 bytes (floats are converted), bottom row first.
  std::vector<uint8_t> readRgba8() const;

 private:
  size_t index(uint32_t x, uint32_t y) const { return (size_t(y) * width_ + x) * 4; }
  uint32_t width_, height_;
  ColorFormat format_;
  std::vector<uint8_t> bytes_;
  std::vector<float> floats_;
};

// A float depth buffer. Values are window z in [0,1] (GL clamps on write).
class DepthBuffer {
 public:
  DepthBuffer(uint32_t width, uint32_t height);
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  void clear(float depth);
  float load(uint32_t x, uint32_t y) const { return depth_[size_t(y) * width_ + x]; }
  void store(uint32_t x, uint32_t y, float depth) { depth_[size_t(y) * width_ + x] = depth; }
  float* row(uint32_t y) { return depth_.data() + size_t(y) * width_; }
  std::span<const float> values() const { return depth_; }

 private:
  uint32_t width_, height_;
  std::vector<float> depth_;
};

// What to allocate: size, one format per colour target, and whether there is depth.
struct FramebufferDesc {
  uint32_t width = 0, height = 0;
  std::vector<ColorFormat> colorFormats{ColorFormat::Rgba8Unorm};
  bool hasDepth = true;
};

class Framebuffer {
 public:
  explicit Framebuffer(const FramebufferDesc& desc);

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  uint32_t colorTargetCount() const { return uint32_t(colors_.size()); }
  ColorTarget& colorTarget(uint32_t i) { return colors_.at(i); }
  const ColorTarget& colorTarget(uint32_t i) const { return colors_.at(i); }
  bool hasDepth() const { return depth_.has_value(); }
  DepthBuffer& depthBuffer() { return depth_.value(); }
  const DepthBuffer& depthBuffer() const { return depth_.value(); }

  void clearColor(const glm::vec4& color);  // every colour target
  void clearDepth(float depth);             // no-op without a depth buffer

 private:
  uint32_t width_, height_;
  std::vector<ColorTarget> colors_;
  std::optional<DepthBuffer> depth_;
};

// GL's float -> unorm8 conversion: clamp to [0,1], then round to nearest (f*255 + 0.5,
// truncated). NaN becomes 0.

}  // namespace pipette::pipeline
