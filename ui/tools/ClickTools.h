#pragma once
/// \file ClickTools.h
/// The tools whose click is one edit at the clicked point: insert a vertex there, delete the vertex
/// nearest to it, swap the edge nearest to it. One mechanism, the edit a policy: the command it runs
/// (`insert-vertex X Y`, `delete-vertex X Y`, `swap-edge X Y`).

#include "tools/EditTool.h"

namespace harley::ui {

class ClickTool : public EditTool {
  Q_OBJECT
 public:
  ClickTool(QString name, QString hint, QString command, EditController* controller, MeshView* view,
            QObject* parent = nullptr);

  static ClickTool* insert(EditController* controller, MeshView* view, QObject* parent);
  static ClickTool* remove(EditController* controller, MeshView* view, QObject* parent);
  static ClickTool* swap(EditController* controller, MeshView* view, QObject* parent);

  QString name() const override { return name_; }
  QString hint() const override { return hint_; }
  bool press(const Point2& at) override;
  void release(const Point2& at) override;
  void cancel() override;

 private:
  QString name_, hint_;
  QString command_;  ///< the edit command a click runs at its point
  bool pressed_ = false;
  bool pressForced_ = false;
  Point2 pressAt_;
};

}  // namespace harley::ui
