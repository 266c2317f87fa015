// Plane evaluation at pixel centres. Perspective correction: an attribute a is affine in clip
// space, so after the divide a/w and 1/w (not a) are affine in window space. With screen-linear
// barycentrics l_i, the perspective-correct ones are p_i = (l_i / w_i) / sum_j (l_j / w_j),
// and a = sum p_i a_i. `noperspective` uses l_i directly; `flat` takes the provoking vertex.
#include "pipeline/interpolation.hpp"

namespace pipette::pipeline {
namespace {

float evaluatePlane(const PlaneEquation& p, float dx, float dy) { return p.value + p.dx * dx + p.dy * dy; }

}  // namespace

void evaluateQuad(const SetupTriangle& t, int32_t quadX, int32_t quadY, QuadBarycentrics& out) {
  for (uint32_t lane = 0; lane < kQuadLanes; ++lane) {
    // Offsets from the reference vertex are small, which keeps the float planes precise.
    float dx = float(quadLaneX(quadX, lane)) + 0.5f - t.refX;
    float dy = float(quadLaneY(quadY, lane)) + 0.5f - t.refY;
    float l1 = evaluatePlane(t.lambda1, dx, dy), l2 = evaluatePlane(t.lambda2, dx, dy);
    float l0 = 1.0f - l1 - l2;
    out.linear[0][lane] = l0;
    out.linear[1][lane] = l1;
    out.linear[2][lane] = l2;
    float q0 = l0 * t.vertexOneOverW[0], q1 = l1 * t.vertexOneOverW[1], q2 = l2 * t.vertexOneOverW[2];
    float sum = q0 + q1 + q2;  // the 1/w plane, from the same barycentrics
    float inv = sum != 0.0f ? 1.0f / sum : 0.0f;
    out.perspective[0][lane] = q0 * inv;
    out.perspective[1][lane] = q1 * inv;
    out.perspective[2][lane] = q2 * inv;
    out.z[lane] = evaluatePlane(t.z, dx, dy);
    out.oneOverW[lane] = sum;
  }
}

void interpolateVaryings(const QuadBarycentrics& b, InterpolationMode mode, const std::array<const float*, 3>& v,
                         const float* provoking, uint32_t count, float* out) {
  if (mode == InterpolationMode::Flat) {
    for (uint32_t c = 0; c < count; ++c)
      for (uint32_t lane = 0; lane < kQuadLanes; ++lane) out[c * kQuadLanes + lane] = provoking[c];
    return;
  }
  const auto& w = mode == InterpolationMode::Smooth ? b.perspective : b.linear;
  for (uint32_t c = 0; c < count; ++c)
    for (uint32_t lane = 0; lane < kQuadLanes; ++lane)
      out[c * kQuadLanes + lane] = w[0][lane] * v[0][c] + w[1][lane] * v[1][c] + w[2][lane] * v[2][c];
}

std::array<float, 2> pointCoord(const SetupTriangle& t, float fragX, float fragY) {
  // s = 1/2 + (x_f - x_w) / size, t = 1/2 - (y_f - y_w) / size (window y runs up, t down).
  return {0.5f + (fragX - t.pointX) / t.pointSize, 0.5f - (fragY - t.pointY) / t.pointSize};
}

}  // namespace pipette::pipeline
