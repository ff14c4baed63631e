#include "tools/ClickTools.h"

#include "model/EditController.h"

namespace harley::ui {

ClickTool::ClickTool(QString name, QString hint, Action action, EditController* controller, MeshView* view,
                     QObject* parent)
    : EditTool(controller, view, parent),
      name_(std::move(name)),
      hint_(std::move(hint)),
      action_(std::move(action)) {}

ClickTool* ClickTool::insert(EditController* controller, MeshView* view, QObject* parent) {
  return new ClickTool(
      tr("Insert"),
      tr("click inside a cell or on an edge to insert a vertex there (on a boundary: a curve point)"),
      [](EditController& c, const Point2& p, bool) { return c.insertVertex(p); }, controller, view, parent);
}

ClickTool* ClickTool::remove(EditController* controller, MeshView* view, QObject* parent) {
  return new ClickTool(
      tr("Delete"),
      tr("click to delete the vertex nearest to the cursor; its cavity is triangulated again (a curve "
         "corner changes the domain's shape: Ctrl+click to force)"),
      [](EditController& c, const Point2& p, bool forced) { return c.deleteVertexNear(p, forced); },
      controller, view, parent);
}

ClickTool* ClickTool::swap(EditController* controller, MeshView* view, QObject* parent) {
  return new ClickTool(
      tr("Swap"), tr("click to swap the edge nearest to the cursor (not a boundary segment)"),
      [](EditController& c, const Point2& p, bool) { return c.swapEdgeNear(p); }, controller, view, parent);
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
  action_(*controller_, pressAt_, pressForced_);
}

void ClickTool::cancel() {
  pressed_ = false;
  EditTool::cancel();
}

}  // namespace harley::ui
