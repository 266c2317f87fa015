// Clamping of the lowered legacy colour outputs (pipette_FrontColor and friends) in the
// vertex records, before clipping and interpolation see them.
#include "pipeline/vertex_color_clamp.hpp"

#include <algorithm>
#include <string_view>

namespace pipette::pipeline {

namespace {

bool isLegacyColor(std::string_view name) {
  return name == "pipette_FrontColor" || name == "pipette_BackColor" || name == "pipette_FrontSecondaryColor" ||
         name == "pipette_BackSecondaryColor";
}

}  // namespace

void clampVertexColors(const VertexOutputLayout& layout, uint32_t vertexCount, std::vector<float>& records) {
  const uint32_t stride = layout.clip.stride();
  for (const VaryingSlot& slot : layout.varyings) {
    if (!isLegacyColor(slot.name)) continue;
    for (uint32_t v = 0; v < vertexCount; ++v) {
      float* r = records.data() + size_t(v) * stride + slot.offset;
      for (uint32_t c = 0; c < slot.words; ++c) r[c] = std::clamp(r[c], 0.0f, 1.0f);
    }
  }
}

}  // namespace pipette::pipeline
