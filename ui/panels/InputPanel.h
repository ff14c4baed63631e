#pragma once
/// \file InputPanel.h
/// What the document holds as input: its file, its curves (point counts) and its interior points, with
/// buttons to open a point/curve file (-i) or a grid file (-ig).

#include <QWidget>

class QLabel;
class QTreeWidget;

namespace harley::ui {

class Document;

class InputPanel : public QWidget {
  Q_OBJECT
 public:
  explicit InputPanel(Document* document, QWidget* parent = nullptr);

 signals:
  void openPointsRequested();
  void openGridRequested();

 private:
  void refresh();
  Document* document_;
  QLabel* file_;
  QTreeWidget* contents_;
};

}  // namespace harley::ui
