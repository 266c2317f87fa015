// Triangle setup: from clip space to window space (perspective divide, viewport, depth range),
// facing and culling, then the fixed-point edge functions the rasterizer tests and the plane
// equations interpolation evaluates. Points and lines are set up as pairs of triangles.
#pragma once
#include <array>
#include <cstdint>
#include <optional>

#include "pipeline/state.hpp"

namespace pipette::pipeline {

// Window coordinates carry 8 fractional bits (1/256 pixel), as in Mesa's softpipe/llvmpipe.
constexpr int32_t kSubPixelBits = 8;
constexpr int32_t kSubPixelScale = 1 << kSubPixelBits;
// Window coordinates are clamped to +-kMaxWindowCoordinate before snapping, so fixed-point
// coordinates fit 24 bits and edge-function products fit easily in 64.
constexpr float kMaxWindowCoordinate = 32768.0f;

// A vertex after the perspective divide and the viewport transform.
struct WindowVertex {
  float x = 0, y = 0;     // windowPosition, pixels, y up (GL: pixel (0,0) is the bottom-left)
  float z = 0;            // window depth, in [nearValue, farValue]
  float oneOverW = 1;     // 1 / clipPosition.w: becomes gl_FragCoord.w
};

// ndc = clipPosition.xyz / w; window x = (ndc.x + 1) width/2 + x0, y likewise,
// z = ndc.z (far - near)/2 + (near + far)/2.
WindowVertex toWindow(const float* clipPosition, const Viewport& viewport, const DepthRange& depthRange);

// E(X, Y) = a X + b Y + c at fixed-point window coordinates; a pixel is covered when E >= 0
// at its centre for all three edges. The top-left bias is folded into c.
// |a| and |b| are differences of 24-bit coordinates, so they fit 32 bits; c needs 64.
struct EdgeFunction {
  int32_t a = 0, b = 0;
  int64_t c = 0;
  int64_t at(int64_t X, int64_t Y) const { return a * X + b * Y + c; }
};

// f(x, y) = value + dx (x - refX) + dy (y - refY), with the triangle's reference point.
struct PlaneEquation {
  float dx = 0, dy = 0, value = 0;
};

// Pixels inclusive: the scissor (framebuffer intersected with viewport) a primitive is kept in.
struct ScissorRect {
  int32_t minX = 0, minY = 0, maxX = -1, maxY = -1;
};
ScissorRect makeScissor(uint32_t framebufferWidth, uint32_t framebufferHeight, const Viewport& viewport);

enum class PrimitiveKind : uint8_t { Triangle, Line, Point };

struct SetupTriangle {
  std::array<EdgeFunction, 3> edges;       // edge i is opposite vertex i
  int32_t minX = 0, minY = 0, maxX = -1, maxY = -1;  // covered pixels lie inside (inclusive)
  float refX = 0, refY = 0;                // vertex 0's snapped window position
  // Screen-linear barycentrics of vertices 1 and 2 (vertex 0's is 1 - l1 - l2).
  PlaneEquation lambda1, lambda2;
  PlaneEquation z;                         // window depth: linear in screen space
  PlaneEquation oneOverW;                  // 1/w: linear in screen space (w itself is not)
  std::array<float, 3> vertexOneOverW{};
  std::array<uint32_t, 3> vertex{};        // where each corner's varyings are (caller's indices)
  uint32_t provokingVertex = 0;            // whose values `flat` varyings take
  uint32_t primitive = 0;                  // the draw's primitive it comes from (assembly order)
  bool frontFacing = true;                 // gl_FrontFacing (always true for points and lines)
  PrimitiveKind kind = PrimitiveKind::Triangle;
  float pointX = 0, pointY = 0, pointSize = 0;  // points: centre and size, for gl_PointCoord
};

// Sets up triangle v0 v1 v2 (window space; vertex[i] names each one's varyings). Returns
// nothing when it is culled, degenerate, non-finite, or covers no pixel of the scissor.
std::optional<SetupTriangle> setupTriangle(const std::array<WindowVertex, 3>& v, const std::array<uint32_t, 3>& vertex,
                                           uint32_t provokingVertex, const RasterState& raster,
                                           const ScissorRect& scissor);
// The same into `out`, which must be default-constructed (the renderer sets triangles up in
// place at the end of its list); false when there is nothing to draw.
bool setupTriangleInto(const std::array<WindowVertex, 3>& v, const std::array<uint32_t, 3>& vertex,
                       uint32_t provokingVertex, const RasterState& raster, const ScissorRect& scissor,
                       SetupTriangle& out);

// A point of `size` pixels: the square centred on it, as two triangles.
uint32_t setupPoint(const WindowVertex& center, float size, uint32_t vertex, const ScissorRect& scissor,
                    std::array<SetupTriangle, 2>& out);
// A line of `width` pixels from a to b, as a parallelogram of two triangles (see the .cpp for
// how this approximates GL's diamond-exit rule). Returns how many triangles were written.
uint32_t setupLine(const WindowVertex& a, const WindowVertex& b, float width, uint32_t vertexA, uint32_t vertexB,
                   uint32_t provokingVertex, const ScissorRect& scissor, std::array<SetupTriangle, 2>& out);

}  // namespace pipette::pipeline
