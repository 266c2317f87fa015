// Clipping noperspective varyings. The clipper interpolates every record component linearly
// in clip space, which is right for smooth varyings; a noperspective varying a must instead be
// linear in window space. a * w is linear in clip space exactly when a is linear in window
// space, so those components go through the clipper as a * w and are divided by each new
// vertex's w afterwards. The renderer brackets primitive set-up with premultiply/restore.
#pragma once
#include <cstdint>
#include <vector>

#include "frontend/reflection.hpp"
#include "pipeline/vertex_stage.hpp"

namespace pipette::pipeline {

class NoPerspectiveClipping {
 public:
  NoPerspectiveClipping(const VertexOutputLayout& layout, const frontend::Reflection& vertexShader);

  bool active() const { return !offsets_.empty(); }
  // Multiplies the noperspective components of vertices 0..vertexCount-1 by their clip w,
  // remembering the originals.
  void premultiply(std::vector<float>& records, uint32_t vertexCount);
  // Puts the originals back and divides the vertices the clipper appended by their w.
  void restore(std::vector<float>& records, uint32_t vertexCount) const;

 private:
  std::vector<uint32_t> offsets_;  // record float indices of noperspective components
  uint32_t stride_ = 0;
  std::vector<float> saved_;
};

}  // namespace pipette::pipeline
