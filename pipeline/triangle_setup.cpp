// Setup of one primitive into edge functions and plane equations.
//
// Edge functions. With vertices snapped to 1/256 pixel and wound counter-clockwise (y up),
// E_i(P) = (V_k - V_j) x (P - V_j) for the edge j -> k opposite vertex i is positive inside and
// exact in integers, so coverage never depends on rounding. E_i(V_i) = 2 * area.
//
// Top-left rule. A pixel centre exactly on an edge belongs to the triangle only when that edge
// is a "left" edge (interior to its right: in CCW order with y up it runs downwards, dy < 0) or
// a "top" edge (horizontal with the interior below: it runs leftwards, dy == 0, dx < 0). Two
// triangles sharing an edge walk it in opposite directions, so exactly one of them owns the
// pixels on it: no gaps, no double blending. Non-owning edges test E > 0, i.e. E - 1 >= 0.
//
// Planes. lambda_i = E_i / (2 area) are the screen-linear barycentrics. Window z is affine in
// screen space, so it is interpolated linearly; attributes are not (perspective), but a/w and
// 1/w are, so interpolation evaluates 1/w here and divides per pixel (interpolation.cpp).
#include "pipeline/triangle_setup.hpp"

#include <algorithm>
#include <cmath>

namespace pipette::pipeline {
namespace {

// Round to the nearest 1/256 pixel (ties to even: llrint in the default rounding mode).
int64_t snap(float v) {
  return int64_t(std::llrint(double(std::clamp(v, -kMaxWindowCoordinate, kMaxWindowCoordinate)) * kSubPixelScale));
}

// floor(n / d) for d > 0.
int64_t floorDiv(int64_t n, int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }

// The edge from (x0, y0) to (x1, y1) of a CCW triangle: inside is to its left.
EdgeFunction makeEdge(int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
  EdgeFunction e;
  int64_t dx = x1 - x0, dy = y1 - y0;
  e.a = int32_t(-dy);
  e.b = int32_t(dx);
  e.c = dy * x0 - dx * y0;
  bool ownsTies = dy < 0 || (dy == 0 && dx < 0);  // left or top edge
  if (!ownsTies) e.c -= 1;
  return e;
}

// Pixels whose centres (x + 1/2) * 256 lie in [lo, hi] (fixed point), as an inclusive range.
void pixelRange(int64_t lo, int64_t hi, int32_t& first, int32_t& last) {
  const int64_t half = kSubPixelScale / 2;
  first = int32_t(floorDiv(lo - half + kSubPixelScale - 1, kSubPixelScale));
  last = int32_t(floorDiv(hi - half, kSubPixelScale));
}

PlaneEquation makePlane(double f0, double f1, double f2, const PlaneEquation& l1, const PlaneEquation& l2) {
  // f = f0 + l1 (f1 - f0) + l2 (f2 - f0), and l1, l2 vanish at the reference vertex 0.
  PlaneEquation p;
  p.value = float(f0);
  p.dx = float(l1.dx * (f1 - f0) + l2.dx * (f2 - f0));
  p.dy = float(l1.dy * (f1 - f0) + l2.dy * (f2 - f0));
  return p;
}

// Fills edges, bounding box and planes of a CCW (area2 > 0) triangle. False if no pixel.
bool buildTriangle(const std::array<WindowVertex, 3>& v, const std::array<int64_t, 3>& X,
                   const std::array<int64_t, 3>& Y, int64_t area2, const ScissorRect& scissor, SetupTriangle& t) {
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3, k = (i + 2) % 3;
    t.edges[i] = makeEdge(X[j], Y[j], X[k], Y[k]);
  }
  pixelRange(std::min({X[0], X[1], X[2]}), std::max({X[0], X[1], X[2]}), t.minX, t.maxX);
  pixelRange(std::min({Y[0], Y[1], Y[2]}), std::max({Y[0], Y[1], Y[2]}), t.minY, t.maxY);
  t.minX = std::max(t.minX, scissor.minX);
  t.minY = std::max(t.minY, scissor.minY);
  t.maxX = std::min(t.maxX, scissor.maxX);
  t.maxY = std::min(t.maxY, scissor.maxY);
  if (t.minX > t.maxX || t.minY > t.maxY) return false;
  // Planes in pixel units from the snapped positions, so they agree with the coverage test.
  const double s = 1.0 / kSubPixelScale;
  double px[3], py[3];
  for (int i = 0; i < 3; ++i) px[i] = double(X[i]) * s, py[i] = double(Y[i]) * s;
  double invTwoArea = 1.0 / (double(area2) * s * s);
  t.refX = float(px[0]);
  t.refY = float(py[0]);
  // lambda_i(x, y) = E_i(x, y) / (2 area); dE_i/dx = -(y_k - y_j), dE_i/dy = x_k - x_j.
  t.lambda1 = {float(-(py[0] - py[2]) * invTwoArea), float((px[0] - px[2]) * invTwoArea), 0.0f};
  t.lambda2 = {float(-(py[1] - py[0]) * invTwoArea), float((px[1] - px[0]) * invTwoArea), 0.0f};
  t.z = makePlane(v[0].z, v[1].z, v[2].z, t.lambda1, t.lambda2);
  t.oneOverW = makePlane(v[0].oneOverW, v[1].oneOverW, v[2].oneOverW, t.lambda1, t.lambda2);
  for (int i = 0; i < 3; ++i) t.vertexOneOverW[i] = v[i].oneOverW;
  return true;
}

bool isCulled(bool frontFacing, CullMode mode) {
  switch (mode) {
    case CullMode::None: return false;
    case CullMode::Front: return frontFacing;
    case CullMode::Back: return !frontFacing;
    case CullMode::FrontAndBack: return true;
  }
  return false;
}

// The triangle without facing or culling (points and lines), into `t` (default-constructed);
// reorders to CCW if needed. False when it is degenerate, not finite, or covers no pixel.
bool setupUnculled(std::array<WindowVertex, 3> v, std::array<uint32_t, 3> vertex, uint32_t provokingVertex,
                   const ScissorRect& scissor, bool* counterClockwise, SetupTriangle& t) {
  for (const WindowVertex& w : v)
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z) || !std::isfinite(w.oneOverW))
      return false;
  std::array<int64_t, 3> X{snap(v[0].x), snap(v[1].x), snap(v[2].x)};
  std::array<int64_t, 3> Y{snap(v[0].y), snap(v[1].y), snap(v[2].y)};
  // Twice the signed area; positive when v0 v1 v2 runs counter-clockwise (y up).
  int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area2 == 0) return false;
  if (counterClockwise) *counterClockwise = area2 > 0;
  if (area2 < 0) {  // swap 1 and 2 so the edge functions are positive inside
    std::swap(v[1], v[2]);
    std::swap(vertex[1], vertex[2]);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area2 = -area2;
  }
  t.vertex = vertex;
  t.provokingVertex = provokingVertex;
  return buildTriangle(v, X, Y, area2, scissor, t);
}

}  // namespace

