#include "model/SizeStatisticsTask.h"

#include "model/BackgroundTask.h"

namespace harley::ui {

SizeStatisticsTask::SizeStatisticsTask(QObject* parent) : QObject(parent), task_(new BackgroundTask(this)) {}

SizeStatisticsTask::~SizeStatisticsTask() { task_->finish(); }

void SizeStatisticsTask::request(const Mesh* mesh, std::shared_ptr<const GradedSizeField> field) {
  ratios_.reset();
  task_->run([this, mesh, field = std::move(field)](const std::atomic<bool>&) -> std::function<void()> {
    auto ratios = std::make_shared<const EdgeSizeRatios>(edgeSizeRatios(*mesh, *field));
    return [this, ratios] {
      ratios_ = ratios;
      emit ready();
    };
  });
}

void SizeStatisticsTask::finish() {
  task_->finish();
  ratios_.reset();
}

bool SizeStatisticsTask::isBusy() const { return task_->isBusy(); }

void SizeStatisticsTask::waitForStatistics() { task_->waitForResult(); }

void SizeStatisticsTask::deliverNow() { task_->deliverNow(); }

}  // namespace harley::ui
