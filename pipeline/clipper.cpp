// Homogeneous clipping. A point p is inside plane k when its distance d_k(p) >= 0, where
// d = w + x, w - x, w + y, w - y, w + z, w - z for the view volume (GL's -w <= x, y, z <= w),
// d = w - kMinW for the guard plane, and d = gl_ClipDistance[i] for user planes. All of these
// are linear in clip space, so the crossing of edge ab is a + t (b - a), t = d_a / (d_a - d_b),
// and every varying is interpolated with the same t: clip-space linear interpolation is exact
// before the divide, where the perspective correction happens later, in setup.
#include "pipeline/clipper.hpp"

#include <algorithm>

namespace pipette::pipeline {
namespace {

// Planes in clipping order: near first (it removes every w < 0 vertex that the triangle can
// reach), then the w guard, far, the sides, and the user planes from bit 7 on.
constexpr uint32_t kNear = 0, kGuardW = 1, kFar = 2, kLeft = 3, kRight = 4, kBottom = 5, kTop = 6;
constexpr uint32_t kFirstUserPlane = 7;
constexpr uint32_t kPlaneCount = kFirstUserPlane + kMaxClipDistances;

// Inside every view-volume plane, w >= |z| >= 0; only the degenerate corner x = y = z = w = 0
// passes them all with w = 0. The guard plane keeps the divide away from it. It breaks the
// invariance of clipping under scaling of (x, y, z, w) only for |w| below 1e-6.
constexpr double kMinW = 1e-6;

}  // namespace

Clipper::Clipper(ClipVertexLayout layout, uint8_t enabledClipDistances) { reset(layout, enabledClipDistances); }

void Clipper::reset(ClipVertexLayout layout, uint8_t enabledClipDistances) {
  layout_ = layout;
  planeMask_ = (1u << kFirstUserPlane) - 1u;
  for (uint32_t i = 0; i < layout.clipDistanceCount && i < kMaxClipDistances; ++i)
    if ((enabledClipDistances >> i) & 1u) planeMask_ |= 1u << (kFirstUserPlane + i);
  ping_.resize(size_t(kMaxClippedVertices) * layout.stride());
  pong_.resize(size_t(kMaxClippedVertices) * layout.stride());
}

// Distances in double: with coordinates near 1e30 float w + x would round away the
// difference that decides the crossing point.
template <class T>
double Clipper::planeDistance(const T* v, uint32_t plane) const {
  double x = v[0], y = v[1], z = v[2], w = v[3];
  switch (plane) {
    case kNear: return w + z;
    case kGuardW: return w - kMinW;
    case kFar: return w - z;
    case kLeft: return w + x;
    case kRight: return w - x;
    case kBottom: return w + y;
    case kTop: return w - y;
    default: return v[4 + plane - kFirstUserPlane];
  }
}

// Bit k set when the vertex is outside plane k. NaN distances count as outside. The view-volume
// tests compare floats directly (x >= -w is exact and has the sign of the double w + x), which
// keeps the common all-inside case cheap.
uint32_t Clipper::outsideMask(const float* v) const {
  const float x = v[0], y = v[1], z = v[2], w = v[3];
  uint32_t mask = (!(z >= -w) ? 1u << kNear : 0u) | (!(double(w) >= kMinW) ? 1u << kGuardW : 0u) |
                  (!(z <= w) ? 1u << kFar : 0u) | (!(x >= -w) ? 1u << kLeft : 0u) |
                  (!(x <= w) ? 1u << kRight : 0u) | (!(y >= -w) ? 1u << kBottom : 0u) |
                  (!(y <= w) ? 1u << kTop : 0u);
  for (uint32_t k = kFirstUserPlane; k < kPlaneCount; ++k)
    if (((planeMask_ >> k) & 1u) && !(v[4 + k - kFirstUserPlane] >= 0.0f)) mask |= 1u << k;
  return mask;
}

// The crossing of edge (inside, outside) with `plane`, interpolated from the inside end, so two
// triangles sharing an edge get bit-identical new vertices whichever way they walk it (no
// cracks). The coordinate the plane constrains is then set exactly on the plane: along an
// edge 1e30 long, a + t (b - a) lands up to 1e14 away from it, even in double.
template <class T>
void Clipper::crossVertex(const T* inside, const T* outside, double dIn, double dOut, uint32_t plane,
                          T* out) const {
  double t = dIn / (dIn - dOut);
  for (uint32_t i = 0; i < layout_.stride(); ++i)
    out[i] = T(double(inside[i]) + t * (double(outside[i]) - double(inside[i])));
  switch (plane) {
    case kNear: out[2] = -out[3]; break;
    case kGuardW: out[3] = T(kMinW); break;
    case kFar: out[2] = out[3]; break;
    case kLeft: out[0] = -out[3]; break;
    case kRight: out[0] = out[3]; break;
    case kBottom: out[1] = -out[3]; break;
    case kTop: out[1] = out[3]; break;
    default: out[4 + plane - kFirstUserPlane] = T(0); break;
  }
}

// One Sutherland-Hodgman pass. For each edge (cur, next): keep cur if inside; if the edge
// crosses the plane, add the crossing.
uint32_t Clipper::clipPolygonAgainst(uint32_t plane, const double* in, uint32_t count, double* out) const {
  const uint32_t stride = layout_.stride();
  uint32_t n = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const double* cur = in + size_t(i) * stride;
    const double* next = in + size_t((i + 1) % count) * stride;
    double dc = planeDistance(cur, plane), dn = planeDistance(next, plane);
    bool curIn = dc >= 0.0, nextIn = dn >= 0.0;
    if (curIn) std::copy(cur, cur + stride, out + size_t(n++) * stride);
    if (curIn == nextIn) continue;
    double* v = out + size_t(n++) * stride;
    if (curIn)
      crossVertex(cur, next, dc, dn, plane, v);
    else
      crossVertex(next, cur, dn, dc, plane, v);
  }
  return n;
}

