// gl_ClipVertex (or gl_Position) -> gl_ClipDistance: the record is widened by kMaxClipDistances floats after the
// position, and each enabled plane's distance dot(plane, clipVertex) is stored there (disabled
// planes get 0, and the clipper ignores them).
#include "pipeline/clip_vertex.hpp"

#include <glm/geometric.hpp>

namespace pipette::pipeline {

namespace {

constexpr const char* kClipVertexName = "pipette_ClipVertex";

const VaryingSlot* findClipVertex(const VertexOutputLayout& layout) {
  for (const VaryingSlot& v : layout.varyings)
    if (v.name == kClipVertexName && v.words == 4) return &v;
  return nullptr;
}

}  // namespace

bool applyClipVertex(const std::array<glm::vec4, kMaxClipDistances>& planes, uint8_t enabledPlanes,
                     bool writesClipDistance, uint32_t vertexCount, VertexOutputLayout& layout, std::vector<float>& records) {
  if (!enabledPlanes || writesClipDistance) return false;
  // GLSL 1.30, 7.1: with no static write to gl_ClipVertex or gl_ClipDistance, gl_Position is
  // compared against the user clip planes.
  const VaryingSlot* clipVertex = findClipVertex(layout);
  const uint32_t oldStride = layout.clip.stride();
  const uint32_t oldVaryings = layout.clip.varyingOffset();
  const uint32_t clipVertexOffset = clipVertex ? clipVertex->offset : 0;
  // The unwritten gl_ClipDistance slots (declared by gl_PerVertex) are replaced.
  const int32_t shift = int32_t(kMaxClipDistances) - int32_t(layout.clip.clipDistanceCount);
  VertexOutputLayout widened = layout;
  widened.clip.clipDistanceCount = kMaxClipDistances;
  for (VaryingSlot& v : widened.varyings) v.offset = uint32_t(int32_t(v.offset) + shift);
  if (widened.pointSizeOffset >= 0) widened.pointSizeOffset += shift;
  const uint32_t newStride = widened.clip.stride();
  std::vector<float> out(size_t(vertexCount) * newStride, 0.0f);
  for (uint32_t v = 0; v < vertexCount; ++v) {
    const float* src = records.data() + size_t(v) * oldStride;
    float* dst = out.data() + size_t(v) * newStride;
    for (uint32_t c = 0; c < 4; ++c) dst[c] = src[c];
    const glm::vec4 eye(src[clipVertexOffset], src[clipVertexOffset + 1], src[clipVertexOffset + 2],
                        src[clipVertexOffset + 3]);
    for (uint32_t i = 0; i < kMaxClipDistances; ++i)
      dst[4 + i] = (enabledPlanes >> i) & 1u ? glm::dot(planes[i], eye) : 0.0f;
    for (uint32_t c = oldVaryings; c < oldStride; ++c) dst[int32_t(c) + shift] = src[c];
  }
  records = std::move(out);
  layout = std::move(widened);
  return true;
}

}  // namespace pipette::pipeline
