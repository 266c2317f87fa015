// The renderer: the only place that knows the order of the pipeline's stages. One draw call
// goes vertex fetch -> vertex stage -> primitive assembly -> clipping -> triangle setup ->
// tiled rasterization -> early depth -> fragment stage -> late depth -> blending, into a
// Framebuffer. Tiles own disjoint pixels and keep submission order inside, so the image is
// byte-identical for any thread count.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "interpreter/image_interface.hpp"
#include "pipeline/draw_capture.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/program.hpp"
#include "pipeline/state.hpp"
#include "pipeline/vertex_fetch.hpp"

namespace pipette::pipeline {

// Uniform block bytes for one stage, laid out per that stage's reflection (UniformData).
struct UniformBinding {
  uint32_t set = 0, binding = 0;
  std::vector<uint8_t> bytes;
};

struct ImageBinding {
  uint32_t set = 0, binding = 0, arrayIndex = 0;
  const interp::SampledImage* image = nullptr;
};

struct DrawCall {
  const ShaderProgram* program = nullptr;
  std::vector<AttributeStream> attributes;
  std::vector<uint32_t> indices;  // empty: vertices firstVertex .. firstVertex+vertexCount-1
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;       // vertices (non-indexed) or indices used (indexed; 0 = all)
  uint32_t instanceCount = 1;     // each instance runs the vertex stage with its gl_InstanceID
  DrawState state;
  std::vector<UniformBinding> vertexUniforms, fragmentUniforms;
  std::vector<ImageBinding> vertexImages, fragmentImages;
  // Legacy user clip planes (eye space) for vertex shaders that write gl_ClipVertex; the
  // enabled ones are state.raster.clipDistancesEnabled.
  std::array<glm::vec4, kMaxClipDistances> clipPlanes{};
};

struct DrawStats {
  uint64_t verticesShaded = 0;
  uint64_t primitivesAssembled = 0;
  uint64_t trianglesRasterized = 0;  // after clipping and culling
  uint64_t fragmentsShaded = 0;      // covered lanes that ran the fragment shader
  uint64_t fragmentsWritten = 0;     // passed depth and discard
};

struct DrawResult {
  bool ok = true;
  std::string error;  // "student.frag:12: the shader ran past its budget ..." and the like
  DrawStats stats;
};

class Renderer {
 public:
  explicit Renderer(unsigned threads = 1);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  unsigned threads() const { return threads_; }
  // Per-invocation instruction budget for both stages.
  void setInstructionBudget(uint64_t perInvocation) { budget_ = perInvocation; }
  // Teaching view: when set (width*height counters), every shaded fragment adds one.
  void setOverdrawCounters(std::vector<uint32_t>* counters) { overdraw_ = counters; }
  // Debug runs (draw_capture.hpp): every following draw reports the fragments at the
  // capture's pixel and records the chosen invocation; null (the default) for none. With a
  // fragment capture, depth is tested after shading (the same pixels: early depth is only
  // used where the shader cannot change the outcome), so depth-failed fragments are shaded
  // and can be debugged too.
  void setCapture(DrawCapture* capture) { capture_ = capture; }

  DrawResult draw(const DrawCall& call, Framebuffer& framebuffer);

  struct Scratch;  // per-draw arrays (defined in renderer.cpp)

 private:
  unsigned threads_;
  uint64_t budget_ = 1'000'000;
  std::vector<uint32_t>* overdraw_ = nullptr;
  DrawCapture* capture_ = nullptr;
  std::unique_ptr<Scratch> scratch_;  // per-draw arrays, reused across draws
};

}  // namespace pipette::pipeline
