// Worker k waits for a new generation, runs its share if k < count, and reports back; the
// dispatching thread runs share 0 itself and then waits for the rest.
//
// Waiting spins for a while before it sleeps. A draw hands its threads work several times a
// frame, a millisecond or so apart; a worker asleep in the kernel then takes long to wake
// (on a virtual machine, its virtual CPU has to be scheduled again: milliseconds, at times),
// and the dispatching thread has meanwhile done the worker's tiles itself. Spinning briefly
// keeps a worker ready for the next phase; an idle pool still ends up asleep.
#include "pipeline/worker_pool.hpp"

#include <chrono>
#include <vector>
#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pipette::pipeline {

namespace {

// How long a waiting thread spins before it sleeps.
constexpr auto kSpinTime = std::chrono::milliseconds(2);

void relax() {
#if defined(__SSE2__)
  _mm_pause();
#endif
}

// Spins until done() or kSpinTime has passed; returns done().
template <class F>
bool spinUntil(F&& done) {
  const auto start = std::chrono::steady_clock::now();
  for (uint32_t i = 1;; ++i) {
    if (done()) return true;
    relax();
    if (i % 256 == 0 && std::chrono::steady_clock::now() - start > kSpinTime) return done();
  }
}

}  // namespace

// Each worker gets a CPU of its own among those the process may use, starting after the one
// the creating thread is on. Left to itself, Linux at first puts a thread that another keeps
// waking on the waker's CPU (it looks cache-hot there), and two threads then share one CPU for
// a hundred milliseconds or more: the second thread gave nothing for the first frames.
static void pinWorker(std::thread& worker, unsigned k) {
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
    {
      std::lock_guard<std::mutex> lock(mutex_);
      call_ = call;
      task_ = task;
      count_ = count;
      pending_.store(count - 1, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
  }
  call(task, 0);
  if (count > 1) {
    auto finished = [this] { return pending_.load(std::memory_order_acquire) == 0; };
    if (!spinUntil(finished)) {
      std::unique_lock<std::mutex> lock(mutex_);
      finished_.wait(lock, finished);
    }
  }
}

void WorkerPool::workerLoop(unsigned index) {
  uint64_t seen = 0;
  for (;;) {
    auto woken = [&] { return stopping_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen; };
    spinUntil(woken);
    void (*call)(void*, unsigned);
    void* task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, woken);
      if (stopping_) return;
      seen = generation_.load(std::memory_order_relaxed);
      if (index >= count_) continue;  // not needed this time
      call = call_;
      task = task_;
    }
    call(task, index);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);  // so the dispatcher cannot miss the notification
      finished_.notify_one();
    }
  }
}

}  // namespace pipette::pipeline