WindowVertex toWindow(const float* clipPosition, const Viewport& viewport, const DepthRange& depthRange) {
  float invW = 1.0f / clipPosition[3];
  float nx = clipPosition[0] * invW, ny = clipPosition[1] * invW, nz = clipPosition[2] * invW;
  WindowVertex w;
  w.x = (nx + 1.0f) * 0.5f * viewport.width + viewport.x;
  w.y = (ny + 1.0f) * 0.5f * viewport.height + viewport.y;
  w.z = nz * 0.5f * (depthRange.farValue - depthRange.nearValue) + 0.5f * (depthRange.nearValue + depthRange.farValue);
  w.oneOverW = invW;
  return w;
}

ScissorRect makeScissor(uint32_t framebufferWidth, uint32_t framebufferHeight, const Viewport& viewport) {
  // Pixels whose centres lie inside the viewport rectangle, intersected with the framebuffer.
  ScissorRect r;
  r.minX = std::max(0, int32_t(std::ceil(viewport.x - 0.5f)));
  r.minY = std::max(0, int32_t(std::ceil(viewport.y - 0.5f)));
  r.maxX = std::min(int32_t(framebufferWidth) - 1, int32_t(std::ceil(viewport.x + viewport.width - 0.5f)) - 1);
  r.maxY = std::min(int32_t(framebufferHeight) - 1, int32_t(std::ceil(viewport.y + viewport.height - 0.5f)) - 1);
  return r;
}

