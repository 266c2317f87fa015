// Tile binning and quad traversal. Inside a tile, a triangle's edge functions are evaluated
// at the centre of each quad's lane 0 and stepped: one pixel right adds a * 256, one up adds
// b * 256 (E is affine), so the inner loop is integer additions and sign tests.
#include "pipeline/rasterizer.hpp"

#include <algorithm>
#include <cstdlib>

namespace pipette::pipeline {

Rasterizer::Rasterizer(uint32_t width, uint32_t height)
    : width_(width),
      height_(height),
      tilesX_((width + kTileSize - 1) / kTileSize),
      tilesY_((height + kTileSize - 1) / kTileSize) {}

void Rasterizer::binTriangles(std::span<const SetupTriangle> triangles) {
  resetBins(1);
  binChunk(0, triangles);
}

void Rasterizer::resetBins(unsigned chunks) {
  chunks_ = chunks;
  if (bins_.size() < size_t(chunks) * tileCount()) bins_.resize(size_t(chunks) * tileCount());
  for (std::vector<const SetupTriangle*>& bin : bins_) bin.clear();  // keeps the capacity for the next draw
}

void Rasterizer::binChunk(unsigned chunk, std::span<const SetupTriangle> triangles) {
  std::vector<const SetupTriangle*>* bins = bins_.data() + size_t(chunk) * tileCount();
  for (const SetupTriangle& t : triangles) {
    int32_t tx0 = std::max(t.minX, 0) / kTileSize, ty0 = std::max(t.minY, 0) / kTileSize;
    int32_t tx1 = std::min(t.maxX / kTileSize, int32_t(tilesX_) - 1);
    int32_t ty1 = std::min(t.maxY / kTileSize, int32_t(tilesY_) - 1);
    for (int32_t ty = ty0; ty <= ty1; ++ty)
      for (int32_t tx = tx0; tx <= tx1; ++tx) bins[size_t(ty) * tilesX_ + tx].push_back(&t);
  }
}

namespace {

using i64x4 = int64_t __attribute__((vector_size(32)));

// Bit l set when lane l of `edges` (the OR of a quad lane's three edge values) is >= 0, that
// is when its sign bit is clear: with AVX one instruction reads the four sign bits.
inline uint8_t insideLanes(i64x4 edges) {
#if defined(__AVX__)
  using f64x4 = double __attribute__((vector_size(32)));
  return uint8_t(~__builtin_ia32_movmskpd256(f64x4(edges)) & 0xF);  // a vector cast is a bit cast
#else
  const i64x4 inside = edges >= 0;
  return uint8_t((inside[0] & 1) | (inside[1] & 2) | (inside[2] & 4) | (inside[3] & 8));
#endif
}

// Rows of a box at most this many quads wide are walked whole, without the interval bounds.
constexpr int32_t kNarrowBoxQuads = 4;

// floor(a / b) for a >= 0, b > 0 through a multiplication by inverse = 1 / b (an integer
// division costs several times more, a double one still tens of cycles per row) corrected to
// the exact quotient: a and b are below 2^53, so the estimate is off by at most one.
int64_t floorDivide(int64_t a, int64_t b, double inverse) {
  int64_t q = int64_t(double(a) * inverse);
  if (q * b > a) --q;
  else if ((q + 1) * b <= a) ++q;
  return q;
}

}  // namespace

void Rasterizer::rasterizeTriangle(const SetupTriangle& t, int32_t x0, int32_t y0, int32_t x1, int32_t y1,
                                   QuadList& out) const {
  // x0..x1, y0..y1: the pixels of the triangle's box inside this tile. Quads start even.
  const int64_t half = kSubPixelScale / 2;
  int32_t qx0 = x0 & ~1, qy0 = y0 & ~1;
  int64_t stepX[3], stepY[3], row[3];
  for (int e = 0; e < 3; ++e) {
    stepX[e] = int64_t(t.edges[e].a) * kSubPixelScale;
    stepY[e] = int64_t(t.edges[e].b) * kSubPixelScale;
    row[e] = t.edges[e].at(int64_t(qx0) * kSubPixelScale + half, int64_t(qy0) * kSubPixelScale + half);
  }
  // Edge e at the quad's lanes is its value at lane 0 plus laneOffset[e]; a lane is inside when
  // all three are >= 0, that is when their bitwise OR is (no sign bit set).
  i64x4 laneOffset[3];
  for (int e = 0; e < 3; ++e) laneOffset[e] = i64x4{0, stepX[e], stepY[e], stepX[e] + stepY[e]};
  // The row intervals below divide by |2 stepX| on every row: the reciprocals once.
  double inverseStep[3];
  for (int e = 0; e < 3; ++e) inverseStep[e] = stepX[e] != 0 ? 1.0 / double(2 * std::abs(stepX[e])) : 0.0;
  const int32_t lastQuad = (x1 - qx0) / 2;
  // Room for every quad of the box, trimmed to the covered ones at the end.
  size_t kept = out.size();
  out.resize(kept + size_t(lastQuad + 1) * size_t((y1 - qy0) / 2 + 1));
  Quad* quads = out.data();
  for (int32_t qy = qy0; qy <= y1; qy += 2) {
    // Each edge is linear along the row, so the quads that can hold coverage form one
    // interval [first, last]: an edge's best value over a quad's four lanes at quad k is
    // row + 2k*stepX + max(stepX, 0) + max(stepY, 0); it must be >= 0 for all three edges.
    // Narrow boxes skip this: testing their few quads costs less than the three divisions.
    int64_t first = 0, last = lastQuad;
    for (int e = 0; e < 3 && first <= last && lastQuad >= kNarrowBoxQuads; ++e) {
      const int64_t best = row[e] + std::max<int64_t>(stepX[e], 0) + std::max<int64_t>(stepY[e], 0);
      const int64_t step = 2 * stepX[e];
      if (best >= 0 && step >= 0) continue;
      if (step > 0) first = std::max(first, floorDivide(-best + step - 1, step, inverseStep[e]));
      else if (step < 0) last = std::min(last, best < 0 ? int64_t(-1) : floorDivide(best, -step, inverseStep[e]));
      else last = -1;
    }
    int64_t e0 = row[0] + first * 2 * stepX[0], e1 = row[1] + first * 2 * stepX[1], e2 = row[2] + first * 2 * stepX[2];
    // The box test keeps coverage inside the scissor the box was clamped to: lanes 0, 1 are
    // row qy, lanes 2, 3 row qy + 1; lanes 0, 2 column qx, lanes 1, 3 column qx + 1.
    const uint8_t rowMask = uint8_t((qy >= y0 ? 0x3u : 0u) | (qy + 1 <= y1 ? 0xCu : 0u));
    for (int32_t qx = qx0 + int32_t(2 * first); qx <= qx0 + int32_t(2 * last); qx += 2) {
      const uint8_t colMask = uint8_t((qx >= x0 ? 0x5u : 0u) | (qx + 1 <= x1 ? 0xAu : 0u));
      const i64x4 edges = (e0 + laneOffset[0]) | (e1 + laneOffset[1]) | (e2 + laneOffset[2]);
      const uint8_t coverage = insideLanes(edges) & rowMask & colMask;
      // Without a branch (which small triangles would mispredict half the time): the quad is
      // written to the next slot, and kept by advancing past it only when it has coverage.
      quads[kept] = {qx, qy, &t, coverage};
      kept += coverage != 0;
      e0 += 2 * stepX[0], e1 += 2 * stepX[1], e2 += 2 * stepX[2];
    }
    for (int e = 0; e < 3; ++e) row[e] += 2 * stepY[e];
  }
  out.resize(kept);
}

void Rasterizer::rasterizeTile(uint32_t tile, QuadList& out) const {
  uint32_t rx0, ry0, rx1, ry1;
  tileRect(tile, rx0, ry0, rx1, ry1);
  const int32_t tileX0 = int32_t(rx0), tileY0 = int32_t(ry0), tileX1 = int32_t(rx1), tileY1 = int32_t(ry1);
  for (unsigned chunk = 0; chunk < chunks_; ++chunk)
    for (const SetupTriangle* t : bins_[size_t(chunk) * tileCount() + tile]) {
      int32_t x0 = std::max(t->minX, tileX0), y0 = std::max(t->minY, tileY0);
      int32_t x1 = std::min(t->maxX, tileX1), y1 = std::min(t->maxY, tileY1);
      if (x0 <= x1 && y0 <= y1) rasterizeTriangle(*t, x0, y0, x1, y1, out);
    }
}

void Rasterizer::rasterizeAll(QuadList& out) const {
  for (uint32_t tile = 0; tile < tileCount(); ++tile) rasterizeTile(tile, out);
}

}  // namespace pipette::pipeline
