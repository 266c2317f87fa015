// Vertex fetch: the draw's vertex ids and the attribute streams bound to the vertex shader.
#include "pipeline/vertex_fetch.hpp"

#include <algorithm>
#include <bit>

namespace pipette::pipeline {

VertexAttribute VertexAttribute::fromFloats(int32_t location, uint32_t components, const std::vector<float>& values) {
  VertexAttribute a;
  a.location = location;
  a.components = components;
  a.setFloats(values);
  return a;
}

void VertexAttribute::setFloats(std::span<const float> values) {
  words.resize(values.size());
  std::transform(values.begin(), values.end(), words.begin(), [](float f) { return std::bit_cast<uint32_t>(f); });
}

uint32_t fetchVertexIds(std::span<const uint32_t> indices, uint32_t firstVertex, uint32_t vertexCount,
                        std::vector<uint32_t>& ids) {
  ids.clear();
  if (indices.empty()) {
    for (uint32_t i = 0; i < vertexCount; ++i) ids.push_back(firstVertex + i);
    return firstVertex + vertexCount;
  }
  const size_t n = vertexCount ? std::min<size_t>(vertexCount, indices.size()) : indices.size();
  ids.assign(indices.begin(), indices.begin() + n);
  uint32_t count = 0;
  for (uint32_t i : ids) count = std::max(count, i + 1);
  return count;
}

void bindAttributes(std::span<const AttributeStream> streams, const interp::Module& vertexShader,
                    std::vector<VertexAttribute>& out) {
  size_t n = 0;
  for (const AttributeStream& s : streams) {
    int32_t location = s.location;
    if (!s.name.empty())
      if (const interp::InterfaceVariable* in = vertexShader.findInput(s.name)) location = in->location;
    if (location < 0) continue;
    if (out.size() <= n) out.emplace_back();
    VertexAttribute& a = out[n++];
    a.location = location;
    a.components = s.components;
    a.divisor = s.divisor;
    if (s.integer) a.words.assign(s.ints.begin(), s.ints.end());
    else a.setFloats(s.floats);
  }
  out.resize(n);
}

}  // namespace pipette::pipeline
