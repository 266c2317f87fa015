// Setup and rasterization: the viewport transform, facing and culling, the top-left rule on
// hand-computed ties, exhaustive watertightness of random shared edges, quad layout, scissor,
// points and lines.
#include "pipeline/rasterizer.hpp"

#include <map>
#include <random>
#include <gtest/gtest.h>

#include "pipeline/triangle_setup.hpp"

namespace pipette::pipeline {
namespace {

WindowVertex wv(float x, float y, float z = 0.0f, float oneOverW = 1.0f) { return {x, y, z, oneOverW}; }

const ScissorRect kBigScissor{0, 0, 1023, 1023};

// Pixel -> how many times covered, over all triangles given.
std::map<std::pair<int, int>, int> coverageOf(const std::vector<SetupTriangle>& tris, uint32_t w = 1024, uint32_t h = 1024) {
  Rasterizer r(w, h);
  r.binTriangles(tris);
  QuadList quads;
  r.rasterizeAll(quads);
  std::map<std::pair<int, int>, int> count;
  for (const Quad& q : quads)
    for (uint32_t lane = 0; lane < 4; ++lane)
      if (q.coverage & (1u << lane)) ++count[{q.x + int(lane & 1), q.y + int(lane >> 1)}];
  return count;
}

std::vector<SetupTriangle> one(std::array<WindowVertex, 3> v, RasterState rs = {}) {
  std::vector<SetupTriangle> out;
  if (auto t = setupTriangle(v, {0, 1, 2}, 2, rs, kBigScissor)) out.push_back(*t);
  return out;
}

TEST(TriangleSetup, ViewportAndDepthRange) {
  float clip[4] = {0.5f, -0.5f, 0.5f, 2.0f};  // ndc (0.25, -0.25, 0.25)
  WindowVertex w = toWindow(clip, {10, 20, 100, 50}, {0.2f, 0.6f});
  EXPECT_FLOAT_EQ(w.x, 72.5f);    // 1.25 * 50 + 10
  EXPECT_FLOAT_EQ(w.y, 38.75f);   // 0.75 * 25 + 20
  EXPECT_FLOAT_EQ(w.z, 0.45f);    // 0.25 * 0.2 + 0.4
  EXPECT_FLOAT_EQ(w.oneOverW, 0.5f);
  ScissorRect s = makeScissor(64, 64, {10, 20, 100, 50});
  EXPECT_EQ(s.minX, 10);
  EXPECT_EQ(s.minY, 20);
  EXPECT_EQ(s.maxX, 63);
  EXPECT_EQ(s.maxY, 63);
}

TEST(TriangleSetup, FacingAndCulling) {
  std::array<WindowVertex, 3> ccw{wv(1, 1), wv(9, 1), wv(1, 9)}, cw{wv(1, 1), wv(1, 9), wv(9, 1)};
  RasterState rs;
  ASSERT_EQ(one(ccw, rs).size(), 1u);
  EXPECT_TRUE(one(ccw, rs)[0].frontFacing);
  EXPECT_FALSE(one(cw, rs)[0].frontFacing);
  rs.frontFace = FrontFace::Clockwise;
  EXPECT_FALSE(one(ccw, rs)[0].frontFacing);
  EXPECT_TRUE(one(cw, rs)[0].frontFacing);
  rs.frontFace = FrontFace::CounterClockwise;
  rs.cullMode = CullMode::Back;
  EXPECT_EQ(one(ccw, rs).size(), 1u);
  EXPECT_EQ(one(cw, rs).size(), 0u);
  rs.cullMode = CullMode::Front;
  EXPECT_EQ(one(ccw, rs).size(), 0u);
  EXPECT_EQ(one(cw, rs).size(), 1u);
  rs.cullMode = CullMode::FrontAndBack;
  EXPECT_EQ(one(ccw, rs).size() + one(cw, rs).size(), 0u);
  // Degenerate (zero area after snapping) triangles produce nothing.
  EXPECT_EQ(one({wv(1, 1), wv(5, 5), wv(9, 9)}).size(), 0u);
  // Clockwise input is reordered, and its varyings follow: vertex 1 and 2 swap.
  SetupTriangle t = one(cw)[0];
  EXPECT_EQ(t.vertex, (std::array<uint32_t, 3>{0, 2, 1}));
}

TEST(Rasterizer, TopLeftRuleOnHandComputedTies) {
  // Lower-left half of the square [0.5, 4.5]^2: the left edge x = 0.5 is owned, the bottom
  // edge y = 0.5 is not, the diagonal (a right edge here) is not. Centres (px + .5, py + .5):
  // px >= 0, py >= 1, px + py < 4.
  auto lower = one({wv(0.5f, 0.5f), wv(4.5f, 0.5f), wv(0.5f, 4.5f)});
  auto c1 = coverageOf(lower);
  std::map<std::pair<int, int>, int> expected1{{{0, 1}, 1}, {{1, 1}, 1}, {{2, 1}, 1}, {{0, 2}, 1}, {{1, 2}, 1}, {{0, 3}, 1}};
  EXPECT_EQ(c1, expected1);
  // Upper-right half: the top edge y = 4.5 is owned, the right edge x = 4.5 is not, the
  // diagonal (a left edge here) is: px <= 3, py <= 4, px + py >= 4.
  auto upper = one({wv(0.5f, 4.5f), wv(4.5f, 0.5f), wv(4.5f, 4.5f)});
  auto c2 = coverageOf(upper);
  EXPECT_EQ(c2.size(), 10u);
  for (auto [p, n] : c2) {
    EXPECT_LE(p.first, 3);
    EXPECT_LE(p.second, 4);
    EXPECT_GE(p.first + p.second, 4);
  }
  // Together: px 0..3, py 1..4, each once.
  lower.insert(lower.end(), upper.begin(), upper.end());
  auto both = coverageOf(lower);
  EXPECT_EQ(both.size(), 16u);
  for (auto [p, n] : both) {
    EXPECT_EQ(n, 1);
    EXPECT_TRUE(p.first >= 0 && p.first <= 3 && p.second >= 1 && p.second <= 4);
  }
}

// A grid of jittered vertices over [0, W] x [0, H] (boundary vertices stay on the boundary),
// each cell split along a random diagonal, each triangle given in random winding: every pixel
// centre in the rectangle must be covered exactly once.
void expectWatertight(uint32_t seed, int w, int h, int cells, float quantum) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
  auto snapTo = [&](float v) { return std::round(v / quantum) * quantum; };
  std::vector<std::vector<WindowVertex>> grid(cells + 1, std::vector<WindowVertex>(cells + 1));
  float cw = float(w) / cells, ch = float(h) / cells;
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j) {
      float x = j * cw + ((j > 0 && j < cells) ? jitter(rng) * cw : 0.0f);
      float y = i * ch + ((i > 0 && i < cells) ? jitter(rng) * ch : 0.0f);
      grid[i][j] = wv(snapTo(x), snapTo(y));
    }
  std::vector<SetupTriangle> tris;
  auto add = [&](WindowVertex a, WindowVertex b, WindowVertex c) {
    if (rng() & 1) std::swap(b, c);
    if (auto t = setupTriangle({a, b, c}, {0, 1, 2}, 2, RasterState{}, kBigScissor)) tris.push_back(*t);
  };
  // A jittered cell may be non-convex; then only one diagonal keeps both halves CCW (a fold
  // would overlap legitimately), so take the other diagonal when the random one folds.
  auto ccw = [](WindowVertex a, WindowVertex b, WindowVertex c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y) >= 0.0f;
  };
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      WindowVertex a = grid[i][j], b = grid[i][j + 1], c = grid[i + 1][j], d = grid[i + 1][j + 1];
      bool first = rng() & 1;
      if (first && !(ccw(a, b, d) && ccw(a, d, c))) first = false;
      if (!first && !(ccw(a, b, c) && ccw(b, d, c))) first = true;
      ASSERT_TRUE(first ? ccw(a, b, d) && ccw(a, d, c) : ccw(a, b, c) && ccw(b, d, c));
      if (first) add(a, b, d), add(a, d, c);
      else add(a, b, c), add(b, d, c);
    }
  auto count = coverageOf(tris);
  ASSERT_EQ(count.size(), size_t(w) * h) << "seed " << seed;
  for (auto [p, n] : count) {
    ASSERT_EQ(n, 1) << "pixel " << p.first << "," << p.second << " seed " << seed;
    ASSERT_TRUE(p.first >= 0 && p.first < w && p.second >= 0 && p.second < h);
  }
}

