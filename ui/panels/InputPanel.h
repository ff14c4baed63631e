#pragma once
/// \file InputPanel.h
/// What the document holds as input: its file, its curves (point counts) and its interior points, with
/// buttons to open a point/curve file (-i) or a grid file (-ig). An opened grid's boundary curves are listed
/// too; selecting a curve highlights it in the view.

#include <QWidget>

class QLabel;
class QTreeWidget;

namespace harley::ui {

class Document;
class JobProgress;

class InputPanel : public QWidget {
  Q_OBJECT
 public:
  explicit InputPanel(Document* document, QWidget* parent = nullptr);
  /// The progress of opening a file (read off the GUI thread).
  JobProgress* progress() { return progress_; }

 signals:
  void openPointsRequested();
  void openGridRequested();
  /// A curve was selected in the list (0-based, as the view numbers them), or -1 for none.
  void curveSelected(int curve);

 private:
  void refresh();
  Document* document_;
  QLabel* file_;
  QTreeWidget* contents_;
  JobProgress* progress_;
};

}  // namespace harley::ui
