// Vertex fetch, the pipeline's first step: which vertices a draw reads (its index list, or a
// run of consecutive vertices), and which attribute stream feeds each vertex shader input (by
// name, else by location), as the VertexAttributes the vertex stage reads by location.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "interpreter/module.hpp"

namespace pipette::pipeline {

// One vertex attribute stream as a draw call gives it, bound to the vertex shader input of the
// same name, or to `location` when no input has that name (or the name is empty).
struct AttributeStream {
  std::string name;
  int32_t location = -1;
  uint32_t components = 4;
  bool integer = false;             // values are int bits (ivec inputs); else floats
  uint32_t divisor = 0;             // instanced: element instance / divisor (glVertexAttribDivisor)
  std::vector<float> floats;        // vertexCount * components
  std::vector<int32_t> ints;        // when integer
};

// One attribute stream as the vertex stage reads it: `components` 32-bit words a vertex (float
// bits, or int bits for integer inputs) at a shader input location. Components the shader
// reads beyond them default to (0, 0, 0, 1), as in GL.
struct VertexAttribute {
  int32_t location = 0;
  uint32_t components = 4;
  uint32_t divisor = 0;         // glVertexAttribDivisor: 0 per vertex, n: advances every n instances
  std::vector<uint32_t> words;  // vertexCount * components
  static VertexAttribute fromFloats(int32_t location, uint32_t components, const std::vector<float>& values);
  // `words` become the float bits of `values`, reusing their capacity.
  void setFloats(std::span<const float> values);
};

// The vertices a draw's primitives use, in order, into `ids` (reusing its capacity): the first
// `vertexCount` indices (every index when it is 0), or without indices the vertices
// firstVertex .. firstVertex + vertexCount - 1. Returns how many vertices the vertex stage
// shades per instance: one past the highest id, so that an id is also its record's number.
uint32_t fetchVertexIds(std::span<const uint32_t> indices, uint32_t firstVertex, uint32_t vertexCount,
                        std::vector<uint32_t>& ids);

// The streams that feed an input of `vertexShader`, as VertexAttributes at that input's
// location, into `out` in place (its arrays keep their capacity from the previous draw).
// Streams that feed no input are left out.
void bindAttributes(std::span<const AttributeStream> streams, const interp::Module& vertexShader,
                    std::vector<VertexAttribute>& out);

}  // namespace pipette::pipeline
