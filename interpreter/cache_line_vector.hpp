// Vectors for state that one thread writes all the time while another thread writes its own
// copy (a batch's register file and block masks, a fragment stage's coefficients): storage
// aligned to cache lines and rounded up to whole lines, so that two threads' copies never
// share a line. Small vectors from the ordinary heap sit next to each other, and two workers
// writing neighbouring bytes make the line bounce between cores on every write: that cost
// the renderer all of its second thread.
#pragma once
#include <cstddef>
#include <new>
#include <vector>

namespace pipette::interp {

constexpr size_t kCacheLine = 64;

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}

  static size_t bytesFor(size_t n) { return (n * sizeof(T) + kCacheLine - 1) / kCacheLine * kCacheLine; }
  T* allocate(size_t n) { return static_cast<T*>(::operator new(bytesFor(n), std::align_val_t(kCacheLine))); }
  void deallocate(T* p, size_t n) noexcept { ::operator delete(p, bytesFor(n), std::align_val_t(kCacheLine)); }

  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
};

template <class T>
using CacheLineVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace pipette::interp
