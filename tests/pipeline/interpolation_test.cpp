// Interpolation: perspective-correct versus noperspective versus flat at a hand-computed
// pixel, gl_FragCoord z and w, helper lanes, and gl_PointCoord.
#include "pipeline/interpolation.hpp"

#include <gtest/gtest.h>

namespace pipette::pipeline {
namespace {

const ScissorRect kScissor{0, 0, 63, 63};

// v0 (0, 0) w = 1, z = 0; v1 (8, 0) w = 4, z = 1; v2 (0, 8) w = 1, z = 0.5.
SetupTriangle perspectiveTriangle() {
  std::array<WindowVertex, 3> v{WindowVertex{0, 0, 0.0f, 1.0f}, WindowVertex{8, 0, 1.0f, 0.25f},
                                WindowVertex{0, 8, 0.5f, 1.0f}};
  return *setupTriangle(v, {0, 1, 2}, 2, RasterState{}, kScissor);
}

TEST(Interpolation, PerspectiveCorrectVersusNoPerspective) {
  SetupTriangle t = perspectiveTriangle();
  QuadBarycentrics b;
  evaluateQuad(t, 2, 0, b);  // lane 1 is pixel (3, 0), centre (3.5, 0.5)
  // Screen-linear: l1 = 3.5 / 8 = 0.4375, l2 = 0.5 / 8 = 0.0625, l0 = 0.5.
  EXPECT_FLOAT_EQ(b.linear[0][1], 0.5f);
  EXPECT_FLOAT_EQ(b.linear[1][1], 0.4375f);
  EXPECT_FLOAT_EQ(b.linear[2][1], 0.0625f);
  // l_i / w_i = 0.5, 0.109375, 0.0625 (= 32/64, 7/64, 4/64); their sum 43/64 is 1/w.
  EXPECT_FLOAT_EQ(b.oneOverW[1], 43.0f / 64.0f);
  EXPECT_FLOAT_EQ(b.perspective[0][1], 32.0f / 43.0f);
  EXPECT_FLOAT_EQ(b.perspective[1][1], 7.0f / 43.0f);
  EXPECT_FLOAT_EQ(b.perspective[2][1], 4.0f / 43.0f);
  // Window z is screen-linear: 0.4375 * 1 + 0.0625 * 0.5.
  EXPECT_FLOAT_EQ(b.z[1], 0.46875f);

  // A varying that is 0, 1, 0 at the corners (and a second that is 10, 20, 30).
  const float a0[2] = {0, 10}, a1[2] = {1, 20}, a2[2] = {0, 30};
  float smooth[8], linear[8], flat[8];
  interpolateVaryings(b, InterpolationMode::Smooth, {a0, a1, a2}, a2, 2, smooth);
  interpolateVaryings(b, InterpolationMode::NoPerspective, {a0, a1, a2}, a2, 2, linear);
  interpolateVaryings(b, InterpolationMode::Flat, {a0, a1, a2}, a2, 2, flat);
  EXPECT_FLOAT_EQ(smooth[0 * 4 + 1], 7.0f / 43.0f);  // ~0.163: the far vertex weighs less
  EXPECT_FLOAT_EQ(linear[0 * 4 + 1], 0.4375f);
  EXPECT_FLOAT_EQ(flat[0 * 4 + 1], 0.0f);
  EXPECT_FLOAT_EQ(smooth[1 * 4 + 1], (32 * 10 + 7 * 20 + 4 * 30) / 43.0f);
  EXPECT_FLOAT_EQ(linear[1 * 4 + 1], 0.5f * 10 + 0.4375f * 20 + 0.0625f * 30);
  EXPECT_FLOAT_EQ(flat[1 * 4 + 3], 30.0f);
}

TEST(Interpolation, HelperLanesGetValuesForDerivatives) {
  SetupTriangle t = perspectiveTriangle();
  // Quad (6, 6): pixel (7, 7) is outside the triangle (x + y > 8) but still evaluated, and the
  // screen-linear values step by exactly the plane slope between lanes.
  QuadBarycentrics b;
  evaluateQuad(t, 6, 6, b);
  EXPECT_FLOAT_EQ(b.linear[1][3], 7.5f / 8.0f);
  EXPECT_FLOAT_EQ(b.linear[2][3], 7.5f / 8.0f);
  EXPECT_LT(b.linear[0][3], 0.0f);
  EXPECT_FLOAT_EQ(b.linear[1][1] - b.linear[1][0], 1.0f / 8.0f);  // d(l1)/dx
  EXPECT_FLOAT_EQ(b.linear[2][2] - b.linear[2][0], 1.0f / 8.0f);  // d(l2)/dy
}

TEST(Interpolation, ReorderedTriangleKeepsVaryingsWithTheirVertices) {
  // Clockwise input: setup swaps corners 1 and 2, and t.vertex says which input each is.
  std::array<WindowVertex, 3> v{WindowVertex{0, 0, 0, 1}, WindowVertex{0, 8, 0, 1}, WindowVertex{8, 0, 0, 1}};
  SetupTriangle t = *setupTriangle(v, {0, 1, 2}, 2, RasterState{}, kScissor);
  const float values[3] = {0.0f, 100.0f, 200.0f};  // by input vertex
  QuadBarycentrics b;
  evaluateQuad(t, 2, 0, b);
  float out[4];
  interpolateVaryings(b, InterpolationMode::NoPerspective,
                      {&values[t.vertex[0]], &values[t.vertex[1]], &values[t.vertex[2]]}, &values[2], 1, out);
  // Pixel (3, 0), centre (3.5, 0.5): 100 * 0.5/8 + 200 * 3.5/8.
  EXPECT_FLOAT_EQ(out[1], 100.0f * 0.0625f + 200.0f * 0.4375f);
}

TEST(Interpolation, PointCoordRunsFromUpperLeft) {
  std::array<SetupTriangle, 2> tris;
  ASSERT_EQ(setupPoint(WindowVertex{4, 4, 0, 1}, 2.0f, 0, kScissor, tris), 2u);
  auto pc = pointCoord(tris[0], 3.5f, 4.5f);  // upper-left pixel of the 2x2 point
  EXPECT_FLOAT_EQ(pc[0], 0.25f);
  EXPECT_FLOAT_EQ(pc[1], 0.25f);
  pc = pointCoord(tris[0], 4.5f, 3.5f);  // lower-right
  EXPECT_FLOAT_EQ(pc[0], 0.75f);
  EXPECT_FLOAT_EQ(pc[1], 0.75f);
}

TEST(Interpolation, LineVaryingsRunAlongTheLine) {
  std::array<SetupTriangle, 2> tris;
  ASSERT_EQ(setupLine(WindowVertex{1, 2.5f, 0, 1}, WindowVertex{6, 2.5f, 0, 1}, 1.0f, 0, 1, 1, kScissor, tris), 2u);
  const float values[2] = {0.0f, 10.0f};
  for (const SetupTriangle& t : tris) {
    QuadBarycentrics b;
    evaluateQuad(t, 2, 2, b);  // lane 1: pixel (3, 2), centre x = 3.5: t = 2.5 / 5
    float out[4];
    interpolateVaryings(b, InterpolationMode::Smooth, {&values[t.vertex[0]], &values[t.vertex[1]], &values[t.vertex[2]]},
                        &values[1], 1, out);
    EXPECT_NEAR(out[1], 5.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace pipette::pipeline