bool setupTriangleInto(const std::array<WindowVertex, 3>& v, const std::array<uint32_t, 3>& vertex,
                       uint32_t provokingVertex, const RasterState& raster, const ScissorRect& scissor,
                       SetupTriangle& t) {
  bool ccw = true;
  if (!setupUnculled(v, vertex, provokingVertex, scissor, &ccw, t)) return false;
  t.frontFacing = ccw == (raster.frontFace == FrontFace::CounterClockwise);
  return !isCulled(t.frontFacing, raster.cullMode);
}

std::optional<SetupTriangle> setupTriangle(const std::array<WindowVertex, 3>& v, const std::array<uint32_t, 3>& vertex,
                                           uint32_t provokingVertex, const RasterState& raster,
                                           const ScissorRect& scissor) {
  SetupTriangle t;
  if (!setupTriangleInto(v, vertex, provokingVertex, raster, scissor, t)) return std::nullopt;
  return t;
}

uint32_t setupPoint(const WindowVertex& center, float size, uint32_t vertex, const ScissorRect& scissor,
                    std::array<SetupTriangle, 2>& out) {
  // GL: the fragments whose centres lie in the size x size square centred on the point. On
  // the square's boundary the top-left rule decides (left and top sides in, right and bottom
  // out). Every corner carries the point's own varyings, so they are constant over it.
  size = std::clamp(size, 1.0f, 2048.0f);
  float h = size * 0.5f;
  WindowVertex bl = center, br = center, tr = center, tl = center;
  bl.x = tl.x = center.x - h;
  br.x = tr.x = center.x + h;
  bl.y = br.y = center.y - h;
  tl.y = tr.y = center.y + h;
  uint32_t n = 0;
  for (const auto& tri : {std::array<WindowVertex, 3>{bl, br, tr}, std::array<WindowVertex, 3>{bl, tr, tl}}) {
    SetupTriangle t;
    if (!setupUnculled(tri, {vertex, vertex, vertex}, vertex, scissor, nullptr, t)) continue;
    t.kind = PrimitiveKind::Point;
    t.pointX = center.x;
    t.pointY = center.y;
    t.pointSize = size;
    out[n++] = t;
  }
  return n;
}

uint32_t setupLine(const WindowVertex& a, const WindowVertex& b, float width, uint32_t vertexA, uint32_t vertexB,
                   uint32_t provokingVertex, const ScissorRect& scissor, std::array<SetupTriangle, 2>& out) {
  // An approximation of GL's non-antialiased wide-line rule: the segment is widened along the
  // minor axis into a parallelogram width pixels across (for width 1 this is one fragment per
  // column of an x-major line, like the diamond-exit rule), and its ends are cut square along
  // the minor axis instead of by diamonds, so the end pixels may differ. Corners at the same
  // end share that end's varyings, so values vary only along the line, perspective-correct.
  width = std::clamp(width, 1.0f, 2048.0f);
  float h = width * 0.5f;
  bool xMajor = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
  float ox = xMajor ? 0.0f : h, oy = xMajor ? h : 0.0f;
  WindowVertex a0 = a, a1 = a, b0 = b, b1 = b;
  a0.x -= ox, a0.y -= oy, a1.x += ox, a1.y += oy;
  b0.x -= ox, b0.y -= oy, b1.x += ox, b1.y += oy;
  uint32_t n = 0;
  const std::array<std::array<WindowVertex, 3>, 2> tris{{{a0, b0, b1}, {a0, b1, a1}}};
  const std::array<std::array<uint32_t, 3>, 2> ids{{{vertexA, vertexB, vertexB}, {vertexA, vertexB, vertexA}}};
  for (int i = 0; i < 2; ++i) {
    SetupTriangle t;
    if (!setupUnculled(tris[i], ids[i], provokingVertex, scissor, nullptr, t)) continue;
    t.kind = PrimitiveKind::Line;
    out[n++] = t;
  }
  return n;
}

}  // namespace pipette::pipeline
