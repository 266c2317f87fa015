// The vertex stage: feeds vertex attributes (by location), gl_VertexIndex and
// gl_InstanceIndex into the interpreter kLanes vertices a batch, instance after instance, and
// collects gl_Position, gl_ClipDistance, gl_PointSize and the location outputs into one float
// record per vertex, in the clipper's layout.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/batch.hpp"
#include "interpreter/module.hpp"
#include "pipeline/clipper.hpp"
#include "pipeline/draw_capture.hpp"
#include "pipeline/vertex_fetch.hpp"

namespace pipette::pipeline {

// Where a vertex output landed in the record: `words` words from `offset`.
struct VaryingSlot {
  int32_t location = 0;
  uint32_t component = 0;
  uint32_t words = 0;
  uint32_t offset = 0;  // float index into the vertex record
  std::string name;
};

// The record: ClipVertexLayout (position, clip distances, then varyings), where the varyings
// region holds gl_PointSize first (when written) and then every location output.
struct VertexOutputLayout {
  ClipVertexLayout clip;
  int32_t pointSizeOffset = -1;  // float index, or -1 when the shader does not write it
  std::vector<VaryingSlot> varyings;
  const VaryingSlot* findLocation(int32_t location) const;
};

class alignas(interp::kCacheLine) VertexStage {  // one per worker thread: see FragmentStage
 public:
  explicit VertexStage(std::shared_ptr<const interp::Module> module);

  const VertexOutputLayout& layout() const { return layout_; }
  // For binding uniforms and images before run().
  interp::Batch& batch() { return batch_; }

  // Shades vertices 0 .. vertexCount-1 of instances 0 .. instanceCount-1 into `records`
  // (instanceCount * vertexCount * stride floats; vertex v of instance i is record
  // i * vertexCount + v). Stops at the first batch that fails (instruction budget) and
  // returns its error.
  interp::RunResult run(const std::vector<VertexAttribute>& attributes, uint32_t vertexCount,
                        std::vector<float>& records, uint32_t instanceCount = 1);
  // The part of run() for vertices begin .. end-1 of every instance, into `records` already
  // sized (and zeroed) for all of them: disjoint ranges can be shaded on separate threads,
  // each by its own VertexStage. A vertex capture (a debug run) records its vertex of
  // instance 0 when that vertex is in the range.
  interp::RunResult shadeRange(const std::vector<VertexAttribute>& attributes, uint32_t vertexCount,
                               uint32_t instanceCount, uint32_t begin, uint32_t end, float* records,
                               DrawCapture* capture = nullptr);

 private:
  void fillInputs(const std::vector<VertexAttribute>& attributes, uint32_t first, uint32_t count, uint32_t instance);
  void readOutputs(uint32_t first, uint32_t count, size_t recordBase, float* records) const;

  std::shared_ptr<const interp::Module> module_;
  interp::Batch batch_;
  VertexOutputLayout layout_;
  const interp::InterfaceVariable* position_ = nullptr;
  const interp::InterfaceVariable* clipDistance_ = nullptr;
  const interp::InterfaceVariable* pointSize_ = nullptr;
  std::vector<const interp::InterfaceVariable*> locationOutputs_;
};

}  // namespace pipette::pipeline
