// Primitive assembly: a vertex sequence and a topology become points, lines and triangles,
// each with its provoking vertex (the one whose values `flat` varyings take).
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/state.hpp"

namespace pipette::pipeline {

struct AssembledPrimitive {
  std::array<uint32_t, 3> vertex{};  // vertex numbers (indices into the shaded vertices)
  uint32_t provoking = 0;            // one of vertex[]
  uint8_t vertexCount = 3;           // 1 point, 2 line, 3 triangle
};

// Appends the primitives of `topology` over `vertices` to `out`; incomplete trailing
// primitives are dropped, as GL does.
void assemblePrimitives(PrimitiveTopology topology, ProvokingVertex provoking, std::span<const uint32_t> vertices,
                        std::vector<AssembledPrimitive>& out);

}  // namespace pipette::pipeline