// Converts to float, clamping x, y, z into [-w, w]: every vertex is inside the volume up to
// rounding, and the clamp keeps window coordinates inside the viewport for fixed point.
void Clipper::emitPolygon(const double* vertices, uint32_t count, ClippedPolygon& out) const {
  const uint32_t stride = layout_.stride();
  out.stride = stride;
  out.count = count;
  out.data.resize(size_t(count) * stride);
  for (uint32_t v = 0; v < count; ++v) {
    const double* in = vertices + size_t(v) * stride;
    float* o = out.data.data() + size_t(v) * stride;
    for (uint32_t i = 0; i < stride; ++i) o[i] = float(in[i]);
    for (int c = 0; c < 3; ++c) o[c] = std::clamp(o[c], -o[3], o[3]);
  }
}

ClipOutcome Clipper::clipTriangle(const float* v0, const float* v1, const float* v2, ClippedPolygon& out) {
  return clipTriangle(v0, v1, v2, outsideMask(v0), outsideMask(v1), outsideMask(v2), out);
}

ClipOutcome Clipper::clipTriangle(const float* v0, const float* v1, const float* v2, uint32_t m0, uint32_t m1,
                                  uint32_t m2, ClippedPolygon& out) {
  if ((m0 | m1 | m2) == 0) return ClipOutcome::Inside;
  if ((m0 & m1 & m2) != 0) return ClipOutcome::Culled;  // all three beyond one plane
  const uint32_t stride = layout_.stride();
  double* in = ping_.data();
  double* next = pong_.data();
  std::copy(v0, v0 + stride, in);
  std::copy(v1, v1 + stride, in + stride);
  std::copy(v2, v2 + stride, in + 2 * stride);
  uint32_t count = 3;
  uint32_t planes = m0 | m1 | m2;  // a plane that no vertex is outside of cannot cut
  for (uint32_t k = 0; k < kPlaneCount && count >= 3; ++k) {
    if (!((planes >> k) & 1u)) continue;
    count = clipPolygonAgainst(k, in, count, next);
    std::swap(in, next);
  }
  if (count < 3) return ClipOutcome::Culled;
  emitPolygon(in, count, out);
  return ClipOutcome::Clipped;
}

ClipOutcome Clipper::clipLine(const float* v0, const float* v1, ClippedPolygon& out) {
  uint32_t m0 = outsideMask(v0), m1 = outsideMask(v1);
  if ((m0 | m1) == 0) return ClipOutcome::Inside;
  if ((m0 & m1) != 0) return ClipOutcome::Culled;
  // The segment is v0 + t (v1 - v0), t in [t0, t1]; each plane that one end is outside of
  // moves the bound on that side to the crossing.
  double t0 = 0.0, t1 = 1.0;
  for (uint32_t k = 0; k < kPlaneCount; ++k) {
    if (!(((m0 | m1) >> k) & 1u)) continue;
    double d0 = planeDistance(v0, k), d1 = planeDistance(v1, k);
    double t = d0 / (d0 - d1);
    if (!(d0 >= 0.0)) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (!(t0 <= t1)) return ClipOutcome::Culled;
  const uint32_t stride = layout_.stride();
  std::vector<double>& ends = ping_;
  for (uint32_t i = 0; i < stride; ++i) {
    ends[i] = double(v0[i]) + t0 * (double(v1[i]) - double(v0[i]));
    ends[stride + i] = double(v0[i]) + t1 * (double(v1[i]) - double(v0[i]));
  }
  emitPolygon(ends.data(), 2, out);
  return ClipOutcome::Clipped;
}

bool Clipper::isPointVisible(const float* v) const { return outsideMask(v) == 0; }

}  // namespace pipette::pipeline
