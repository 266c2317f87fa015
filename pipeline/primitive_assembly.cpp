// Primitive assembly by GL's rules. Strips alternate winding so every triangle keeps the
// strip's orientation: triangle i is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i.
// The provoking vertex is the last vertex of each primitive by default (GL's
// LAST_VERTEX_CONVENTION), for quads the fourth.
#include "pipeline/primitive_assembly.hpp"

namespace pipette::pipeline {

namespace {

void triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t first, uint32_t last, ProvokingVertex p,
              std::vector<AssembledPrimitive>& out) {
  out.push_back({{a, b, c}, p == ProvokingVertex::First ? first : last, 3});
}

}  // namespace

void assemblePrimitives(PrimitiveTopology topology, ProvokingVertex p, std::span<const uint32_t> v,
                        std::vector<AssembledPrimitive>& out) {
  const size_t n = v.size();
  switch (topology) {
    case PrimitiveTopology::Points:
      for (size_t i = 0; i < n; ++i) out.push_back({{v[i], v[i], v[i]}, v[i], 1});
      break;
    case PrimitiveTopology::Lines:
      for (size_t i = 0; i + 1 < n; i += 2)
        out.push_back({{v[i], v[i + 1], v[i + 1]}, p == ProvokingVertex::First ? v[i] : v[i + 1], 2});
      break;
    case PrimitiveTopology::LineStrip:
      for (size_t i = 0; i + 1 < n; ++i)
        out.push_back({{v[i], v[i + 1], v[i + 1]}, p == ProvokingVertex::First ? v[i] : v[i + 1], 2});
      break;
    case PrimitiveTopology::Triangles:
      for (size_t i = 0; i + 2 < n; i += 3) triangle(v[i], v[i + 1], v[i + 2], v[i], v[i + 2], p, out);
      break;
    case PrimitiveTopology::TriangleStrip:
      for (size_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0) triangle(v[i], v[i + 1], v[i + 2], v[i], v[i + 2], p, out);
        else triangle(v[i + 1], v[i], v[i + 2], v[i], v[i + 2], p, out);
      }
      break;
    case PrimitiveTopology::TriangleFan:
      // GL: the first vertex of a fan's triangle i is vertex i+1 for the provoking rule.
      for (size_t i = 1; i + 1 < n; ++i) triangle(v[0], v[i], v[i + 1], v[i], v[i + 1], p, out);
      break;
    case PrimitiveTopology::Quads:
      for (size_t i = 0; i + 3 < n; i += 4) {
        uint32_t provokingQuad = p == ProvokingVertex::First ? v[i] : v[i + 3];
        out.push_back({{v[i], v[i + 1], v[i + 2]}, provokingQuad, 3});
        out.push_back({{v[i], v[i + 2], v[i + 3]}, provokingQuad, 3});
      }
      break;
  }
}

}  // namespace pipette::pipeline
