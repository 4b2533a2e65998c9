#pragma once
/// Opening a document off the UI thread: the file is read and validated, its Forest made and the trees its first view
/// may see built tree by tree on a worker thread (the viewport's forest is bounded by the view: the others are built
/// when a view first may see them), so the window keeps drawing (a progress bar and a Cancel button,
/// message_modal.cpp) while a large forest opens. The worker touches only the job's own Document and SceneCache; the UI thread reads
/// progress through atomics and takes the result once done().
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "app/background_task.h"
#include "app/document.h"
#include "app/scene_cache.h"

namespace seedwood::editor {

/// One document being opened. Not copyable; destroying it cancels and joins the worker.
class OpenJob {
 public:
  /// Starts reading `path` on a worker thread; the document's camera on a viewport of `viewport` px is the first view.
  explicit OpenJob(std::string path, glm::vec2 viewport = glm::vec2(1.0f));

  [[nodiscard]] const std::string& path() const { return path_; }
  /// The worker finished: opened, failed or cancelled. The results below may be read from then on.
  [[nodiscard]] bool done() const { return task_.done(); }
  /// Trees of the first view built so far and in all (0 in all while the file is still being read).
  [[nodiscard]] size_t treesBuilt() const { return built_.load(std::memory_order_relaxed); }
  [[nodiscard]] size_t treeCount() const { return total_.load(std::memory_order_relaxed); }
  /// Asks the worker to stop at the next tree; done() follows soon, and the job then holds no document.
  void cancel() { task_.cancel(); }
  [[nodiscard]] bool cancelled() const { return task_.cancelled(); }

  /// After done(): the opened document (empty when failed or cancelled) and its scene, built from it.
  [[nodiscard]] std::optional<Document>& document() { return document_; }
  [[nodiscard]] SceneCache& scene() { return *scene_; }
  /// After done(): why it failed (file, JSON pointer, reason), or "" when it opened or was cancelled.
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  void run();

  std::string path_;
  glm::vec2 viewport_;
  std::optional<Document> document_;
  std::unique_ptr<SceneCache> scene_ = std::make_unique<SceneCache>();
  std::string error_;
  std::atomic<size_t> built_{0}, total_{0};
  BackgroundTask task_;  // last: joined before anything above is destroyed
};

}  // namespace seedwood::editor
