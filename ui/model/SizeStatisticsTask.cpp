#include "model/SizeStatisticsTask.h"

#include <utility>

#include "model/BackgroundTask.h"

namespace harley::ui {

SizeStatisticsTask::SizeStatisticsTask(QObject* parent) : QObject(parent), task_(new BackgroundTask(this)) {}

SizeStatisticsTask::~SizeStatisticsTask() { task_->finish(); }

void SizeStatisticsTask::request(const Mesh* mesh, std::shared_ptr<const GradedSizeField> field) {
  ratios_.reset();
  task_->run([this, mesh, field = std::move(field)](const std::atomic<bool>& stop) -> std::function<void()> {
    // A stopped run (superseded, or the document about to change) ends at once, delivering nothing.
    std::optional<EdgeSizeRatios> computed = edgeSizeRatios(*mesh, *field, stop);
    if (!computed) return {};
    auto ratios = std::make_shared<const EdgeSizeRatios>(std::move(*computed));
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

void SizeStatisticsTask::readsInPlace(const Document& document, std::function<void()> again) {
  task_->readsInPlace(document, std::move(again));
}

bool SizeStatisticsTask::isBusy() const { return task_->isBusy(); }

void SizeStatisticsTask::waitForStatistics() { task_->waitForResult(); }

void SizeStatisticsTask::deliverNow() { task_->deliverNow(); }

}  // namespace harley::ui
