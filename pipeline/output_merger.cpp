// Depth test, blending and write masks. GL's blend equations, per channel, with s the source
// (shader output), d the destination (framebuffer) and S, D their factors:
//   ADD  s*S + d*D   SUBTRACT  s*S - d*D   REVERSE_SUBTRACT  d*D - s*S   MIN/MAX  min/max(s, d)
// (MIN and MAX ignore the factors).
#include "pipeline/output_merger.hpp"

#include <algorithm>
#include <bit>

#include <glm/common.hpp>

#include "interpreter/lanes.hpp"

namespace pipette::pipeline {
namespace {

float applyEquation(BlendEquation eq, float s, float sf, float d, float df) {
  switch (eq) {
    case BlendEquation::Add: return s * sf + d * df;
    case BlendEquation::Subtract: return s * sf - d * df;
    case BlendEquation::ReverseSubtract: return d * df - s * sf;
    case BlendEquation::Min: return std::min(s, d);
    case BlendEquation::Max: return std::max(s, d);
  }
  return s;
}

glm::vec4 clamp01(const glm::vec4& v) { return glm::clamp(v, glm::vec4(0.0f), glm::vec4(1.0f)); }

}  // namespace

bool compareDepth(CompareFunc func, float fragment, float stored) {
  switch (func) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return fragment < stored;
    case CompareFunc::Equal: return fragment == stored;
    case CompareFunc::LessEqual: return fragment <= stored;
    case CompareFunc::Greater: return fragment > stored;
    case CompareFunc::NotEqual: return fragment != stored;
    case CompareFunc::GreaterEqual: return fragment >= stored;
    case CompareFunc::Always: return true;
  }
  return false;
}

glm::vec4 blendFactor(BlendFactor factor, const glm::vec4& src, const glm::vec4& dst, const glm::vec4& constant) {
  switch (factor) {
    case BlendFactor::Zero: return glm::vec4(0.0f);
    case BlendFactor::One: return glm::vec4(1.0f);
    case BlendFactor::SrcColor: return src;
    case BlendFactor::OneMinusSrcColor: return 1.0f - src;
    case BlendFactor::DstColor: return dst;
    case BlendFactor::OneMinusDstColor: return 1.0f - dst;
    case BlendFactor::SrcAlpha: return glm::vec4(src.a);
    case BlendFactor::OneMinusSrcAlpha: return glm::vec4(1.0f - src.a);
    case BlendFactor::DstAlpha: return glm::vec4(dst.a);
    case BlendFactor::OneMinusDstAlpha: return glm::vec4(1.0f - dst.a);
    case BlendFactor::ConstantColor: return constant;
    case BlendFactor::OneMinusConstantColor: return 1.0f - constant;
    case BlendFactor::ConstantAlpha: return glm::vec4(constant.a);
    case BlendFactor::OneMinusConstantAlpha: return glm::vec4(1.0f - constant.a);
    case BlendFactor::SrcAlphaSaturate: {
      float f = std::min(src.a, 1.0f - dst.a);
      return glm::vec4(f, f, f, 1.0f);
    }
  }
  return glm::vec4(1.0f);
}

glm::vec4 blendColors(const BlendState& state, const glm::vec4& src, const glm::vec4& dst, const glm::vec4& constant) {
  if (!state.enable) return src;
  glm::vec4 srcRgb = blendFactor(state.srcRgb, src, dst, constant);
  glm::vec4 dstRgb = blendFactor(state.dstRgb, src, dst, constant);
  float srcA = blendFactor(state.srcAlpha, src, dst, constant).a;
  float dstA = blendFactor(state.dstAlpha, src, dst, constant).a;
  glm::vec4 out;
  for (int c = 0; c < 3; ++c) out[c] = applyEquation(state.rgbEquation, src[c], srcRgb[c], dst[c], dstRgb[c]);
  out.a = applyEquation(state.alphaEquation, src.a, srcA, dst.a, dstA);
  return out;
}

bool takesPlainStores(const DrawState& state, const Framebuffer& framebuffer, uint32_t target) {
  if (target >= framebuffer.colorTargetCount() || target >= kMaxColorTargets) return false;
  const ColorTargetState& ts = state.targets[target];
  return !ts.blend.enable && ts.writeMask == kColorWriteAll && framebuffer.colorTarget(target).isUnorm();
}

void packRgba8(const uint32_t* output, uint32_t* packed) {
  static_assert(std::endian::native == std::endian::little, "RGBA8 words are stored as bytes R, G, B, A");
  for (size_t lane = 0; lane < interp::kLanes; lane += laneCount<f32xWide>) {
    u32xWide pixels{};
    for (uint32_t ch = 0; ch < 4; ++ch) {
      const f32xWide v = loadAs<f32xWide>(output + ch * interp::kLanes + lane);
      pixels |= u32xWide(toUnorm8Lanes<f32xWide, i32xWide>(v)) << (8u * ch);
    }
    storeAs(packed + lane, pixels);
  }
}

OutputMerger::OutputMerger(const DrawState& state, Framebuffer& framebuffer)
    : state_(state), framebuffer_(framebuffer), depthTested_(state.depth.testEnable && framebuffer.hasDepth()) {
  if (depthTested_) {
    DepthBuffer& buffer = framebuffer.depthBuffer();
    depth_ = buffer.row(0);
    depthWidth_ = buffer.width();
    depthHeight_ = buffer.height();
  }
  for (uint32_t t = 0; t < framebuffer.colorTargetCount() && t < kMaxColorTargets; ++t)
    if (takesPlainStores(state, framebuffer, t)) plainPixels_[t] = framebuffer.colorTarget(t).rgba8At(0, 0);
}

bool OutputMerger::wouldPassDepth(uint32_t x, uint32_t y, float z) const {
  if (!state_.depth.testEnable || !framebuffer_.hasDepth()) return true;
  return compareDepth(state_.depth.func, std::clamp(z, 0.0f, 1.0f), framebuffer_.depthBuffer().load(x, y));
}

bool OutputMerger::testDepth(uint32_t x, uint32_t y, float z) {
  if (!state_.depth.testEnable || !framebuffer_.hasDepth()) return true;
  z = std::clamp(z, 0.0f, 1.0f);
  if (!compareDepth(state_.depth.func, z, framebuffer_.depthBuffer().load(x, y))) return false;
  if (state_.depth.writeMask) framebuffer_.depthBuffer().store(x, y, z);
  return true;
}

void OutputMerger::writeColor(uint32_t target, uint32_t x, uint32_t y, const glm::vec4& color) {
  if (target >= framebuffer_.colorTargetCount() || target >= kMaxColorTargets) return;
  const ColorTargetState& ts = state_.targets[target];
  if (ts.writeMask == 0) return;
  ColorTarget& t = framebuffer_.colorTarget(target);
  if (!ts.blend.enable && ts.writeMask == kColorWriteAll) {  // the common case: a plain store
    t.storePixel(x, y, color);  // unorm stores saturate (toUnorm8)
    return;
  }
  glm::vec4 dst = t.loadPixel(x, y);
  glm::vec4 result;
  if (t.isUnorm())
    result = clamp01(blendColors(ts.blend, clamp01(color), dst, clamp01(state_.blendConstant)));
  else
    result = blendColors(ts.blend, color, dst, state_.blendConstant);
  for (int c = 0; c < 4; ++c)
    if (!((ts.writeMask >> c) & 1u)) result[c] = dst[c];  // dst round-trips exactly
  t.storePixel(x, y, result);
}

}  // namespace pipette::pipeline
