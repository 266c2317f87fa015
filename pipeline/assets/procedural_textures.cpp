// The procedural images, texel by texel. Quantized values are round(v * 255) / 255, what an
// RGBA8 texture holds, so sampling them gives the same numbers llvmpipe does.
#include "pipeline/assets/procedural_textures.hpp"

#include <algorithm>
#include <cmath>

namespace pipette::pipeline {

namespace {

float unorm8(float v) { return std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f; }

TextureLevel blankLevel(int32_t w, int32_t h) { return TextureLevel{w, h, 1, std::vector<float>(size_t(w) * h * 4, 0.0f)}; }

void store(TextureLevel& l, int32_t x, int32_t y, const glm::vec4& c, bool quantize) {
  float* t = l.texels.data() + (size_t(y) * l.width + x) * 4;
  for (int i = 0; i < 4; ++i) t[i] = quantize ? unorm8(c[i]) : c[i];
}

}  // namespace

TextureLevel makeRgbwImage(int32_t w, int32_t h, bool quantize) {
  const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1), blue(0, 0, 1, 1), white(1, 1, 1, 1);
  TextureLevel l = blankLevel(w, h);
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x)
      store(l, x, y, x < w / 2 && y < h / 2 ? red : y < h / 2 ? green : x < w / 2 ? blue : white, quantize);
  return l;
}

TextureLevel makeCheckerboardImage(int32_t w, int32_t h, int32_t tw, int32_t th, const glm::vec4& black,
                                   const glm::vec4& white, bool quantize) {
  TextureLevel l = blankLevel(w, h);
  tw = std::max(1, tw), th = std::max(1, th);
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) store(l, x, y, ((x / tw) & 1) == ((y / th) & 1) ? black : white, quantize);
  return l;
}

TextureLevel makeUvGradientImage(int32_t w, int32_t h) {
  TextureLevel l = blankLevel(w, h);
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) store(l, x, y, {(x + 0.5f) / float(w), (y + 0.5f) / float(h), 0.0f, 1.0f}, true);
  return l;
}

std::optional<TextureLevel> makeNamedImage(const std::string& name) {
  if (name == "checkerboard") return makeCheckerboardImage(64, 64, 8, 8, {0, 0, 0, 1}, {1, 1, 1, 1});
  if (name == "rgbw") return makeRgbwImage(64, 64);
  if (name == "uv") return makeUvGradientImage(64, 64);
  return std::nullopt;
}

bool isNamedImage(const std::string& name) { return name == "checkerboard" || name == "rgbw" || name == "uv"; }

}  // namespace pipette::pipeline
