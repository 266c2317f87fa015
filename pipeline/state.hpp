// The draw state of the fixed-function stages as plain structs: primitive topology, rasterizer
// state (culling, facing, provoking vertex, point/line size, user clip planes), viewport and
// depth range, depth test, blending and colour write masks. No behaviour lives here.
#pragma once
#include <array>
#include <cstdint>

#include <glm/vec4.hpp>

namespace pipette::pipeline {

constexpr uint32_t kMaxColorTargets = 8;
constexpr uint32_t kMaxClipDistances = 8;

enum class PrimitiveTopology : uint8_t {
  Points,
  Lines,
  LineStrip,
  Triangles,
  TriangleStrip,
  TriangleFan,
  Quads,  // legacy GL_QUADS (piglit): each 4 vertices are the triangles 0 1 2 and 0 2 3
};

// Which vertex of a primitive supplies `flat` varyings (glProvokingVertex).
enum class ProvokingVertex : uint8_t { Last, First };

enum class CullMode : uint8_t { None, Front, Back, FrontAndBack };

// Winding (in window coordinates, y up) that makes a triangle front-facing (glFrontFace).
enum class FrontFace : uint8_t { CounterClockwise, Clockwise };

// glViewport: window x = (ndc.x + 1) * width / 2 + x, likewise y.
struct Viewport {
  float x = 0.0f, y = 0.0f;
  float width = 0.0f, height = 0.0f;
};

// glDepthRange: window z = ndc.z * (farValue - nearValue) / 2 + (nearValue + farValue) / 2.
struct DepthRange {
  float nearValue = 0.0f;
  float farValue = 1.0f;
};

// The eight GL comparison functions; the fragment value is on the left (fragment < stored).
enum class CompareFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

struct DepthState {
  bool testEnable = false;
  CompareFunc func = CompareFunc::Less;
  bool writeMask = true;     // glDepthMask
  float clearValue = 1.0f;   // glClearDepth
};

enum class BlendEquation : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

enum class BlendFactor : uint8_t {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColor,
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate,  // (f, f, f, 1) with f = min(As, 1 - Ad)
};

// glBlendEquationSeparate + glBlendFuncSeparate for one colour target. The defaults are GL's
// (ONE, ZERO, ADD), which with blending disabled or enabled leaves the source colour.
struct BlendState {
  bool enable = false;
  BlendEquation rgbEquation = BlendEquation::Add;
  BlendEquation alphaEquation = BlendEquation::Add;
  BlendFactor srcRgb = BlendFactor::One;
  BlendFactor dstRgb = BlendFactor::Zero;
  BlendFactor srcAlpha = BlendFactor::One;
  BlendFactor dstAlpha = BlendFactor::Zero;
};

// glColorMask for one target: bit 0 red, 1 green, 2 blue, 3 alpha.
using ColorWriteMask = uint8_t;
constexpr ColorWriteMask kColorWriteAll = 0xF;

struct RasterState {
  CullMode cullMode = CullMode::None;
  FrontFace frontFace = FrontFace::CounterClockwise;
  ProvokingVertex provokingVertex = ProvokingVertex::Last;
  float pointSize = 1.0f;   // glPointSize, when the vertex shader does not write gl_PointSize
  bool programPointSize = false;  // GL_PROGRAM_POINT_SIZE: use gl_PointSize from the shader
  float lineWidth = 1.0f;   // glLineWidth
  uint8_t clipDistancesEnabled = 0;  // bit i: GL_CLIP_DISTANCEi / GL_CLIP_PLANEi enabled
  bool twoSidedColor = false;  // GL_VERTEX_PROGRAM_TWO_SIDE: back faces read gl_BackColor
  bool flatShade = false;      // glShadeModel(GL_FLAT): colours from the provoking vertex
};

struct ColorTargetState {
  BlendState blend;
  ColorWriteMask writeMask = kColorWriteAll;
};

// Everything a draw call needs besides shaders, buffers and the framebuffer itself.
struct DrawState {
  PrimitiveTopology topology = PrimitiveTopology::Triangles;
  RasterState raster;
  Viewport viewport;
  DepthRange depthRange;
  DepthState depth;
  std::array<ColorTargetState, kMaxColorTargets> targets{};
  glm::vec4 blendConstant{0.0f};     // glBlendColor
  glm::vec4 colorClearValue{0.0f};   // glClearColor
};

}  // namespace pipette::pipeline
