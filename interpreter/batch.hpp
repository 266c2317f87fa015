// Per-run state for one module: the register file of kLanes invocations, uniform and image
// bindings, and the entry point run in lockstep. One Batch per thread, reused across batches
// of a draw: constants are broadcast once at construction and uniforms once per bind.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "interpreter/cache_line_vector.hpp"
#include "interpreter/lanes.hpp"
#include "interpreter/module.hpp"

namespace pipette::interp {

class DebugHook;  // interpreter/debug/hook.hpp

struct RunResult {
  bool ok = true;
  std::string error;     // e.g. "instruction budget exhausted (runaway loop?)"
  uint32_t sourceLine = 0;  // Module::lines index where it stopped
};

class alignas(kCacheLine) Batch {  // aligned: see CacheLineVector
 public:
  explicit Batch(std::shared_ptr<const Module> module);
  ~Batch();
  Batch(const Batch&) = delete;
  Batch& operator=(const Batch&) = delete;

  const Module& module() const { return *module_; }

  // Uniform (and storage/push-constant) data, in the layout of the module's decorations.
  // Missing bytes read as zero. Unpacked into every lane now, so bind before run().
  void bindBuffer(uint32_t set, uint32_t binding, std::span<const std::byte> bytes);
  void bindImage(uint32_t set, uint32_t binding, uint32_t arrayIndex, const SampledImage* image);
  // Back to the state of a new batch: every buffer reads as zero and no image is bound. A
  // batch reused for another draw calls this first, so nothing the last draw bound (a texture
  // since destroyed, a uniform it set) leaks into this one.
  void unbindAll();

  // Direct access to register-file words: component c of lane l of the variable at `offset`
  // is words(offset)[c*kLanes + l]. Used to fill inputs and read outputs. A word holds float,
  // int or uint bits; code outside the interpreter (which alone is built with
  // -fno-strict-aliasing) converts them with std::bit_cast, or memcpy for whole vectors, and
  // never reads or writes them through a float pointer.
  uint32_t* words(uint32_t offset) { return regs_.data() + offset; }
  const uint32_t* words(uint32_t offset) const { return regs_.data() + offset; }

  // Helper lanes (fragment quads): execute for derivatives, but their outputs are void.
  void setHelperLanes(LaneMask helpers) { helpers_ = helpers; }
  // Per-invocation instruction budget; exceeding it stops the run with an error.
  void setInstructionBudget(uint64_t perInvocation) { budget_ = perInvocation; }
  void setDebugHook(DebugHook* hook) { hook_ = hook; }

  // Runs the entry point for `lanes`. Resets Output and Function memory to their initial
  // values first; inputs must already be written.
  RunResult run(LaneMask lanes);

  // After run(): lanes that executed OpKill / OpTerminateInvocation or were demoted.
  LaneMask discardedLanes() const { return discarded_; }

  // Raw register file (debugger, tests).
  std::span<const uint32_t> registerFile() const { return regs_; }

 private:
  friend class ExecState;
  std::shared_ptr<const Module> module_;
  // Written all the time by the batch's thread: whole cache lines of their own, so batches on
  // other threads never write the same lines.
  CacheLineVector<uint32_t> regs_;
  CacheLineVector<const SampledImage*> images_;
  CacheLineVector<LaneMask> waiting_;  // the executor's per-block lane masks
  LaneMask helpers_ = 0;
  LaneMask discarded_ = 0;
  uint64_t budget_ = 1'000'000;
  DebugHook* hook_ = nullptr;
  std::unique_ptr<ExecState> state_;
};

}  // namespace pipette::interp
