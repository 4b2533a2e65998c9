#pragma once
/// The worker thread behind the editor's background jobs (app/open_job.h, app/export_job.h): it runs one
/// function off the UI thread, which polls done() every frame and may ask it to stop through cancel(); the
/// work checks cancelled() at its own steps. The job holding a BackgroundTask declares it as its LAST member,
/// so that the destructor cancels and joins the worker before anything the worker touches is destroyed, and
/// calls start() from its constructor's body, once everything else exists.
#include <atomic>
#include <functional>
#include <thread>

namespace seedwood::editor {

/// One worker thread with a cancel flag and a done flag. Not copyable; the destructor cancels and joins.
class BackgroundTask {
 public:
  BackgroundTask() = default;
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;
  ~BackgroundTask();

  /// Runs `work` on a new thread; done() is true once it has returned (its writes are then visible).
  /// Called once per task.
  void start(std::function<void()> work);
  [[nodiscard]] bool done() const { return done_.load(std::memory_order_acquire); }
  /// Asks the work to stop at its next check of cancelled().
  void cancel() { cancel_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancel_{false}, done_{false};
  std::thread worker_;
};

}  // namespace seedwood::editor
