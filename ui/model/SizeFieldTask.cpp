#include "model/SizeFieldTask.h"

#include <exception>

#include "model/BackgroundTask.h"
#include "pipeline/Triangulate.h"
#include "size/BuildSizeField.h"

namespace harley::ui {

namespace {

// The field of `input`, or why there is none: runs on the worker, on the request's own copy.
struct Built {
  std::shared_ptr<const GradedSizeField> field;
  QString note;
};

Built build(const SizeFieldTask::Input& input) {
  Built b;
  try {
    PointInput curves;
    for (const std::vector<Point2>& c : input.curves) curves.curves.push_back({c, {}});
    const pipeline::TriangulateOutcome domain = pipeline::triangulateInput(curves, {});
    b.field = buildSizeField(input.spec, domain.domain);
    b.note = QObject::tr("h from %1 to %2 (grading %3)")
                 .arg(b.field->smallest())
                 .arg(b.field->largest())
                 .arg(b.field->ratio());
  } catch (const std::exception& e) {  // ImpossibleRequest (a part), InputError (a region's point, a curve)
    b.field.reset();
    b.note = QString::fromStdString(e.what());
  }
  return b;
}

}  // namespace

SizeFieldTask::SizeFieldTask(QObject* parent) : QObject(parent), task_(new BackgroundTask(this)) {}

SizeFieldTask::~SizeFieldTask() { task_->finish(); }

void SizeFieldTask::request(Input input, const std::string& key) {
  if (key == key_) return;  // the field shown (or why there is none), or the one being built
  key_ = key;
  field_.reset();
  note_ = tr("Building the size field…");
  // BackgroundTask delivers only the newest request's result, and none after a clear (its finish()).
  task_->run([this, input = std::move(input)](const std::atomic<bool>&) -> std::function<void()> {
    auto built = std::make_shared<Built>(build(input));
    return [this, built] {
      field_ = built->field;
      note_ = built->note;
      emit ready();
    };
  });
}

void SizeFieldTask::clear(const QString& why) {
  task_->finish();
  key_.clear();
  field_.reset();
  note_ = why;
}

bool SizeFieldTask::isBusy() const { return task_->isBusy(); }

void SizeFieldTask::waitForField() { task_->waitForResult(); }

void SizeFieldTask::deliverNow() { task_->deliverNow(); }

}  // namespace harley::ui
