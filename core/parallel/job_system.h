#pragma once
/// The seam through which a Forest runs its parallel loops, so that a game can hand them to its own job
/// system. Seedwood's ThreadPool is the default implementation. Every loop a Forest runs writes by index,
/// so the output bytes do not depend on the implementation, its thread count or the order of the calls.
#include <cstddef>
#include <type_traits>

namespace seedwood::core {

/// Index-parallel loops: the only thing Forest asks of a job system.
class JobSystem {
 public:
  /// One job of a loop: `context` is the loop's, `index` in [0, count), `thread` in [0, threadCount()).
  using Job = void (*)(void* context, size_t index, unsigned thread);

  virtual ~JobSystem() = default;
  /// How many calls of one loop may run at the same time. `thread` arguments stay below it (per-thread
  /// scratch is indexed by it); two calls running at once never get the same `thread`. Constant.
  [[nodiscard]] virtual unsigned threadCount() const = 0;
  /// Calls job(context, index, thread) once for every index in [0, count), in any order and on any
  /// threads, and returns when all have returned. Called by one thread at a time, never from inside a job.
  virtual void parallelFor(size_t count, Job job, void* context) = 0;
};

/// Runs fn(index, thread) for every index in [0, count) on `jobs` (null: on the calling thread, in order).
template <class Fn>
void parallelFor(JobSystem* jobs, size_t count, Fn&& fn) {
  if (jobs == nullptr) {
    for (size_t i = 0; i < count; ++i) fn(i, 0u);
    return;
  }
  using F = std::remove_reference_t<Fn>;
  auto call = [](void* context, size_t index, unsigned thread) { (*static_cast<F*>(context))(index, thread); };
  jobs->parallelFor(count, call, const_cast<void*>(static_cast<const void*>(&fn)));
}

}  // namespace seedwood::core
