#include "app/open_job.h"

#include <utility>

#include "io/forest_io.h"

namespace seedwood::editor {

OpenJob::OpenJob(std::string path, glm::vec2 viewport) : path_(std::move(path)), viewport_(viewport) {
  task_.start([this] { run(); });
}

void OpenJob::run() {
  core::Expected<Document> doc = openDocument(path_);
  if (!doc) {
    error_ = core::formatErrors(doc.errors());
  } else if (!cancelled()) {
    // Numbers out of range (a file opened for repair) run at their defaults, as runAppFrame runs them.
    const core::ForestDesc runs = core::forestValueProblems(doc.value().forest).empty()
                                      ? doc.value().forest
                                      : core::withForestValuesInRange(doc.value().forest);
    // Bounded by the view (SceneCache::settings), the Forest builds no tree: those of the first view, here.
    rebuildScene(*scene_, runs);
    const bool finished = buildFirstView(*scene_, runs.camera, viewport_, [this](size_t built, size_t of) {
      total_.store(of, std::memory_order_relaxed);
      built_.store(built, std::memory_order_relaxed);
      return !cancelled();
    });
    if (finished) document_ = std::move(doc).value();
  }
}

}  // namespace seedwood::editor
