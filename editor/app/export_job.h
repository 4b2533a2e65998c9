#pragma once
/// An export running off the UI thread on a BackgroundTask (app/background_task.h), as app/open_job.h does:
/// the worker builds the file from its own copy of the forest and writes it atomically at the end
/// (platform/atomic_file.h), reporting progress through an atomic; the UI thread draws a progress bar with
/// Cancel (message_modal.cpp) and takes the result once done(). A cancelled export stops at its next progress
/// report and leaves no file (and no temporary one). The worker touches no GL: exports are pure CPU work.
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "app/background_task.h"

namespace seedwood::editor {

/// What an export did: the file written (or attempted) and a status line naming its size.
struct ExportResult {
  bool ok = false;
  bool cancelled = false;
  std::string path;
  std::string message;
};

/// One export. Not copyable; destroying it cancels and joins the worker.
class ExportJob {
 public:
  /// Reports the fraction done, in [0, 1]; returns false once the export is cancelled (the work then
  /// returns without writing).
  using Progress = std::function<bool(float)>;
  /// The export itself, run on the worker: writes `path` (atomically) or says why not.
  using Work = std::function<ExportResult(const Progress&)>;

  /// Starts `work` on a worker thread; `what` names it in the progress bar ("seed pack", "glTF").
  ExportJob(std::string what, std::string path, Work work);

  [[nodiscard]] const std::string& what() const { return what_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool done() const { return task_.done(); }
  /// Fraction done so far, in [0, 1].
  [[nodiscard]] float progress() const { return progress_.load(std::memory_order_relaxed); }
  /// Asks the worker to stop at its next progress report.
  void cancel() { task_.cancel(); }
  [[nodiscard]] bool cancelled() const { return task_.cancelled(); }
  /// After done(): what it did.
  [[nodiscard]] const ExportResult& result() const { return result_; }

 private:
  void run();

  std::string what_, path_;
  Work work_;
  ExportResult result_;
  std::atomic<float> progress_{0.0f};
  BackgroundTask task_;  // last: joined before anything above is destroyed
};

struct App;
/// Starts `job` as the App's export (app.exporting). Refused, with a status line, while another runs.
bool startExport(App& app, std::unique_ptr<ExportJob> job);
/// Takes the result of a finished export (runAppFrame calls it every frame): the status line names the
/// file and its size, a failure opens the message modal, a cancel says nothing was written. A Quit chosen
/// while it ran (App::quitAfterExport) then quits, unless the export failed: its message is shown first.
bool finishExport(App& app);

}  // namespace seedwood::editor
