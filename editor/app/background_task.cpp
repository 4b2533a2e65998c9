#include "app/background_task.h"

#include <utility>

namespace seedwood::editor {

BackgroundTask::~BackgroundTask() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

void BackgroundTask::start(std::function<void()> work) {
  worker_ = std::thread([this, work = std::move(work)] {
    work();
    done_.store(true, std::memory_order_release);
  });
}

}  // namespace seedwood::editor
