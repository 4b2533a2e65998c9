#include "app/export_job.h"

#include <exception>
#include <utility>

#include "app/app.h"

namespace seedwood::editor {

ExportJob::ExportJob(std::string what, std::string path, Work work)
    : what_(std::move(what)), path_(std::move(path)), work_(std::move(work)) {
  task_.start([this] { run(); });
}

void ExportJob::run() {
  const Progress progress = [this](float f) {
    progress_.store(f, std::memory_order_relaxed);
    return !cancelled();
  };
  try {
    result_ = work_(progress);
  } catch (const std::exception& e) {
    result_.ok = false;
    result_.message = "Export failed: " + path_ + ": " + e.what();
  }
  result_.path = path_;
  if (!result_.ok && cancelled()) result_.cancelled = true;
}

bool startExport(App& app, std::unique_ptr<ExportJob> job) {
  if (app.exporting) {
    app.messages.status = "An export is running: wait for it or cancel it first";
    return false;  // `job` is cancelled and joined here
  }
  app.exporting = std::move(job);
  app.messages.status = "Exporting " + app.exporting->path() + "...";
  return true;
}

bool finishExport(App& app) {
  if (!app.exporting || !app.exporting->done()) return false;
  const std::unique_ptr<ExportJob> job = std::move(app.exporting);
  const ExportResult& r = job->result();
  const bool quitting = app.quitAfterExport;
  app.quitAfterExport = false;
  if (r.cancelled) {
    app.messages.status = "Export cancelled: nothing written to " + r.path;
    app.quit = app.quit || quitting;
  } else if (quitting && r.ok) {
    app.messages.status = r.message;
    app.quit = true;  // the Quit chosen while it ran
  } else {
    app.messages.status = r.message;
    if (!r.ok) {
      app.messages.modalTitle = "Export failed";
      app.messages.modalText = r.message;
    }
  }
  return true;
}

}  // namespace seedwood::editor