TEST(Rasterizer, SharedEdgesCoverEachPixelExactlyOnce) {
  // Vertices on a half-pixel grid put many pixel centres exactly on edges (the tie cases);
  // on the 1/256 grid they exercise general positions.
  for (uint32_t seed = 1; seed <= 40; ++seed) expectWatertight(seed, 16, 12, 6, 0.5f);
  for (uint32_t seed = 1; seed <= 40; ++seed) expectWatertight(seed, 16, 16, 5, 1.0f / 256);
  // Across tile boundaries (64-pixel tiles).
  expectWatertight(7, 200, 150, 23, 0.5f);
}

TEST(Rasterizer, QuadLayoutAndCoverageMask) {
  // A small triangle around the centre of pixel (3, 5) only: quad (2, 4), lane 3 (x+1, y+1).
  Rasterizer r(16, 16);
  auto tris = one({wv(3.2f, 5.2f), wv(3.8f, 5.2f), wv(3.5f, 5.8f)});
  r.binTriangles(tris);
  QuadList quads;
  r.rasterizeAll(quads);
  ASSERT_EQ(quads.size(), 1u);
  EXPECT_EQ(quads[0].x, 2);
  EXPECT_EQ(quads[0].y, 4);
  EXPECT_EQ(quads[0].coverage, 0b1000);
  EXPECT_EQ(quads[0].triangle, &tris[0]);
}

