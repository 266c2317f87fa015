// Evaluation of a set-up primitive's plane equations at the pixel centres of a 2x2 quad: the
// screen-linear and perspective-correct barycentrics, window z and 1/w (gl_FragCoord), and
// varyings interpolated smooth, noperspective or flat; gl_PointCoord for points.
#pragma once
#include <array>
#include <cstdint>

#include "pipeline/quad_simd.hpp"
#include "pipeline/triangle_setup.hpp"

namespace pipette::pipeline {

// Lanes of a quad with origin (x, y), x and y even: 0 = (x, y), 1 = (x+1, y),
// 2 = (x, y+1), 3 = (x+1, y+1). Lanes 2 and 3 are the row above (y up).
constexpr uint32_t kQuadLanes = 4;
inline int32_t quadLaneX(int32_t quadX, uint32_t lane) { return quadX + int32_t(lane & 1u); }
inline int32_t quadLaneY(int32_t quadY, uint32_t lane) { return quadY + int32_t(lane >> 1); }

enum class InterpolationMode : uint8_t { Smooth, NoPerspective, Flat };

// Per lane, whether covered or not (helper lanes need values too, for derivatives), on
// vectors V of any width (quad_simd.hpp: f32x4 for one quad, f32xWide for several).
template <class V>
struct Barycentrics {
  std::array<V, 3> linear;       // screen-space barycentrics
  std::array<V, 3> perspective;  // perspective-correct barycentrics
  V oneOverW;                    // gl_FragCoord.w = 1 / w_clip
};
// One quad's, with window z (gl_FragCoord.z).
struct QuadBarycentrics : Barycentrics<f32x4> {
  f32x4 z;
};

template <class V>
[[gnu::always_inline]] inline V evaluatePlane(const PlaneEquation& p, V dx, V dy) {
  return splatAs<V>(p.value) + splatAs<V>(p.dx) * dx + splatAs<V>(p.dy) * dy;
}
inline float evaluatePlane(const PlaneEquation& p, float dx, float dy) { return p.value + p.dx * dx + p.dy * dy; }

// The window coordinates of the quad's pixel centres (x + 1/2, y + 1/2), and their offsets
// from the triangle's reference vertex; small offsets keep the float planes precise.
struct QuadCentres {
  f32x4 x, y;
};
inline QuadCentres quadCentres(int32_t quadX, int32_t quadY) {
  return {(splat(float(quadX)) + kQuadLaneOffsetX) + splat(0.5f), (splat(float(quadY)) + kQuadLaneOffsetY) + splat(0.5f)};
}
struct QuadOffsets {
  f32x4 dx, dy;
};
inline QuadOffsets quadOffsets(const SetupTriangle& t, const QuadCentres& c) {
  return {c.x - splat(t.refX), c.y - splat(t.refY)};
}
inline QuadOffsets quadOffsets(const SetupTriangle& t, int32_t quadX, int32_t quadY) {
  return quadOffsets(t, quadCentres(quadX, quadY));
}

// Window z at the quad's pixel centres: all the early depth test needs, so quads it rejects
// skip the rest of evaluateQuad.
inline f32x4 quadDepth(const SetupTriangle& t, const QuadOffsets& o) { return evaluatePlane(t.z, o.dx, o.dy); }

// The barycentrics and 1/w at pixel centres offset (dx, dy) from the triangle's reference
// vertex, all of V's lanes at once. Inline: it runs for every quad.
template <class V>
[[gnu::always_inline]] inline Barycentrics<V> barycentricsAt(const SetupTriangle& t, V dx, V dy) {
  const V l1 = evaluatePlane(t.lambda1, dx, dy), l2 = evaluatePlane(t.lambda2, dx, dy);
  const V l0 = splatAs<V>(1.0f) - l1 - l2;
  const V q0 = l0 * splatAs<V>(t.vertexOneOverW[0]), q1 = l1 * splatAs<V>(t.vertexOneOverW[1]);
  const V q2 = l2 * splatAs<V>(t.vertexOneOverW[2]);
  const V sum = q0 + q1 + q2;  // the 1/w plane, from the same barycentrics
  const V zero = splatAs<V>(0.0f);
  const V inv = sum != zero ? splatAs<V>(1.0f) / sum : zero;
  return {{l0, l1, l2}, {q0 * inv, q1 * inv, q2 * inv}, sum};
}

// The quad's barycentrics; `out.z` is left to quadDepth.
inline void evaluateBarycentrics(const SetupTriangle& t, const QuadOffsets& o, QuadBarycentrics& out) {
  static_cast<Barycentrics<f32x4>&>(out) = barycentricsAt(t, o.dx, o.dy);
}

// Everything at once, for the quad at (quadX, quadY) (x, y even).
inline void evaluateQuad(const SetupTriangle& t, int32_t quadX, int32_t quadY, QuadBarycentrics& out) {
  const QuadOffsets o = quadOffsets(t, quadX, quadY);
  evaluateBarycentrics(t, o, out);
  out.z = quadDepth(t, o);
}

// Interpolates `count` components. v[i] points at the varyings of the triangle's vertex i
// (ordered as t.vertex), `provoking` at the provoking vertex's. out[c * 4 + lane].
inline void interpolateVaryings(const QuadBarycentrics& b, InterpolationMode mode,
                                const std::array<const float*, 3>& v, const float* provoking, uint32_t count,
                                float* out) {
  if (mode == InterpolationMode::Flat) {
    for (uint32_t c = 0; c < count; ++c)
      for (uint32_t lane = 0; lane < kQuadLanes; ++lane) out[c * kQuadLanes + lane] = provoking[c];
    return;
  }
  // a0 + p1 (a1 - a0) + p2 (a2 - a0), as FragmentStage evaluates it: equal vertex values stay exact.
  const auto& w = mode == InterpolationMode::Smooth ? b.perspective : b.linear;
  for (uint32_t c = 0; c < count; ++c) {
    const float a0 = v[0][c], d1 = v[1][c] - a0, d2 = v[2][c] - a0;
    for (uint32_t lane = 0; lane < kQuadLanes; ++lane) out[c * kQuadLanes + lane] = a0 + w[1][lane] * d1 + w[2][lane] * d2;
  }
}

// gl_PointCoord at a pixel centre: (0, 0) at the point's upper-left corner (GL's default
// GL_POINT_SPRITE_COORD_ORIGIN = GL_UPPER_LEFT), (1, 1) at its lower-right.
std::array<float, 2> pointCoord(const SetupTriangle& t, float fragX, float fragY);

}  // namespace pipette::pipeline
