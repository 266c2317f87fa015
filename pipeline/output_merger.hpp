// The per-fragment operations after shading: the depth test (all eight functions, the write
// mask), blending (every equation and factor, separate RGB and alpha, the constant colour,
// clamping for unorm targets) and the colour write mask, applied to a Framebuffer; and the
// fast path of the common case, plain stores of RGBA8 pixels a quad at a time.
#pragma once
#include <array>
#include <cstdint>
#include <cstring>

#include <glm/vec4.hpp>

#include "pipeline/framebuffer.hpp"
#include "pipeline/quad_simd.hpp"
#include "pipeline/state.hpp"

namespace pipette::pipeline {

// fragment <func> stored, e.g. Less passes when fragment < stored.
bool compareDepth(CompareFunc func, float fragment, float stored);

// The factor (r, g, b, a) that multiplies a term, per GL's table.
glm::vec4 blendFactor(BlendFactor factor, const glm::vec4& src, const glm::vec4& dst, const glm::vec4& constant);

// Blends src over dst: RGB with rgbEquation and the RGB factors, alpha with alphaEquation and
// the alpha factors. With blending disabled the result is src. No clamping here.
glm::vec4 blendColors(const BlendState& state, const glm::vec4& src, const glm::vec4& dst, const glm::vec4& constant);

// Whether colour target `target` takes plain stores: an RGBA8 unorm target with blending off
// and every channel written, where the shader's colour is stored as it is (toUnorm8), a quad
// at a time (packRgba8, then OutputMerger::storeQuadRgba8).
bool takesPlainStores(const DrawState& state, const Framebuffer& framebuffer, uint32_t target);

// RGBA8 pixels of every lane of a float vec4 output stored [component][lane] as float bits (a
// batch's kLanes lanes), as little-endian words whose bytes are R, G, B, A (toUnorm8 per
// channel).
void packRgba8(const uint32_t* output, uint32_t* packed);

class OutputMerger {
 public:
  OutputMerger(const DrawState& state, Framebuffer& framebuffer);

  // The depth test at pixel (x, y) for window z (clamped to [0, 1]). Passes without a depth
  // buffer or with the test disabled; GL then leaves depth untouched. On a pass, writes z
  // when the write mask allows.
  bool testDepth(uint32_t x, uint32_t y, float z);
  // testDepth on the four pixels of the quad at (x, y) (x, y even; lanes as quadLaneX/Y),
  // for the lanes in `mask`; returns the lanes that pass. The lanes are distinct pixels, so
  // testing them together is the same as testing them one after the other.
  [[gnu::always_inline]] uint32_t testDepthQuad(int32_t x, int32_t y, f32x4 z, uint32_t mask);
  // The test alone, without writing (for early depth on a quad before deciding to shade).
  bool wouldPassDepth(uint32_t x, uint32_t y, float z) const;

  // Blends `color` into target `target` at (x, y) and stores the channels the write mask
  // allows. For unorm targets the source, constant and result are clamped to [0, 1] (GL's
  // fixed-point rule) and stored rounded to nearest; float targets take values as they are.
  void writeColor(uint32_t target, uint32_t x, uint32_t y, const glm::vec4& color);
  // Plain stores (takesPlainStores) into target `target` of the quad at (x, y) (x, y even):
  // `pixels` are its four lanes packed by packRgba8, stored for the lanes in `live`.
  [[gnu::always_inline]] void storeQuadRgba8(uint32_t target, int32_t x, int32_t y, const uint32_t* pixels,
                                             uint32_t live);

 private:
  const DrawState& state_;
  Framebuffer& framebuffer_;
  bool depthTested_;  // the test is on and there is a depth buffer
  // The depth values, fetched once (which carries out a recorded clear): the quad test then
  // addresses them directly.
  float* depth_ = nullptr;
  uint32_t depthWidth_ = 0, depthHeight_ = 0;
  // The RGBA8 bytes of each target that takes plain stores, fetched once in the same way.
  std::array<uint8_t*, kMaxColorTargets> plainPixels_{};
};

// Inline: it runs for every quad.
[[gnu::always_inline]] inline uint32_t OutputMerger::testDepthQuad(int32_t x, int32_t y, f32x4 z, uint32_t mask) {
  if (!depthTested_ || !mask) return mask;
  if (uint32_t(x) + 1 >= depthWidth_ || uint32_t(y) + 1 >= depthHeight_) {
    // The quad hangs over the top or right edge: its outside lanes have no pixel to read.
    uint32_t pass = 0;
    for (uint32_t l = 0; l < 4; ++l)
      if ((mask >> l) & 1u && testDepth(uint32_t(x) + (l & 1u), uint32_t(y) + (l >> 1), z[l])) pass |= 1u << l;
    return pass;
  }
  // std::clamp(z, 0, 1) lane-wise; like it, a NaN stays NaN (and then fails every test but
  // NotEqual and Always, as the scalar comparison does).
  z = z < splat(0.0f) ? splat(0.0f) : z;
  z = splat(1.0f) < z ? splat(1.0f) : z;
  float* row0 = depth_ + size_t(y) * depthWidth_ + x;
  float* row1 = row0 + depthWidth_;
  const f32x4 stored = f32x4(loadQuadRows(row0, row1));  // lanes 0, 1: row y; lanes 2, 3: row y + 1
  i32x4 pass;
  switch (state_.depth.func) {
    case CompareFunc::Never: pass = i32x4{0, 0, 0, 0}; break;
    case CompareFunc::Less: pass = z < stored; break;
    case CompareFunc::Equal: pass = z == stored; break;
    case CompareFunc::LessEqual: pass = z <= stored; break;
    case CompareFunc::Greater: pass = z > stored; break;
    case CompareFunc::NotEqual: pass = z != stored; break;
    case CompareFunc::GreaterEqual: pass = z >= stored; break;
    default: pass = i32x4{-1, -1, -1, -1}; break;
  }
  pass &= (i32x4{1, 2, 4, 8} & int32_t(mask)) != 0;
  const uint32_t passed = laneBits(pass);
  if (state_.depth.writeMask) {  // rewrite both rows, failed lanes with their value: no branch on `passed`
    storeQuadRows(row0, row1, u32x4(pass ? z : stored));
  }
  return passed;
}

[[gnu::always_inline]] inline void OutputMerger::storeQuadRgba8(uint32_t target, int32_t x, int32_t y,
                                                              const uint32_t* pixels, uint32_t live) {
  const uint32_t width = framebuffer_.width();
  uint8_t* const bytes = plainPixels_[target];
  if (uint32_t(x) + 1 < width && uint32_t(y) + 1 < framebuffer_.height()) {
    // Two rows of two adjacent pixels, the live lanes over what is there: no branch on the
    // coverage, which edge quads would mispredict.
    uint8_t* row0 = bytes + (size_t(y) * width + uint32_t(x)) * 4;
    uint8_t* row1 = row0 + size_t(width) * 4;
    u32x4 fresh;
    std::memcpy(&fresh, pixels, sizeof fresh);
    const i32x4 keep = (i32x4{1, 2, 4, 8} & int32_t(live)) != 0;
    storeQuadRows(row0, row1, keep ? fresh : loadQuadRows(row0, row1));
    return;
  }
  // The quad hangs over the top or right edge: only its live lanes have pixels.
  for (uint32_t l = 0; l < 4; ++l)
    if ((live >> l) & 1u)
      std::memcpy(bytes + ((size_t(y) + (l >> 1)) * width + uint32_t(x) + (l & 1u)) * 4, pixels + l, 4);
}

}  // namespace pipette::pipeline
