#include "tools/ClickTools.h"

namespace harley::ui {

ClickTool::ClickTool(QString name, QString hint, QString command, EditController* controller, MeshView* view,
                     QObject* parent)
    : EditTool(controller, view, parent),
      name_(std::move(name)),
      hint_(std::move(hint)),
      command_(std::move(command)) {}

ClickTool* ClickTool::insert(EditController* controller, MeshView* view, QObject* parent) {
  return new ClickTool(
      tr("Insert"),
      tr("click inside a cell or on an edge to insert a vertex there (on a boundary: a curve point)"),
      QStringLiteral("insert-vertex"), controller, view, parent);
}

ClickTool* ClickTool::remove(EditController* controller, MeshView* view, QObject* parent) {
  return new ClickTool(
      tr("Delete"),
      tr("click to delete the vertex nearest to the cursor; its cavity is triangulated again "
         "(a curve corner changes the domain's shape: Ctrl+click to force)"),
      QStringLiteral("delete-vertex"), controller, view, parent);
}

ClickTool* ClickTool::swap(EditController* controller, MeshView* view, QObject* parent) {
  return new ClickTool(tr("Swap"),
                       tr("click to swap the edge nearest to the cursor (not a boundary segment)"),
                       QStringLiteral("swap-edge"), controller, view, parent);
}

bool ClickTool::press(const Point2& at) {
  pressed_ = true;
  pressForced_ = forced();
  pressAt_ = at;
  return true;
}

void ClickTool::release(const Point2& at) {
  (void)at;  // the edit is at the press: a click that slips a pixel still means where it started
  if (!pressed_) return;
  pressed_ = false;
  // Only deleting can change the domain's shape among the click edits: the others take no --force.
  runEdit(command_, {pressAt_.x, pressAt_.y}, pressForced_ && command_ == QLatin1String("delete-vertex"));
}

void ClickTool::cancel() {
  pressed_ = false;
  EditTool::cancel();
}

}  // namespace harley::ui
