// On an edge, clip-space interpolation at t gives (a w)(t) / w(t) = a0 + (t w1 / w(t)) (a1 - a0),
// and t w1 / w(t) is exactly the window-space parameter of the crossing point.
#include "pipeline/noperspective_clip.hpp"

namespace pipette::pipeline {

namespace {

// A user interface block is one record variable; its members are found by location.
bool inBlockAt(const frontend::StageVariable& out, int32_t location) {
  return out.memberIndex >= 0 && out.builtIn.empty() && out.location >= 0 && location >= out.location &&
         location < out.location + out.locationCount;
}

}  // namespace

NoPerspectiveClipping::NoPerspectiveClipping(const VertexOutputLayout& layout, const frontend::Reflection& vs)
    : stride_(layout.clip.stride()) {
  for (const VaryingSlot& slot : layout.varyings)
    for (const frontend::StageVariable& out : vs.outputs)
      if (out.interpolation == frontend::Interpolation::NoPerspective && (out.name == slot.name || inBlockAt(out, slot.location)))
        for (uint32_t c = 0; c < slot.words; ++c) offsets_.push_back(slot.offset + c);
}

void NoPerspectiveClipping::premultiply(std::vector<float>& records, uint32_t vertexCount) {
  if (!active()) return;
  saved_.assign(size_t(vertexCount) * offsets_.size(), 0.0f);
  for (uint32_t v = 0; v < vertexCount; ++v) {
    float* r = records.data() + size_t(v) * stride_;
    for (size_t i = 0; i < offsets_.size(); ++i) {
      saved_[size_t(v) * offsets_.size() + i] = r[offsets_[i]];
      r[offsets_[i]] *= r[3];
    }
  }
}

void NoPerspectiveClipping::restore(std::vector<float>& records, uint32_t vertexCount) const {
  if (!active()) return;
  const size_t total = records.size() / stride_;
  for (size_t v = 0; v < total; ++v) {
    float* r = records.data() + v * stride_;
    for (size_t i = 0; i < offsets_.size(); ++i)
      r[offsets_[i]] = v < vertexCount ? saved_[v * offsets_.size() + i] : (r[3] != 0.0f ? r[offsets_[i]] / r[3] : 0.0f);
  }
}

}  // namespace pipette::pipeline
