// Worker k waits for a new generation, runs its share if k < count, and reports back; the
// dispatching thread runs share 0 itself and then waits for the rest.
#include "pipeline/worker_pool.hpp"

namespace pipette::pipeline {

WorkerPool::WorkerPool(unsigned threads) {
  for (unsigned k = 1; k < threads; ++k) workers_.emplace_back(&WorkerPool::workerLoop, this, k);
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::dispatch(unsigned count, void (*call)(void*, unsigned), void* task) {
  if (count == 0) return;
  if (count > 1) {
    std::lock_guard<std::mutex> lock(mutex_);
    call_ = call;
    task_ = task;
    count_ = count;
    pending_ = count - 1;
    ++generation_;
  }
  if (count > 1) wake_.notify_all();
  call(task, 0);
  if (count > 1) {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [this] { return pending_ == 0; });
  }
}

void WorkerPool::workerLoop(unsigned index) {
  uint64_t seen = 0;
  for (;;) {
    void (*call)(void*, unsigned);
    void* task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      if (index >= count_) continue;  // not needed this time
      call = call_;
      task = task_;
    }
    call(task, index);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) finished_.notify_one();
    }
  }
}

}  // namespace pipette::pipeline
