// Evaluation of a set-up primitive's plane equations at the pixel centres of a 2x2 quad: the
// screen-linear and perspective-correct barycentrics, window z and 1/w (gl_FragCoord), and
// varyings interpolated smooth, noperspective or flat; gl_PointCoord for points.
#pragma once
#include <array>
#include <cstdint>

#include "pipeline/triangle_setup.hpp"

namespace pipette::pipeline {

// Lanes of a quad with origin (x, y), x and y even: 0 = (x, y), 1 = (x+1, y),
// 2 = (x, y+1), 3 = (x+1, y+1). Lanes 2 and 3 are the row above (y up).
constexpr uint32_t kQuadLanes = 4;
inline int32_t quadLaneX(int32_t quadX, uint32_t lane) { return quadX + int32_t(lane & 1u); }
inline int32_t quadLaneY(int32_t quadY, uint32_t lane) { return quadY + int32_t(lane >> 1); }

enum class InterpolationMode : uint8_t { Smooth, NoPerspective, Flat };

// Per lane, whether covered or not (helper lanes need values too, for derivatives).
struct QuadBarycentrics {
  std::array<std::array<float, kQuadLanes>, 3> linear{};       // screen-space barycentrics
  std::array<std::array<float, kQuadLanes>, 3> perspective{};  // perspective-correct barycentrics
  std::array<float, kQuadLanes> z{};         // gl_FragCoord.z
  std::array<float, kQuadLanes> oneOverW{};  // gl_FragCoord.w = 1 / w_clip
};

// Evaluates at the pixel centres (x + 1/2, y + 1/2) of the quad at (quadX, quadY).
void evaluateQuad(const SetupTriangle& t, int32_t quadX, int32_t quadY, QuadBarycentrics& out);

// Interpolates `count` components. v[i] points at the varyings of the triangle's vertex i
// (ordered as t.vertex), `provoking` at the provoking vertex's. out[c * 4 + lane].
void interpolateVaryings(const QuadBarycentrics& b, InterpolationMode mode, const std::array<const float*, 3>& v,
                         const float* provoking, uint32_t count, float* out);

// gl_PointCoord at a pixel centre: (0, 0) at the point's upper-left corner (GL's default
// GL_POINT_SPRITE_COORD_ORIGIN = GL_UPPER_LEFT), (1, 1) at its lower-right.
std::array<float, 2> pointCoord(const SetupTriangle& t, float fragX, float fragY);

}  // namespace pipette::pipeline
