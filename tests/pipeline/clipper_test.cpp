// Clipper: hand-computed clipped vertices and varyings, a triangle crossing w = 0, an
// enormous triangle, user clip distances, shared-edge consistency, lines and points.
#include "pipeline/clipper.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace pipette::pipeline {
namespace {

using V = std::vector<float>;

void expectVertex(const ClippedPolygon& p, uint32_t i, const V& expected, float tol = 1e-6f) {
  ASSERT_LT(i, p.count);
  for (size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(p.vertex(i)[k], expected[k], tol) << "vertex " << i << " float " << k;
}

// Layout: position + one varying.
const ClipVertexLayout kOneVarying{0, 1};

TEST(Clipper, InsideAndCulled) {
  Clipper c(kOneVarying, 0);
  ClippedPolygon out;
  V a{0, 0, 0, 1, 5}, b{0.5f, 0, 0, 1, 6}, d{0, 0.5f, 0, 1, 7};
  EXPECT_EQ(c.clipTriangle(a.data(), b.data(), d.data(), out), ClipOutcome::Inside);
  V e{2, 0, 0, 1, 0}, f{3, 0, 0, 1, 0}, g{2, 1, 0, 1, 0};  // all beyond x = w
  EXPECT_EQ(c.clipTriangle(e.data(), f.data(), g.data(), out), ClipOutcome::Culled);
  // Vertices on a plane (x = w) are inside.
  V h{1, 0, 0, 1, 0}, i{1, 1, 0, 1, 0}, j{0, 1, 0, 1, 0};
  EXPECT_EQ(c.clipTriangle(h.data(), i.data(), j.data(), out), ClipOutcome::Inside);
}

TEST(Clipper, TriangleCrossingRightPlaneGainsAVertex) {
  Clipper c(kOneVarying, 0);
  ClippedPolygon out;
  // v1 is beyond x = w (w - x = -1). Edge v0v1 crosses at t = 1/2: (1, 0, 0, 1), varying 1.
  // Edge v2v1 (inside end first) crosses at t = 1/2: (1, 0.5, 0, 1), varying 4 + (2-4)/2 = 3.
  V v0{0, 0, 0, 1, 0}, v1{2, 0, 0, 1, 2}, v2{0, 1, 0, 1, 4};
  ASSERT_EQ(c.clipTriangle(v0.data(), v1.data(), v2.data(), out), ClipOutcome::Clipped);
  ASSERT_EQ(out.count, 4u);
  expectVertex(out, 0, {0, 0, 0, 1, 0});
  expectVertex(out, 1, {1, 0, 0, 1, 1});
  expectVertex(out, 2, {1, 0.5f, 0, 1, 3});
  expectVertex(out, 3, {0, 1, 0, 1, 4});
}

TEST(Clipper, TriangleCrossingWZeroIsClippedAtTheNearPlane) {
  Clipper c(kOneVarying, 0);
  ClippedPolygon out;
  // v1 is behind the eye (w = -1). Dividing it would put it at z = +3, on the wrong side.
  // Near plane d = w + z: v0 1, v1 -4, v2 1. Crossings at t = 1/5 from v0 and from v2:
  //   P = v0 + (v1 - v0)/5 = (0, 0, -0.6, 0.6), varying 10 + 10/5 = 12
  //   Q = v2 + (v1 - v2)/5 = (0.4, 0.4, -0.6, 0.6), varying 30 - 10/5 = 28
  V v0{0, 0, 0, 1, 10}, v1{0, 0, -3, -1, 20}, v2{0.5f, 0.5f, 0, 1, 30};
  ASSERT_EQ(c.clipTriangle(v0.data(), v1.data(), v2.data(), out), ClipOutcome::Clipped);
  ASSERT_EQ(out.count, 4u);
  expectVertex(out, 0, {0, 0, 0, 1, 10});
  expectVertex(out, 1, {0, 0, -0.6f, 0.6f, 12});
  expectVertex(out, 2, {0.4f, 0.4f, -0.6f, 0.6f, 28});
  expectVertex(out, 3, {0.5f, 0.5f, 0, 1, 30});
  for (uint32_t i = 0; i < out.count; ++i) EXPECT_GT(out.vertex(i)[3], 0.0f);
}

TEST(Clipper, EnormousTriangleBecomesTheViewSquare) {
  Clipper c({0, 0}, 0);
  ClippedPolygon out;
  V v0{-1e30f, -1e30f, 0, 1}, v1{1e30f, -1e30f, 0, 1}, v2{0, 1e30f, 0, 1};
  ASSERT_EQ(c.clipTriangle(v0.data(), v1.data(), v2.data(), out), ClipOutcome::Clipped);
  // The triangle covers the whole square [-1,1]^2, so the clipped polygon is that square.
  double area = 0;
  for (uint32_t i = 0; i < out.count; ++i) {
    const float* p = out.vertex(i);
    const float* q = out.vertex((i + 1) % out.count);
    EXPECT_LE(std::fabs(p[0]), 1.0f + 1e-6f);
    EXPECT_LE(std::fabs(p[1]), 1.0f + 1e-6f);
    EXPECT_EQ(p[3], 1.0f);
    area += 0.5 * (double(p[0]) * q[1] - double(q[0]) * p[1]);
  }
  EXPECT_NEAR(area, 4.0, 1e-5);

}

TEST(Clipper, UserClipDistanceCutsLikeAPlane) {
  // Layout: position, 2 clip distances, 1 varying; only distance 1 enabled.
  Clipper c({2, 1}, 0b10);
  ClippedPolygon out;
  V v0{0, 0, 0, 1, -5, 1, 0}, v1{0.5f, 0, 0, 1, -5, -1, 2}, v2{0, 0.5f, 0, 1, -5, 1, 4};
  ASSERT_EQ(c.clipTriangle(v0.data(), v1.data(), v2.data(), out), ClipOutcome::Clipped);
  ASSERT_EQ(out.count, 4u);
  expectVertex(out, 1, {0.25f, 0, 0, 1, -5, 0, 1});
  expectVertex(out, 2, {0.25f, 0.25f, 0, 1, -5, 0, 3});
  // Distance 0 is negative everywhere but disabled.
  Clipper none({2, 1}, 0);
  EXPECT_EQ(none.clipTriangle(v0.data(), v1.data(), v2.data(), out), ClipOutcome::Inside);
}

TEST(Clipper, SharedEdgeGivesBitIdenticalCrossings) {
  Clipper c(kOneVarying, 0);
  ClippedPolygon a, b;
  // Edge p q crosses x = w; the two triangles walk it in opposite directions.
  V p{0.3f, -0.7f, 0.1f, 1.1f, 0.123f}, q{3.7f, 0.9f, -0.2f, 1.3f, 0.987f};
  V r{0.1f, 0.8f, 0, 1, 0}, s{0.2f, -0.9f, 0, 1.5f, 0};
  ASSERT_EQ(c.clipTriangle(p.data(), q.data(), r.data(), a), ClipOutcome::Clipped);
  ASSERT_EQ(c.clipTriangle(q.data(), p.data(), s.data(), b), ClipOutcome::Clipped);
  // a: p, X(pq), ..., b: ..., X(qp), p ... find the crossing vertex with w - x == 0 on edge pq.
  auto crossing = [](const ClippedPolygon& poly) {
    for (uint32_t i = 0; i < poly.count; ++i)
      if (poly.vertex(i)[4] > 0.2f && poly.vertex(i)[4] < 0.9f) return std::vector<float>(poly.vertex(i), poly.vertex(i) + 5);
    return std::vector<float>{};
  };
  ASSERT_FALSE(crossing(a).empty());
  EXPECT_EQ(crossing(a), crossing(b));
}

TEST(Clipper, LinesAndPoints) {
  Clipper c(kOneVarying, 0);
  ClippedPolygon out;
  V a{-2, 0, 0, 1, 0}, b{2, 0, 0, 1, 4};
  ASSERT_EQ(c.clipLine(a.data(), b.data(), out), ClipOutcome::Clipped);
  ASSERT_EQ(out.count, 2u);
  expectVertex(out, 0, {-1, 0, 0, 1, 1});
  expectVertex(out, 1, {1, 0, 0, 1, 3});
  // Both ends outside different planes, passing outside the corner: culled.
  V d{2, 0.5f, 0, 1, 0}, e{0.5f, 2, 0, 1, 0};
  EXPECT_EQ(c.clipLine(d.data(), e.data(), out), ClipOutcome::Culled);
  // A line towards w = 0 is cut at the near plane: w + z is 1 at f and -2 at g, so t = 1/3.
  V f{0, 0, 0, 1, 0}, g{0, 0, -2, 0, 8};
  ASSERT_EQ(c.clipLine(f.data(), g.data(), out), ClipOutcome::Clipped);
  expectVertex(out, 0, {0, 0, 0, 1, 0});
  expectVertex(out, 1, {0, 0, -2.0f / 3, 2.0f / 3, 8.0f / 3});
  V inside{0.5f, 0.5f, 0.5f, 1, 0}, behind{0, 0, 0, -1, 0}, far{0, 0, 1.5f, 1, 0};
  EXPECT_TRUE(c.isPointVisible(inside.data()));
  EXPECT_FALSE(c.isPointVisible(behind.data()));
  EXPECT_FALSE(c.isPointVisible(far.data()));
  Clipper user({1, 0}, 1);
  V cut{0, 0, 0, 1, -0.5f};
  EXPECT_FALSE(user.isPointVisible(cut.data()));
}

}  // namespace
}  // namespace pipette::pipeline
