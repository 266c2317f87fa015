// Clipping in homogeneous clip space, before the perspective divide: triangles
// (Sutherland-Hodgman) and lines (parametric) against the view volume -w <= x, y, z <= w and
// up to 8 user clip distances, carrying every varying along; points are culled whole.
#pragma once
#include <cstdint>
#include <vector>

#include "pipeline/state.hpp"

namespace pipette::pipeline {

// How a vertex is laid out for the clipper, as `stride()` floats:
//   [0, 4)                    clipPosition x y z w (gl_Position)
//   [4, 4 + clipDistances)    gl_ClipDistance[i] values
//   [.., .. + varyingCount)   the varyings, any interpolation mode
// Everything is linear in clip space, so clipping interpolates all of it the same way.
struct ClipVertexLayout {
  uint32_t clipDistanceCount = 0;
  uint32_t varyingCount = 0;
  uint32_t stride() const { return 4 + clipDistanceCount + varyingCount; }
  uint32_t varyingOffset() const { return 4 + clipDistanceCount; }
};

// The 6 view-volume planes, a w > 0 guard plane, and the user clip distances: a triangle
// can gain at most one vertex per plane.
constexpr uint32_t kMaxClippedVertices = 3 + 7 + kMaxClipDistances;

// A convex polygon (or, for lines, a segment) in the layout the clipper was given.
struct ClippedPolygon {
  std::vector<float> data;
  uint32_t count = 0;
  uint32_t stride = 0;
  const float* vertex(uint32_t i) const { return data.data() + size_t(i) * stride; }
};

enum class ClipOutcome : uint8_t {
  Culled,    // nothing of the primitive is inside
  Inside,    // wholly inside: use the original vertices (the output is not written)
  Clipped,   // the output holds the clipped polygon or segment
};

class Clipper {
 public:
  // `enabledClipDistances`: bit i enables gl_ClipDistance[i] (ignored past clipDistanceCount).
  Clipper(ClipVertexLayout layout, uint8_t enabledClipDistances);
  // The same for another draw, keeping the buffers (a steady stream of draws allocates nothing).
  void reset(ClipVertexLayout layout, uint8_t enabledClipDistances);

  // Clips triangle v0 v1 v2, keeping its winding order. A Clipped result is a convex polygon of
  // 3..kMaxClippedVertices vertices, to be fanned from its vertex 0.
  ClipOutcome clipTriangle(const float* v0, const float* v1, const float* v2, ClippedPolygon& out);
  // The same with the vertices' outsideMask values already known (computed once per vertex
  // when vertices are shared).
  ClipOutcome clipTriangle(const float* v0, const float* v1, const float* v2, uint32_t m0, uint32_t m1, uint32_t m2,
                           ClippedPolygon& out);
  // Bit k set when vertex v is outside plane k.
  uint32_t outsideMask(const float* v) const;
  // Clips segment v0 v1; a Clipped result has exactly 2 vertices, in the original direction.
  ClipOutcome clipLine(const float* v0, const float* v1, ClippedPolygon& out);
  // GL clips a point by its vertex alone: drawn when inside the view volume and every enabled
  // clip distance, whatever its size.
  bool isPointVisible(const float* v) const;

  const ClipVertexLayout& layout() const { return layout_; }

 private:
  template <class T> double planeDistance(const T* v, uint32_t plane) const;
  uint32_t clipPolygonAgainst(uint32_t plane, const double* in, uint32_t count, double* out) const;
  template <class T> void crossVertex(const T* inside, const T* outside, double dIn, double dOut,
                                      uint32_t plane, T* out) const;
  void emitPolygon(const double* vertices, uint32_t count, ClippedPolygon& out) const;

  ClipVertexLayout layout_;
  uint32_t planeMask_;  // which planes exist for this layout: view volume, guard, enabled user
  std::vector<double> ping_, pong_;  // polygons stay in double until every plane is done
};

}  // namespace pipette::pipeline
