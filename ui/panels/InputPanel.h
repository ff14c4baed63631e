#pragma once
/// \file InputPanel.h
/// What the document holds as input: its file, its curves (point counts) and its interior points, with
/// buttons to open a point/curve file (-i) or a grid file (-ig). An opened grid's boundary curves are listed
/// too; selecting a curve highlights it in the view. Each curve's boundary marker (issue 18) shows in the
/// Marker and Kind columns, edited in place (double-click or F2): an edit asks for the `marker` command
/// (markerEdited), so it is one undo step, and the list shows the document again afterwards either way.

#include <QWidget>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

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
  /// A marker was edited in the list: curve (1-based, as `marker K NAME [KIND]` takes it), name and kind.
  void markerEdited(int curve, const QString& name, const QString& kind);

 private:
  void refresh();
  void addCurveItem(int curve, const QStringList& columns);
  void onItemChanged(QTreeWidgetItem* item, int column);
  Document* document_;
  QLabel* file_;
  QTreeWidget* contents_;
  JobProgress* progress_;
};

}  // namespace harley::ui
