// Per-run execution state shared by the executor and the opcode handlers: the register
// file, the current lane masks, and the lane loops that honour them. Handlers compute every
// lane; when lanes have diverged, results are blended so that lanes waiting elsewhere keep
// their values (design decision 4).
#pragma once
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "interpreter/lanes.hpp"
#include "interpreter/module.hpp"

namespace pipette::interp {

class DebugHook;

class ExecState {
 public:
  const Module* module = nullptr;
  uint32_t* regs = nullptr;
  const SampledImage* const* images = nullptr;
  uint32_t imageCount = 0;

  LaneMask active = 0;     // lanes executing the current block
  LaneMask running = 0;    // lanes still inside the current function
  LaneMask alive = 0;      // lanes not discarded (OpKill)
  LaneMask helpers = 0;    // helper lanes: execute, but write nothing visible
  LaneMask demoted = 0;    // lanes demoted to helpers by OpDemoteToHelperInvocation
  bool divergent = false;  // active != running: results must be blended
  alignas(64) uint32_t select[kLanes] = {};  // ~0u for the lanes in `active`, else 0
  LaneMask selectMask = 0;                   // the mask `select` was last filled for
  LaneMask* waiting = nullptr;  // per block of the module: lanes waiting there (executor.cpp)

  uint64_t executed = 0;   // instructions executed by this batch (lockstep: ~per invocation)
  uint64_t budget = 0;
  bool failed = false;
  std::string error;
  uint32_t errorLine = 0;
  uint32_t callDepth = 0;  // 0 in the entry point, +1 per function call (opFunctionCall)
  DebugHook* hook = nullptr;

  template <class T>
  T* reg(uint32_t offset) {
    return reinterpret_cast<T*>(regs + offset);
  }
  template <class T>
  const T* creg(uint32_t offset) const {
    return reinterpret_cast<const T*>(regs + offset);
  }

  void setActive(LaneMask mask) {
    active = mask;
    divergent = (mask != running);
    if (mask != selectMask) {
      selectMask = mask;
      for (uint32_t l = 0; l < kLanes; ++l) select[l] = 0u - ((mask >> l) & 1u);
    }
  }

  void fail(std::string message, uint32_t line) {
    if (failed) return;
    failed = true;
    error = std::move(message);
    errorLine = line;
  }
};

// The word every active lane of a pointer register holds, if they all hold the same one (a
// pointer parameter bound to a variable, an element chosen by an index that is the same in
// every lane); kNotUniform otherwise. Inactive lanes may hold anything and are ignored.
constexpr uint32_t kNotUniform = ~0u;
inline uint32_t uniformWord(const ExecState& s, const uint32_t* lanes) {
  const uint32_t first = lanes[std::countr_zero(s.active)];
  uint32_t differ = 0;
  for (size_t l = 0; l < kLanes; ++l) differ |= (lanes[l] ^ first) & s.select[l];
  return differ ? kNotUniform : first;
}

// dst[c][l] = f(c, l) for n components, honouring divergence. T is a 32-bit type.
// The lane loops carry `ivdep`: a result never partly overlaps an operand (registers are
// whole components apart; a result may only coincide with an operand, component for
// component, which an element-wise loop reads before it writes), so GCC needs no run-time
// alias checks and vectorizes each 32-lane loop whole.
template <class T, class F>
inline void writeLanes(ExecState& s, uint32_t dstOffset, uint32_t n, F&& f) {
  T* __restrict d = s.reg<T>(dstOffset);
  if (!s.divergent) {
    for (size_t c = 0; c < n; ++c) {
#pragma GCC ivdep
      for (size_t l = 0; l < kLanes; ++l) d[c * kLanes + l] = f(uint32_t(c), uint32_t(l));
    }
  } else {
    const uint32_t* __restrict select = s.select;
    for (size_t c = 0; c < n; ++c) {
#pragma GCC ivdep
      for (size_t l = 0; l < kLanes; ++l) {
        T v = f(uint32_t(c), uint32_t(l));
        uint32_t bits, old;
        std::memcpy(&bits, &v, 4);
        std::memcpy(&old, &d[c * kLanes + l], 4);
        bits = (bits & select[l]) | (old & ~select[l]);
        std::memcpy(&d[c * kLanes + l], &bits, 4);
      }
    }
  }
}

// n whole components (every lane) from src to dst, one component at a time (a component is
// read whole before it is written, so it is safe where the ranges coincide).
inline void moveComponents(uint32_t* dst, const uint32_t* src, uint32_t n) {
  for (size_t c = 0; c < n; ++c) {
    uint32_t lanes[kLanes];
    for (size_t l = 0; l < kLanes; ++l) lanes[l] = src[c * kLanes + l];
    for (size_t l = 0; l < kLanes; ++l) dst[c * kLanes + l] = lanes[l];
  }
}

// Copies n components of all lanes from src to dst, honouring divergence.
inline void copyLanes(ExecState& s, uint32_t dst, uint32_t src, uint32_t n) {
  const uint32_t* a = s.regs + src;
  if (!s.divergent) return moveComponents(s.regs + dst, a, n);
  writeLanes<uint32_t>(s, dst, n, [a](uint32_t c, uint32_t l) { return a[c * kLanes + l]; });
}

// Copies n components for the lanes in `mask` only (stores, phi copies: always masked).
inline void copyMasked(ExecState& s, uint32_t dst, uint32_t src, uint32_t n, LaneMask mask) {
  uint32_t* d = s.regs + dst;
  const uint32_t* a = s.regs + src;
  if (mask == kAllLanes) {
    if (d != a) moveComponents(d, a, n);
    return;
  }
  uint32_t sel[kLanes];
  for (uint32_t l = 0; l < kLanes; ++l) sel[l] = laneIn(mask, l) ? ~0u : 0u;
  for (size_t c = 0; c < n; ++c) {
#pragma GCC ivdep
    for (size_t l = 0; l < kLanes; ++l) {
      size_t i = c * kLanes + l;  // size_t: a uint32_t index could wrap, which stops vectorization
      d[i] = (a[i] & sel[l]) | (d[i] & ~sel[l]);
    }
  }
}

}  // namespace pipette::interp
