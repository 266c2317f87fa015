// Batch: owns one register file for a module and runs its entry point for up to kLanes
// invocations. Constants are broadcast once here; uniform bytes are unpacked on bind.
#include "interpreter/batch.hpp"

#include <algorithm>

#include <cstring>

#include "interpreter/denormals.hpp"
#include "interpreter/exec_state.hpp"
#include "interpreter/executor.hpp"

namespace pipette::interp {

namespace {

void broadcast(CacheLineVector<uint32_t>& regs, const Module::Init& init) {
  uint32_t* __restrict d = regs.data() + init.reg;
  const uint32_t* __restrict words = init.words.data();
  const size_t n = init.words.size();
  for (size_t c = 0; c < n; ++c) {
    const uint32_t value = words[c];
    for (size_t l = 0; l < kLanes; ++l) d[c * kLanes + l] = value;  // size_t: contiguous, vectorized
  }
}

}  // namespace

Batch::Batch(std::shared_ptr<const Module> module)
    : module_(std::move(module)), state_(std::make_unique<ExecState>()) {
  regs_.assign(module_->registerWords, 0);
  for (const Module::Init& init : module_->initialValues) broadcast(regs_, init);
  images_.assign(module_->imageSlots, nullptr);
  waiting_.assign(module_->blocks.size(), 0);
}

Batch::~Batch() = default;

void Batch::bindBuffer(uint32_t set, uint32_t binding, std::span<const std::byte> bytes) {
  for (const BufferVariable& b : module_->buffers) {
    if (b.set != set || b.binding != binding) continue;
    for (const BufferVariable::Copy& c : b.copies) {
      uint32_t value = 0;
      if (c.byteOffset + 4 <= bytes.size()) std::memcpy(&value, bytes.data() + c.byteOffset, 4);
      if (c.scalar == ScalarKind::Bool) value = value != 0;
      uint32_t* d = regs_.data() + b.memoryOffset + c.word * kLanes;
      for (uint32_t l = 0; l < kLanes; ++l) d[l] = value;
    }
  }
}

void Batch::unbindAll() {
  for (const BufferVariable& b : module_->buffers)
    for (const BufferVariable::Copy& c : b.copies) {
      uint32_t* d = regs_.data() + b.memoryOffset + c.word * kLanes;
      for (uint32_t l = 0; l < kLanes; ++l) d[l] = 0;
    }
  std::fill(images_.begin(), images_.end(), nullptr);
}

void Batch::bindImage(uint32_t set, uint32_t binding, uint32_t arrayIndex,
                      const SampledImage* image) {
  for (const ImageVariable& v : module_->images)
    if (v.set == set && v.binding == binding && arrayIndex < v.count)
      images_[v.firstSlot + arrayIndex] = image;
}

RunResult Batch::run(LaneMask lanes) {
  FlushDenormals flush;
  const Module& m = *module_;
  for (const Module::Init& init : m.perRunInit) broadcast(regs_, init);
  ExecState& s = *state_;
  s.module = &m;
  s.regs = regs_.data();
  s.images = images_.data();
  s.waiting = waiting_.data();
  s.imageCount = static_cast<uint32_t>(images_.size());
  s.alive = lanes;
  s.helpers = helpers_ & lanes;
  s.demoted = 0;
  s.running = lanes;
  s.setActive(lanes);
  s.executed = 0;
  s.budget = budget_;
  s.failed = false;
  s.error.clear();
  s.errorLine = 0;
  s.callDepth = 0;
  s.hook = hook_;
  executeFunction(s, m.entryFunction, lanes);
  discarded_ = (lanes & ~s.alive) | s.demoted;
  RunResult r;
  r.ok = !s.failed;
  r.error = s.error;
  r.sourceLine = s.errorLine;
  return r;
}

}  // namespace pipette::interp
