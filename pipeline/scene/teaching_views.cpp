// Overdraw colours and legend, and edge extraction. The heat ramp steps one colour per count
// so a student can read "this pixel was shaded three times" off the legend exactly, instead
// of guessing from a smooth gradient.
#include "pipeline/scene/teaching_views.hpp"

#include <algorithm>
#include <unordered_set>

#include "pipeline/scene/label_font.hpp"

namespace pipette::pipeline {

glm::vec4 overdrawColor(uint32_t count) {
  static const glm::vec4 kRamp[kOverdrawScale + 1] = {
      {0.00f, 0.00f, 0.00f, 1}, {0.10f, 0.20f, 0.65f, 1}, {0.00f, 0.60f, 0.80f, 1},
      {0.15f, 0.75f, 0.25f, 1}, {0.95f, 0.85f, 0.10f, 1}, {1.00f, 0.55f, 0.00f, 1},
      {0.90f, 0.15f, 0.10f, 1}, {0.80f, 0.10f, 0.60f, 1}, {1.00f, 1.00f, 1.00f, 1},
  };
  return kRamp[std::min(count, kOverdrawScale)];
}

namespace {

void fillRect(ColorTarget& t, uint32_t x0, uint32_t row0, uint32_t w, uint32_t h, const glm::vec4& c) {
  for (uint32_t row = row0; row < std::min(row0 + h, t.height()); ++row)
    for (uint32_t x = x0; x < std::min(x0 + w, t.width()); ++x) t.storePixel(x, t.height() - 1 - row, c);
}

// The strip under the map: one swatch per count, numbered, then the maximum.
void drawLegend(ColorTarget& t, uint32_t top, uint32_t maxCount) {
  uint32_t scale = t.width() >= 480 ? 2 : 1;
  uint32_t pad = 4 * scale, swatch = labelHeight(scale) + 2 * pad;
  fillRect(t, 0, top, t.width(), t.height() - top, {0.15f, 0.15f, 0.17f, 1});
  std::string title = "FRAGMENTS SHADED PER PIXEL";
  drawLabel(t, int32_t(pad), int32_t(top + pad), title, scale, {1, 1, 1, 1}, false);
  uint32_t x = pad, row = top + 2 * pad + labelHeight(scale);
  for (uint32_t n = 0; n <= kOverdrawScale; ++n) {
    std::string text = std::to_string(n) + (n == kOverdrawScale ? "+" : "");
    uint32_t w = std::max(swatch, labelWidth(text, scale) + 2 * pad);
    fillRect(t, x, row, w, swatch, overdrawColor(n));
    glm::vec4 ink = (n >= 3 && n <= 5) || n == kOverdrawScale ? glm::vec4(0, 0, 0, 1) : glm::vec4(1, 1, 1, 1);
    drawLabel(t, int32_t(x + (w - labelWidth(text, scale)) / 2), int32_t(row + pad), text, scale, ink, false);
    x += w + scale;
  }
  drawLabel(t, int32_t(x + 2 * pad), int32_t(row + pad), "MAX " + std::to_string(maxCount), scale, {1, 1, 1, 1}, false);
}

}  // namespace

ColorTarget overdrawImage(const std::vector<uint32_t>& counts, uint32_t width, uint32_t height) {
  uint32_t scale = width >= 480 ? 2 : 1;
  uint32_t legend = 3 * (4 * scale) + 2 * labelHeight(scale) + 2 * (4 * scale) + 2;
  ColorTarget image(width, height + legend, ColorFormat::Rgba8Unorm);
  uint32_t maxCount = 0;
  // The map keeps its rows: GL row y of the render is row y of the image's top part, which
  // sits `legend` rows above the bottom of the taller image.
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      uint32_t n = counts[size_t(y) * width + x];
      maxCount = std::max(maxCount, n);
      image.storePixel(x, y + legend, overdrawColor(n));
    }
  drawLegend(image, height, maxCount);
  return image;
}

std::vector<uint32_t> triangleEdges(const std::vector<uint32_t>& indices) {
  std::unordered_set<uint64_t> seen;
  std::vector<uint32_t> lines;
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      uint32_t a = indices[t + e], b = indices[t + (e + 1) % 3];
      if (a > b) std::swap(a, b);
      if (a == b || !seen.insert(uint64_t(a) << 32 | b).second) continue;
      lines.push_back(a);
      lines.push_back(b);
    }
  return lines;
}

}  // namespace pipette::pipeline
