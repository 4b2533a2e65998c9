#include "app/open_job.h"

#include <utility>

#include "io/forest_io.h"

namespace seedwood::editor {

OpenJob::OpenJob(std::string path) : path_(std::move(path)) { task_.start([this] { run(); }); }

void OpenJob::run() {
  core::Expected<Document> doc = openDocument(path_);
  if (!doc) {
    error_ = core::formatErrors(doc.errors());
  } else if (!cancelled()) {
    total_.store(doc.value().forest.trees.size(), std::memory_order_relaxed);
    // Numbers out of range (a file opened for repair) run at their defaults, as runAppFrame runs them.
    const core::ForestDesc runs = core::forestValueProblems(doc.value().forest).empty()
                                      ? doc.value().forest
                                      : core::withForestValuesInRange(doc.value().forest);
    const bool finished = buildScene(*scene_, runs, [this](size_t built) {
      built_.store(built, std::memory_order_relaxed);
      return !cancelled();
    });
    if (finished) document_ = std::move(doc).value();
  }
}

}  // namespace seedwood::editor
