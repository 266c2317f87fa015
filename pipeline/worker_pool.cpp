// Worker k waits for a new generation, runs its share if k < count, and reports back; the
// dispatching thread runs share 0 itself and then waits for the rest.
#include "pipeline/worker_pool.hpp"

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

namespace pipette::pipeline {

namespace {

// Each worker gets a CPU of its own among those the process may use, counting on from the one
// the creating thread is on. Left alone, Linux tends to run a thread that another keeps
// waking on the waker's own CPU (where it looks cache-hot), and the two then share one CPU
// until load balancing separates them.
void pinWorker(std::thread& worker, unsigned k) {
#if defined(__linux__)
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return;
  std::vector<int> cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &allowed)) cpus.push_back(cpu);
  if (cpus.size() < 2) return;
  const int current = sched_getcpu();
  size_t base = 0;
  while (base < cpus.size() && cpus[base] != current) ++base;
  if (base == cpus.size()) base = 0;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpus[(base + k) % cpus.size()], &one);
  pthread_setaffinity_np(worker.native_handle(), sizeof one, &one);
#else
  (void)worker, (void)k;
#endif
}

}  // namespace

WorkerPool::WorkerPool(unsigned threads) {
  for (unsigned k = 1; k < threads; ++k) {
    workers_.emplace_back(&WorkerPool::workerLoop, this, k);
    pinWorker(workers_.back(), k);
  }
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
