// Vertex stage: attribute fetch into batch inputs, one interpreter run per kLanes vertices,
// outputs gathered from the structure-of-arrays register file into per-vertex records.
#include "pipeline/vertex_stage.hpp"

#include <algorithm>
#include <bit>

#include <spirv/unified1/spirv.hpp>

namespace pipette::pipeline {

const VaryingSlot* VertexOutputLayout::findLocation(int32_t location) const {
  for (const VaryingSlot& v : varyings)
    if (v.location == location) return &v;
  return nullptr;
}

VertexStage::VertexStage(std::shared_ptr<const interp::Module> module) : module_(module), batch_(module) {
  for (const interp::InterfaceVariable& v : module_->outputs) {
    if (v.builtIn == spv::BuiltInPosition) position_ = &v;
    else if (v.builtIn == spv::BuiltInClipDistance) clipDistance_ = &v;
    else if (v.builtIn == spv::BuiltInPointSize) pointSize_ = &v;
    else if (v.builtIn < 0) locationOutputs_.push_back(&v);
  }
  layout_.clip.clipDistanceCount = clipDistance_ ? std::min(clipDistance_->words, kMaxClipDistances) : 0;
  uint32_t offset = layout_.clip.varyingOffset();
  if (pointSize_) layout_.pointSizeOffset = int32_t(offset++);
  for (const interp::InterfaceVariable* v : locationOutputs_)
    for (const interp::InterfaceVariable::Slot& s : v->slots) {
      layout_.varyings.push_back({s.location, v->component, s.words, offset, v->name});
      offset += s.words;
    }
  layout_.clip.varyingCount = offset - layout_.clip.varyingOffset();
}

void VertexStage::fillInputs(const std::vector<VertexAttribute>& attributes, uint32_t first, uint32_t count,
                             uint32_t instance) {
  using interp::kLanes;
  for (const interp::InterfaceVariable& in : module_->inputs) {
    uint32_t* dst = batch_.words(in.memoryOffset);
    if (in.builtIn >= 0) {
      // gl_VertexIndex / gl_VertexID count from 0 (GL: the index the draw fetched);
      // gl_InstanceIndex / gl_InstanceID is the instance (no base instance); others are 0.
      bool isIndex = in.builtIn == spv::BuiltInVertexIndex || in.builtIn == spv::BuiltInVertexId;
      bool isInstance = in.builtIn == spv::BuiltInInstanceIndex || in.builtIn == spv::BuiltInInstanceId;
      for (uint32_t l = 0; l < kLanes; ++l) dst[l] = isIndex ? first + std::min(l, count - 1) : isInstance ? instance : 0u;
      continue;
    }
    for (const interp::InterfaceVariable::Slot& s : in.slots) {
      const VertexAttribute* a = nullptr;
      for (const VertexAttribute& cand : attributes)
        if (cand.location == s.location) a = &cand;
      for (uint32_t c = 0; c < s.words; ++c) {
        uint32_t fallback = (c == 3 && in.scalar == interp::ScalarKind::Float) ? std::bit_cast<uint32_t>(1.0f) : (c == 3 ? 1u : 0u);
        uint32_t* comp = dst + (s.firstWord + c) * kLanes;
        for (uint32_t l = 0; l < kLanes; ++l) {
          // Lanes past `count` repeat the last vertex: they run but are never read. Instanced
          // attributes read element instance / divisor instead of the vertex's.
          size_t vtx = a && a->divisor ? instance / a->divisor : first + std::min(l, count - 1);
          bool have = a && c < a->components && (vtx + 1) * a->components <= a->words.size();
          comp[l] = have ? a->words[vtx * a->components + c] : fallback;
        }
      }
    }
  }
}

void VertexStage::readOutputs(uint32_t first, uint32_t count, size_t recordBase, float* records) const {
  using interp::kLanes;
  const uint32_t stride = layout_.clip.stride();
  auto copy = [&](const interp::InterfaceVariable* v, uint32_t firstWord, uint32_t words, uint32_t offset) {
    const uint32_t* src = batch_.words(v->memoryOffset + firstWord * kLanes);
    for (uint32_t l = 0; l < count; ++l)
      for (uint32_t c = 0; c < words; ++c)
        records[(recordBase + first + l) * stride + offset + c] = std::bit_cast<float>(src[c * kLanes + l]);
  };
  if (position_) copy(position_, 0, 4, 0);
  if (clipDistance_) copy(clipDistance_, 0, layout_.clip.clipDistanceCount, 4);
  if (pointSize_) copy(pointSize_, 0, 1, uint32_t(layout_.pointSizeOffset));
  size_t slot = 0;
  for (const interp::InterfaceVariable* v : locationOutputs_)
    for (const interp::InterfaceVariable::Slot& s : v->slots) copy(v, s.firstWord, s.words, layout_.varyings[slot++].offset);
}

interp::RunResult VertexStage::run(const std::vector<VertexAttribute>& attributes, uint32_t vertexCount,
                                   std::vector<float>& records, uint32_t instanceCount) {
  // A vertex whose shader never writes gl_Position is at the clip-space origin, w = 0: the
  // clipper's w guard then drops it.
  records.assign(size_t(vertexCount) * instanceCount * layout_.clip.stride(), 0.0f);
  return shadeRange(attributes, vertexCount, instanceCount, 0, vertexCount, records.data());
}

interp::RunResult VertexStage::shadeRange(const std::vector<VertexAttribute>& attributes, uint32_t vertexCount,
                                          uint32_t instanceCount, uint32_t begin, uint32_t end, float* records,
                                          DrawCapture* capture) {
  using interp::kLanes;
  for (uint32_t instance = 0; instance < instanceCount; ++instance)
    for (uint32_t first = begin; first < end; first += uint32_t(kLanes)) {
      uint32_t count = std::min(uint32_t(kLanes), end - first);
      fillInputs(attributes, first, count, instance);
      interp::LaneMask lanes = count == kLanes ? interp::kAllLanes : (1u << count) - 1u;
      const bool hooked = capture && instance == 0 && capture->wantsVertex(first, count);
      if (hooked) batch_.setDebugHook(capture->attach(module_, capture->vertexIndex() - first));
      interp::RunResult r = batch_.run(lanes);
      if (hooked) {
        batch_.setDebugHook(nullptr);
        capture->detach(r);
      }
      if (!r.ok) return r;
      readOutputs(first, count, size_t(instance) * vertexCount, records);
      if (hooked) {
        const float* record = records + (size_t(instance) * vertexCount + capture->vertexIndex()) * layout_.clip.stride();
        capture->setVertexPosition(glm::vec4(record[0], record[1], record[2], record[3]));
      }
    }
  return {};
}

}  // namespace pipette::pipeline
