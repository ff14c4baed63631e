#include "panels/JobProgress.h"

#include <QProgressBar>
#include <QVBoxLayout>
#include <algorithm>

namespace harley::ui {

JobProgress::JobProgress(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  bar_ = new QProgressBar;
  bar_->setRange(0, 1000);
  bar_->setTextVisible(true);
  bar_->setToolTip(tr("The progress of this panel's last operation"));
  layout->addWidget(bar_);
  reset();
}

void JobProgress::display(int value, const QString& text) {
  text_ = text;
  // QProgressBar::setValue repaints at once, and a repaint composes the whole window (the view's OpenGL
  // picture too: tens of milliseconds with a software OpenGL); the next paint shows the new value as well.
  bar_->setUpdatesEnabled(false);
  bar_->setValue(value);
  bar_->setFormat(text.isEmpty() ? QString() : text);
  bar_->setUpdatesEnabled(true);  // schedules the paint
}

void JobProgress::start() {
  running_ = true;
  display(0, tr("Starting…"));
}

void JobProgress::setProgress(const QString& stage, qulonglong done, qulonglong total) {
  if (!running_) return;  // a late report of a job that has ended
  const int value = total > 0 ? int(1000.0 * double(std::min(done, total)) / double(total)) : bar_->maximum();
  display(value, total > 0 ? tr("%1: %2 of %3").arg(stage).arg(done).arg(total) : stage);
}

void JobProgress::finish(const QString& text, bool completed) {
  running_ = false;
  display(completed ? bar_->maximum() : 0, text);
}

void JobProgress::reset() {
  running_ = false;
  display(0, {});
}

int JobProgress::value() const { return bar_->value(); }
int JobProgress::maximum() const { return bar_->maximum(); }

}  // namespace harley::ui
