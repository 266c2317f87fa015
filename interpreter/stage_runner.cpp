// StageRunner: host-side arrays of inputs and outputs, moved in and out of a Batch per
// kLanes invocations.
#include "interpreter/stage_runner.hpp"

#include <cstring>

namespace pipette::interp {

namespace {

uint32_t toWord(float v, ScalarKind kind) {
  uint32_t w;
  switch (kind) {
    case ScalarKind::Int: { int32_t i = static_cast<int32_t>(v); std::memcpy(&w, &i, 4); return w; }
    case ScalarKind::UInt: return static_cast<uint32_t>(v);
    case ScalarKind::Bool: return v != 0.0f ? 1u : 0u;
    default: std::memcpy(&w, &v, 4); return w;
  }
}

float fromWord(uint32_t w, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Int: { int32_t i; std::memcpy(&i, &w, 4); return static_cast<float>(i); }
    case ScalarKind::UInt: case ScalarKind::Bool: return static_cast<float>(w);
    default: { float f; std::memcpy(&f, &w, 4); return f; }
  }
}

}  // namespace

StageRunner::StageRunner(std::shared_ptr<const Module> module)
    : module_(module), batch_(module) {
  inputs_.resize(module_->inputs.size());
  outputs_.resize(module_->outputs.size());
}

void StageRunner::resize(uint32_t invocations) {
  invocations_ = invocations;
  for (size_t i = 0; i < inputs_.size(); ++i)
    inputs_[i].words.assign(size_t(invocations) * module_->inputs[i].words, 0);
  for (size_t i = 0; i < outputs_.size(); ++i)
    outputs_[i].words.assign(size_t(invocations) * module_->outputs[i].words, 0);
  discarded_.assign(invocations, 0);
}

void StageRunner::setInputWords(const InterfaceVariable& v, uint32_t invocation,
                                std::span<const uint32_t> words) {
  size_t index = &v - module_->inputs.data();
  if (index >= inputs_.size() || invocation >= invocations_) return;
  uint32_t* dst = inputs_[index].words.data() + size_t(invocation) * v.words;
  for (size_t c = 0; c < words.size() && c < v.words; ++c) dst[c] = words[c];
}

bool StageRunner::setInput(std::string_view name, uint32_t invocation,
                           std::span<const float> values, std::string* error) {
  const InterfaceVariable* v = module_->findInput(name);
  if (!v) {
    if (error) {
      *error = "the shader has no input '" + std::string(name) + "'; its inputs are:";
      for (const InterfaceVariable& in : module_->inputs)
        if (!in.name.empty()) *error += " " + in.name;
    }
    return false;
  }
  if (values.size() != v->words) {
    if (error) *error = "input '" + std::string(name) + "' has " + std::to_string(v->words) +
                        " components, " + std::to_string(values.size()) + " given";
    return false;
  }
  std::vector<uint32_t> words;
  for (float f : values) words.push_back(toWord(f, v->scalar));
  setInputWords(*v, invocation, words);
  return true;
}

bool StageRunner::setBuiltIn(int32_t builtIn, uint32_t invocation, std::span<const float> values) {
  const InterfaceVariable* v = module_->findBuiltIn(false, builtIn);
  if (!v) return false;
  std::vector<uint32_t> words;
  for (float f : values) words.push_back(toWord(f, v->scalar));
  setInputWords(*v, invocation, words);
  return true;
}

void StageRunner::bindBuffer(uint32_t set, uint32_t binding, std::span<const std::byte> bytes) {
  batch_.bindBuffer(set, binding, bytes);
}

void StageRunner::bindImage(uint32_t set, uint32_t binding, uint32_t arrayIndex,
                            const SampledImage* image) {
  batch_.bindImage(set, binding, arrayIndex, image);
}

RunResult StageRunner::run() {
  const Module& m = *module_;
  for (uint32_t first = 0; first < invocations_; first += kLanes) {
    uint32_t count = std::min<uint32_t>(kLanes, invocations_ - first);
    LaneMask lanes = count == kLanes ? kAllLanes : ((1u << count) - 1u);
    for (size_t i = 0; i < m.inputs.size(); ++i) {
      const InterfaceVariable& v = m.inputs[i];
      uint32_t* dst = batch_.words(v.memoryOffset);
      for (uint32_t l = 0; l < count; ++l)
        for (uint32_t c = 0; c < v.words; ++c)
          dst[c * kLanes + l] = inputs_[i].words[size_t(first + l) * v.words + c];
    }
    RunResult r = batch_.run(lanes);
    if (!r.ok) return r;
    for (size_t i = 0; i < m.outputs.size(); ++i) {
      const InterfaceVariable& v = m.outputs[i];
      const uint32_t* src = batch_.words(v.memoryOffset);
      for (uint32_t l = 0; l < count; ++l)
        for (uint32_t c = 0; c < v.words; ++c)
          outputs_[i].words[size_t(first + l) * v.words + c] = src[c * kLanes + l];
    }
    for (uint32_t l = 0; l < count; ++l) discarded_[first + l] = laneIn(batch_.discardedLanes(), l);
  }
  return {};
}

std::vector<uint32_t> StageRunner::outputWords(const InterfaceVariable& v, uint32_t invocation) const {
  size_t index = &v - module_->outputs.data();
  if (index >= outputs_.size() || invocation >= invocations_) return {};
  const uint32_t* src = outputs_[index].words.data() + size_t(invocation) * v.words;
  return std::vector<uint32_t>(src, src + v.words);
}

std::vector<float> StageRunner::output(std::string_view name, uint32_t invocation) const {
  const InterfaceVariable* v = module_->findOutput(name);
  if (!v) return {};
  std::vector<float> out;
  for (uint32_t w : outputWords(*v, invocation)) out.push_back(fromWord(w, v->scalar));
  return out;
}

std::vector<float> StageRunner::builtInOutput(int32_t builtIn, uint32_t invocation) const {
  const InterfaceVariable* v = module_->findBuiltIn(true, builtIn);
  if (!v) return {};
  std::vector<float> out;
  for (uint32_t w : outputWords(*v, invocation)) out.push_back(fromWord(w, v->scalar));
  return out;
}

bool StageRunner::discarded(uint32_t invocation) const {
  return invocation < invocations_ && discarded_[invocation];
}

}  // namespace pipette::interp
