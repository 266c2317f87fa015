// Splits [0, count) into contiguous chunks, one per thread, and runs them at once. Chunk k
// always covers the same range for a given (count, chunks, alignment), and callers combine
// chunk results in chunk order, so the outcome does not depend on which thread finishes first.
#pragma once
#include <algorithm>
#include <cstddef>
#include <utility>

#include "pipeline/worker_pool.hpp"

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

// Runs f(k, begin, end) for every chunk k < chunks: on the pool's threads (chunk 0 on the
// calling one), or one after the other without a pool.
template <class F>
void runChunks(WorkerPool* pool, size_t count, unsigned chunks, size_t alignment, F&& f) {
  auto chunk = [&](unsigned k) {
    auto [begin, end] = chunkRange(count, chunks, k, alignment);
    f(k, begin, end);
  };
  if (pool && chunks > 1 && chunks <= pool->size()) {
    pool->run(chunks, chunk);
    return;
  }
  for (unsigned k = 0; k < chunks; ++k) chunk(k);
}

}  // namespace pipette::pipeline
