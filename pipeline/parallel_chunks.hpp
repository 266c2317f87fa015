// Splits [0, count) into contiguous chunks, one per thread, and runs them at once. Chunk k
// always covers the same range for a given (count, chunks, alignment), and callers combine
// chunk results in chunk order, so the outcome does not depend on which thread finishes first.
#pragma once
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace pipette::pipeline {

// How many chunks to cut `count` items into on `threads` threads: one per thread, but never
// chunks smaller than `minimum` items (a thread costs more than it saves on tiny draws).
inline unsigned chunkCount(unsigned threads, size_t count, size_t minimum) {
  size_t useful = std::max<size_t>(1, count / std::max<size_t>(minimum, 1));
  return unsigned(std::max<size_t>(1, std::min<size_t>(threads, useful)));
}

// Bounds of chunk k of `chunks` over [0, count): boundaries are multiples of `alignment`
// (except the end), so chunks can start at whole interpreter batches.
inline std::pair<size_t, size_t> chunkRange(size_t count, unsigned chunks, unsigned k, size_t alignment = 1) {
  auto boundary = [&](unsigned i) {
    size_t b = count * i / chunks;
    b -= b % alignment;
    return i == chunks ? count : b;
  };
  return {boundary(k), boundary(k + 1)};
}

// Runs f(k, begin, end) for every chunk k < chunks; chunk 0 on the calling thread.
template <class F>
void runChunks(size_t count, unsigned chunks, size_t alignment, F&& f) {
  if (chunks <= 1) {
    f(0u, size_t(0), count);
    return;
  }
  std::vector<std::thread> threads;
  threads.reserve(chunks - 1);
  for (unsigned k = 1; k < chunks; ++k) {
    auto [begin, end] = chunkRange(count, chunks, k, alignment);
    threads.emplace_back([&f, k, begin, end] { f(k, begin, end); });
  }
  auto [begin, end] = chunkRange(count, chunks, 0, alignment);
  f(0u, begin, end);
  for (std::thread& t : threads) t.join();
}

}  // namespace pipette::pipeline
