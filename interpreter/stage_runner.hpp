// A small API to run one shader stage on given inputs and read its outputs, without a
// rasterizer: tests, the debugger and tools use it. Invocation i runs as lane i % kLanes of
// batch i / kLanes, so for fragment shaders every four consecutive invocations form a quad
// (0 1 / 2 3) and derivatives are differences between them.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/batch.hpp"

namespace pipette::interp {

class StageRunner {
 public:
  explicit StageRunner(std::shared_ptr<const Module> module);

  const Module& module() const { return *module_; }
  void resize(uint32_t invocations);
  uint32_t invocations() const { return invocations_; }

  // Sets one invocation's input by variable name, or a built-in (spv::BuiltIn number).
  // Values are the variable's flattened components; floats are converted to the variable's
  // scalar type. Returns false (and says why) for an unknown name or a wrong count.
  bool setInput(std::string_view name, uint32_t invocation, std::span<const float> values,
                std::string* error = nullptr);
  bool setBuiltIn(int32_t builtIn, uint32_t invocation, std::span<const float> values);
  void setInputWords(const InterfaceVariable& variable, uint32_t invocation,
                     std::span<const uint32_t> words);

  void bindBuffer(uint32_t set, uint32_t binding, std::span<const std::byte> bytes);
  void bindImage(uint32_t set, uint32_t binding, uint32_t arrayIndex, const SampledImage* image);
  void setInstructionBudget(uint64_t perInvocation) { batch_.setInstructionBudget(perInvocation); }
  void setDebugHook(DebugHook* hook) { batch_.setDebugHook(hook); }

  // Runs every invocation; stops at the first batch that fails.
  RunResult run();

  // An invocation's output as floats (ints and uints converted), by name or built-in.
  std::vector<float> output(std::string_view name, uint32_t invocation) const;
  std::vector<float> builtInOutput(int32_t builtIn, uint32_t invocation) const;
  std::vector<uint32_t> outputWords(const InterfaceVariable& variable, uint32_t invocation) const;
  bool discarded(uint32_t invocation) const;

 private:
  struct Values { std::vector<uint32_t> words; };  // invocations x variable words
  std::shared_ptr<const Module> module_;
  Batch batch_;
  uint32_t invocations_ = 0;
  std::vector<Values> inputs_, outputs_;  // parallel to module_->inputs / outputs
  std::vector<uint8_t> discarded_;
};

}  // namespace pipette::interp
