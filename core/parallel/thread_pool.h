#pragma once
/// A small fixed thread pool for the frame loop: the threads are created once, and each parallelFor
/// hands out indices [0, count) through one atomic counter, the calling thread working too. No
/// allocation and no thread creation per call. A frame runs several loops in quick succession, so a
/// thread that finished one spins for a few tens of microseconds before it sleeps: waking a sleeping
/// thread cost about 25 µs per loop, a few per cent of a frame. Jobs must write by index so that the result does not
/// depend on which thread ran which index (docs/performance.md).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include <seedwood/parallel/job_system.h>

namespace seedwood::core {

/// Fixed set of worker threads running index-parallel loops: Seedwood's default JobSystem. Not copyable
/// or movable.
class ThreadPool final : public JobSystem {
 public:
  /// `threads` threads in all, counting the caller of parallelFor (≥ 1; 1 = run inline, no worker).
  explicit ThreadPool(unsigned threads);
  ~ThreadPool() override;
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Threads a loop runs on, the caller included.
  [[nodiscard]] unsigned threadCount() const override { return static_cast<unsigned>(workers_.size()) + 1; }

  /// Calls job(context, index, thread) for every index in [0, count), in any order, on up to
  /// threadCount() threads (`thread` in [0, threadCount()) names the thread, for per-thread scratch), and
  /// returns when all have finished. Not reentrant: one loop at a time, from one thread. With a lambda:
  /// core::parallelFor(&pool, count, fn) (parallel/job_system.h).
  void parallelFor(size_t count, Job job, void* context) override { run(count, job, context); }

 private:
  void run(size_t count, Job call, void* context);
  void work(unsigned thread);
  void drain(unsigned thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  // Written under mutex_; also read without it while spinning, hence atomic.
  std::atomic<uint64_t> generation_{0};  // bumped once per loop
  std::atomic<unsigned> busy_{0};        // workers still inside the current loop
  std::atomic<bool> stop_{false};
  Job call_ = nullptr;
  void* context_ = nullptr;
  size_t count_ = 0;
  std::atomic<size_t> next_{0};
};

/// The pool's thread count for a `threads` request: 0 means std::thread::hardware_concurrency() (at least 1).
[[nodiscard]] unsigned resolveThreadCount(unsigned threads);

}  // namespace seedwood::core
