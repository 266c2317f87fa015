// The render targets of a draw: one or more colour targets (RGBA8 unorm or RGBA32F) and an
// optional float depth buffer, all the same size, stored bottom row first (GL window
// coordinates: pixel (0,0) is the bottom-left). Clears and read-back; no blending here.
//
// A clear is deferred: it is recorded, and carried out by the first access to the storage.
// The renderer takes a recorded clear instead (takePendingClear) and carries it out tile by
// tile on its worker threads, just before each tile is shaded, so the 8 MB of a 1024x1024
// frame are written once, in cache, in parallel, rather than in a serial pass first.
#pragma once
#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "interpreter/cache_line_vector.hpp"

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

  // Every pixel to `color` (converted as by storePixel), deferred (see above).
  void clear(const glm::vec4& color) { pendingClear_ = color; }
  // The recorded clear, now the caller's to carry out over every pixel (clearRect), if any.
  std::optional<glm::vec4> takePendingClear() { return std::exchange(pendingClear_, std::nullopt); }
  // Pixels x0..x1, y0..y1 (inclusive) to `color`, now.
  void clearRect(const glm::vec4& color, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1);
  // The stored value as floats: unorm bytes become b/255.
  glm::vec4 loadPixel(uint32_t x, uint32_t y) const;
  // Stores `color`; RGBA8 clamps to [0,1] and rounds to nearest (toUnorm8).
  void storePixel(uint32_t x, uint32_t y, const glm::vec4& color) {
    resolve();
    size_t i = index(x, y);
    if (isUnorm()) {
      for (int c = 0; c < 4; ++c) bytes_[i + c] = toUnorm8(color[c]);
    } else {
      for (int c = 0; c < 4; ++c) floats_[i + c] = color[c];
    }
  }

  // RGBA8 targets: the 4 bytes of pixel (x, y), for the renderer's plain-store fast path.
  uint8_t* rgba8At(uint32_t x, uint32_t y) {
    resolve();
    return bytes_.data() + index(x, y);
  }

  // Raw storage, bottom row first, 4 channels a pixel. Only the one matching format() is filled.
  std::span<const uint8_t> bytes() const {
    resolve();
    return bytes_;
  }
  std::span<const float> floats() const {
    resolve();
    return floats_;
  }
  // The whole target as RGBA8 bytes (floats are converted), bottom row first.
  std::vector<uint8_t> readRgba8() const;

 private:
  size_t index(uint32_t x, uint32_t y) const { return (size_t(y) * width_ + x) * 4; }
  // Carries out a recorded clear before the storage is touched. Const: reading a cleared
  // target is a read, even when the clear happens then.
  void resolve() const {
    if (pendingClear_) resolvePending();
  }
  void resolvePending() const;
  void fillRect(const glm::vec4& color, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) const;
  uint32_t width_, height_;
  ColorFormat format_;
  // Aligned to cache lines: with rows a multiple of 64 bytes long (16 RGBA8 pixels), each
  // tile's rows then start on a line of their own, and workers shading neighbouring tiles
  // never write the same line (16-byte heap alignment made every tile edge a shared line).
  mutable interp::CacheLineVector<uint8_t> bytes_;
  mutable interp::CacheLineVector<float> floats_;
  mutable std::optional<glm::vec4> pendingClear_;
};

// A float depth buffer. Values are window z in [0,1] (GL clamps on write).
class DepthBuffer {
 public:
  DepthBuffer(uint32_t width, uint32_t height);
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  // Every value to `depth` clamped to [0, 1], deferred (see above).
  void clear(float depth) { pendingClear_ = std::clamp(depth, 0.0f, 1.0f); }
  std::optional<float> takePendingClear() { return std::exchange(pendingClear_, std::nullopt); }
  void clearRect(float depth, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1);
  float load(uint32_t x, uint32_t y) const {
    resolve();
    return depth_[size_t(y) * width_ + x];
  }
  void store(uint32_t x, uint32_t y, float depth) {
    resolve();
    depth_[size_t(y) * width_ + x] = depth;
  }
  float* row(uint32_t y) {
    resolve();
    return depth_.data() + size_t(y) * width_;
  }
  std::span<const float> values() const {
    resolve();
    return depth_;
  }

 private:
  void resolve() const {
    if (pendingClear_) {
      std::fill(depth_.begin(), depth_.end(), *pendingClear_);
      pendingClear_.reset();
    }
  }
  uint32_t width_, height_;
  mutable interp::CacheLineVector<float> depth_;  // aligned: see ColorTarget::bytes_
  mutable std::optional<float> pendingClear_;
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

}  // namespace pipette::pipeline