TEST(Rasterizer, ScissorLimitsCoverage) {
  // A triangle far larger than the target covers each framebuffer pixel once, none outside.
  ScissorRect s = makeScissor(70, 33, {0, 0, 70, 33});
  std::vector<SetupTriangle> tris;
  tris.push_back(*setupTriangle({wv(-1000, -1000), wv(3000, -1000), wv(-1000, 3000)}, {0, 1, 2}, 2, {}, s));
  auto count = coverageOf(tris, 70, 33);
  EXPECT_EQ(count.size(), 70u * 33u);
  // A viewport inside the target scissors too: pixels x 10..19, y 5..7.
  ScissorRect v = makeScissor(70, 33, {10, 5, 10, 3});
  tris[0] = *setupTriangle({wv(-1000, -1000), wv(3000, -1000), wv(-1000, 3000)}, {0, 1, 2}, 2, {}, v);
  count = coverageOf(tris, 70, 33);
  EXPECT_EQ(count.size(), 30u);
  EXPECT_EQ(count.begin()->first, std::make_pair(10, 5));
  EXPECT_EQ(count.rbegin()->first, std::make_pair(19, 7));
}

TEST(Rasterizer, PointsCoverTheirSquare) {
  std::array<SetupTriangle, 2> out;
  // Size 2 at (4, 4): the square [3, 5]^2 holds the centres of pixels 3..4 x 3..4.
  uint32_t n = setupPoint(wv(4, 4), 2.0f, 7, kBigScissor, out);
  auto count = coverageOf(std::vector<SetupTriangle>(out.begin(), out.begin() + n));
  std::map<std::pair<int, int>, int> expected{{{3, 3}, 1}, {{4, 3}, 1}, {{3, 4}, 1}, {{4, 4}, 1}};
  EXPECT_EQ(count, expected);
  EXPECT_EQ(out[0].kind, PrimitiveKind::Point);
  EXPECT_EQ(out[0].vertex, (std::array<uint32_t, 3>{7, 7, 7}));
  // Size 1 at (4, 4): every centre is on the square's edge; top-left gives exactly (3, 4).
  n = setupPoint(wv(4, 4), 1.0f, 0, kBigScissor, out);
  count = coverageOf(std::vector<SetupTriangle>(out.begin(), out.begin() + n));
  std::map<std::pair<int, int>, int> single{{{3, 4}, 1}};
  EXPECT_EQ(count, single);
}

TEST(Rasterizer, LinesOneFragmentPerMajorStep) {
  std::array<SetupTriangle, 2> out;
  // Horizontal, width 1, at y = 2.5 from x = 1 to 6: row 2, columns 1..5.
  uint32_t n = setupLine(wv(1, 2.5f), wv(6, 2.5f), 1.0f, 0, 1, 1, kBigScissor, out);
  auto count = coverageOf(std::vector<SetupTriangle>(out.begin(), out.begin() + n));
  std::map<std::pair<int, int>, int> row{{{1, 2}, 1}, {{2, 2}, 1}, {{3, 2}, 1}, {{4, 2}, 1}, {{5, 2}, 1}};
  EXPECT_EQ(count, row);
  // The diagonal (0,0)-(8,8): one pixel per column, on the diagonal.
  n = setupLine(wv(0, 0), wv(8, 8), 1.0f, 0, 1, 1, kBigScissor, out);
  count = coverageOf(std::vector<SetupTriangle>(out.begin(), out.begin() + n));
  ASSERT_EQ(count.size(), 8u);
  for (auto [p, c] : count) EXPECT_EQ(p.first, p.second);
  // Width 3 vertical line x = 5: the band [3.5, 6.5] holds centres 3.5, 4.5, 5.5 (the left
  // side owns its ties, the right does not): columns 3..5, rows 1..2.
  n = setupLine(wv(5, 1), wv(5, 3), 3.0f, 0, 1, 1, kBigScissor, out);
  count = coverageOf(std::vector<SetupTriangle>(out.begin(), out.begin() + n));
  EXPECT_EQ(count.size(), 6u);
  EXPECT_EQ(count.begin()->first, std::make_pair(3, 1));
  EXPECT_EQ(count.rbegin()->first, std::make_pair(5, 2));
}

}  // namespace
}  // namespace pipette::pipeline
