#pragma once
/// \file JobProgress.h
/// The progress of a panel's own jobs: a bar that follows the running job's stages, ends in a closing word
/// (done, cancelled, failed) when the job ends, and is cleared when a document is opened. Each panel that
/// starts jobs owns one; the main window routes a job's progress to the panel that started it.

#include <QString>
#include <QWidget>

class QProgressBar;

namespace harley::ui {

class JobProgress : public QWidget {
  Q_OBJECT
 public:
  explicit JobProgress(QWidget* parent = nullptr);

  /// A job of this panel starts: the bar at 0, "Starting…".
  void start();
  /// The engine's progress: `done` of `total` in `stage` (total 0: a stage without a count).
  void setProgress(const QString& stage, qulonglong done, qulonglong total);
  /// The job ended: the bar full when it completed, empty otherwise, with `text` in it.
  void finish(const QString& text, bool completed);
  /// Nothing to show (a new document): the bar empty, no text.
  void reset();

  QString text() const { return text_; }
  int value() const;
  int maximum() const;
  bool isRunning() const { return running_; }

 private:
  void display(int value, const QString& text);

  QProgressBar* bar_;
  QString text_;
  bool running_ = false;
};

}  // namespace harley::ui
