// The renderer's threads, started once and reused by every draw: a draw's parallel phases
// (vertex shading, set-up, tiles) hand them a task instead of creating threads, which would
// cost a few tens of microseconds and several allocations each time.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace pipette::pipeline {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned threads);  // the caller counts as one: threads - 1 are started
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned size() const { return unsigned(workers_.size()) + 1; }

  // Runs task(k) for every k < count (count <= size()): k = 0 on the calling thread, the
  // others on the pool's threads. Returns when all are done. The task is called by reference,
  // never copied, so nothing is allocated.
  template <class F>
  void run(unsigned count, F& task) {
    dispatch(count, [](void* f, unsigned k) { (*static_cast<F*>(f))(k); }, &task);
  }

 private:
  void dispatch(unsigned count, void (*call)(void*, unsigned), void* task);
  void workerLoop(unsigned index);

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  uint64_t generation_ = 0;  // bumped for every dispatch
  unsigned count_ = 0, pending_ = 0;
  void (*call_)(void*, unsigned) = nullptr;
  void* task_ = nullptr;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace pipette::pipeline
