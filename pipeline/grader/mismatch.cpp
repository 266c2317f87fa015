// Mismatch regions, worst pixels, heat images and crops. The images are top row first; the
// coordinates handed to students are GL's (bottom-left origin) like gl_FragCoord and the
// probes, so `y_gl = height - 1 - row`.
#include "pipeline/grader/mismatch.hpp"

#include <algorithm>
#include <numeric>

namespace pipette::grader {

std::optional<MismatchRegion> findMismatch(const Plane& diff, float tolerance) {
  MismatchRegion r;
  r.total = diff.values.size();
  uint32_t minX = UINT32_MAX, minRow = UINT32_MAX, maxX = 0, maxRow = 0;
  const float limit = tolerance + 0.5f / 255.0f;
  for (uint32_t row = 0; row < diff.height; ++row)
    for (uint32_t x = 0; x < diff.width; ++x) {
      if (!(diff.at(x, row) > limit)) continue;
      ++r.pixels;
      minX = std::min(minX, x), maxX = std::max(maxX, x), minRow = std::min(minRow, row), maxRow = std::max(maxRow, row);
    }
  if (r.pixels == 0) return std::nullopt;
  r.left = minX, r.right = maxX;
  r.bottom = diff.height - 1 - maxRow, r.top = diff.height - 1 - minRow;
  return r;
}

std::vector<PixelSample> worstPixels(const Image& expected, const Image& actual, const Plane& diff, size_t count,
                                     uint32_t spacing) {
  std::vector<uint32_t> order(diff.values.size());
  std::iota(order.begin(), order.end(), 0u);
  // Worst first; equal differences in reading order from the bottom-left (GL's first pixel).
  auto glIndex = [&](uint32_t i) { return uint64_t(diff.height - 1 - i / diff.width) * diff.width + i % diff.width; };
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    if (diff.values[a] != diff.values[b]) return diff.values[a] > diff.values[b];
    return glIndex(a) < glIndex(b);
  });
  std::vector<PixelSample> out;
  for (uint32_t i : order) {
    if (out.size() == count || !(diff.values[i] > 0.0f)) break;
    uint32_t x = i % diff.width, row = i / diff.width;
    PixelSample s{x, diff.height - 1 - row, expected.at(x, row), actual.at(x, row)};
    bool near = std::any_of(out.begin(), out.end(), [&](const PixelSample& o) {
      return std::max(o.x > s.x ? o.x - s.x : s.x - o.x, o.y > s.y ? o.y - s.y : s.y - o.y) < spacing;
    });
    if (!near) out.push_back(s);
  }
  return out;
}

Image heatImage(const Plane& error, float full) {
  Image out(error.width, error.height);
  for (size_t i = 0; i < error.values.size(); ++i) {
    float t = std::clamp(error.values[i] / full, 0.0f, 1.0f);
    // Three segments: black to red, red to yellow, yellow to white.
    glm::vec4 c(std::min(1.0f, 3 * t), std::clamp(3 * t - 1, 0.0f, 1.0f), std::clamp(3 * t - 2, 0.0f, 1.0f), 1.0f);
    for (int k = 0; k < 4; ++k) out.rgba[i * 4 + k] = c[k];
  }
  return out;
}

Image cropPair(const Image& expected, const Image& actual, const PixelSample& at, uint32_t size, uint32_t zoom) {
  size = std::min({size, expected.width, expected.height});
  uint32_t row = expected.height - 1 - at.y;
  uint32_t x0 = std::min(at.x > size / 2 ? at.x - size / 2 : 0u, expected.width - size);
  uint32_t y0 = std::min(row > size / 2 ? row - size / 2 : 0u, expected.height - size);
  Image a = expected.crop(x0, y0, size, size).enlarged(zoom), b = actual.crop(x0, y0, size, size).enlarged(zoom);
  Image out(a.width * 2 + zoom, a.height, {1, 1, 1, 1});
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) out.set(x, y, a.at(x, y)), out.set(a.width + zoom + x, y, b.at(x, y));
  // The traced pixel is outlined in both halves, so the eye finds it.
  uint32_t px = (at.x - x0) * zoom, py = (row - y0) * zoom;
  for (uint32_t half : {0u, a.width + zoom})
    for (uint32_t k = 0; k < zoom; ++k)
      for (auto [x, y] : {std::pair{px + k, py}, {px + k, py + zoom - 1}, {px, py + k}, {px + zoom - 1, py + k}})
        out.set(half + x, y, {0.0f, 1.0f, 1.0f, 1.0f});
  return out;
}

}  // namespace pipette::grader
