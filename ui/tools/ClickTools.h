#pragma once
/// \file ClickTools.h
/// The tools whose click is one edit at the clicked point: insert a vertex there, delete the vertex
/// nearest to it, swap the edge nearest to it. One mechanism, the edit a policy.

#include <functional>

#include "edit/EditResult.h"
#include "tools/EditTool.h"

namespace harley::ui {

class ClickTool : public EditTool {
  Q_OBJECT
 public:
  /// The edit at a point; `forced`: Ctrl was held at the press (EditTool::kForceModifier).
  using Action = std::function<EditResult(EditController&, const Point2&, bool forced)>;
  ClickTool(QString name, QString hint, Action action, EditController* controller, MeshView* view,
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
  Action action_;
  bool pressed_ = false;
  bool pressForced_ = false;
  Point2 pressAt_;
};

}  // namespace harley::ui
