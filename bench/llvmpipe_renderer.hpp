// The anchor Pipette is measured against: Mesa's llvmpipe driven headless through EGL's
// surfaceless platform, an OpenGL 3.3 core context rendering into an RGBA8 + depth24 FBO
// (reference.md, "Performance anchors"). Used only by the benchmark.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pipette::bench {

struct GlMesh {
  std::vector<float> positions, normals, colors;  // 3 floats a vertex each
  std::vector<uint32_t> indices;
};

struct GlUniform {
  std::string name;
  std::vector<float> values;  // 1 (float), 2 (vec2), 3 (vec3), 9 (mat3), 16 (mat4)
};

// One mip level of an RGBA texture, 4 floats a texel, bottom row first (a view, not a copy).
struct GlTextureLevel {
  int32_t width = 0, height = 0;
  const float* rgba = nullptr;
};

class LlvmpipeRenderer {
 public:
  // Creates the context; on failure `error()` says why (no EGL, no llvmpipe, ...).
  LlvmpipeRenderer(uint32_t width, uint32_t height);
  ~LlvmpipeRenderer();
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::string rendererName() const;

  bool setProgram(const std::string& vertexSource, const std::string& fragmentSource);
  void setMesh(const GlMesh& mesh);
  void setUniforms(const std::vector<GlUniform>& uniforms);
  // A mipmapped RGBA8 2D texture on texture unit `unit`, sampled trilinearly with repeat,
  // bound to the sampler uniform `sampler`.
  void setTexture(uint32_t unit, const std::string& sampler, const std::vector<GlTextureLevel>& levels);
  // Clears, draws the mesh, glFinish(); returns milliseconds.
  double drawFrame();
  std::vector<uint8_t> readRgba8() const;  // bottom row first, like Pipette's framebuffer

 private:
  struct State;
  std::unique_ptr<State> s_;
  std::string error_;
};

}  // namespace pipette::bench
