// The per-fragment operations after shading: the depth test (all eight functions, the write
// mask), blending (every equation and factor, separate RGB and alpha, the constant colour,
// clamping for unorm targets) and the colour write mask, applied to a Framebuffer.
#pragma once
#include <cstdint>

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
  uint32_t testDepthQuad(int32_t x, int32_t y, f32x4 z, uint32_t mask);
  // The test alone, without writing (for early depth on a quad before deciding to shade).
  bool wouldPassDepth(uint32_t x, uint32_t y, float z) const;

  // Blends `color` into target `target` at (x, y) and stores the channels the write mask
  // allows. For unorm targets the source, constant and result are clamped to [0, 1] (GL's
  // fixed-point rule) and stored rounded to nearest; float targets take values as they are.
  void writeColor(uint32_t target, uint32_t x, uint32_t y, const glm::vec4& color);

 private:
  const DrawState& state_;
  Framebuffer& framebuffer_;
  bool depthTested_;  // the test is on and there is a depth buffer
};

}  // namespace pipette::pipeline
