#include "tools/MoveTool.h"

#include <cmath>

#include "model/EditController.h"
#include "render/MeshView.h"

namespace harley::ui {

QString MoveTool::hint() const {
  if (vertex_ != kNoId) return tr("release to move vertex %1 here; Esc cancels").arg(vertex_ + 1);
  return tr(
      "drag a vertex to move it (curve points slide along their straight segment; Ctrl+drag forces a "
      "move that changes the domain's shape); drag elsewhere to pan");
}

bool MoveTool::press(const Point2& at) {
  const Document* document = controller_->document();
  if (!document->hasMesh()) return false;
  const VertexId v = controller_->nearestVertex(at);
  if (v == kNoId) return false;
  const Mesh& mesh = document->domain().mesh;
  const QPointF grab = view_->widgetAt(mesh.point(v)), cursor = view_->widgetAt(at);
  if (std::hypot(grab.x() - cursor.x(), grab.y() - cursor.y()) > kGrabPixels) return false;
  vertex_ = v;
  pressAt_ = at;
  dragged_ = false;
  star_.clear();
  // A press is rare: the cells round v by a scan (exact whatever the hints say).
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    if (tri.hasInfinite() || tri.indexOf(v) < 0) continue;
    std::array<VertexId, 3> corners{tri.v[0], tri.v[1], tri.v[2]};
    corners[std::size_t(tri.indexOf(v))] = kNoId;
    star_.push_back(corners);
  }
  preview(at);
  emit hintChanged();
  return true;
}

void MoveTool::preview(const Point2& at) {
  const Mesh& mesh = controller_->document()->domain().mesh;
  std::vector<std::vector<Point2>> lines;
  for (const auto& corners : star_) {
    std::vector<Point2> cell;
    for (VertexId c : corners) cell.push_back(c == kNoId ? at : mesh.point(c));
    lines.push_back(std::move(cell));
  }
  view_->setOverlay(lines, true);
}

bool MoveTool::farFromPress(const Point2& at) const {
  const QPointF a = view_->widgetAt(pressAt_), b = view_->widgetAt(at);
  return std::hypot(a.x() - b.x(), a.y() - b.y()) > kClickPixels;
}

void MoveTool::drag(const Point2& at) {
  if (vertex_ == kNoId) return;
  dragged_ = dragged_ || farFromPress(at);
  preview(at);
}

void MoveTool::release(const Point2& at) {
  if (vertex_ == kNoId) return;
  const bool dragged = dragged_ || farFromPress(at);
  // The vertex is named by its own place: nearest to it, it is itself.
  const Point2 from = controller_->document()->domain().mesh.point(vertex_);
  vertex_ = kNoId;
  dragged_ = false;
  star_.clear();
  view_->setOverlay({});
  emit hintChanged();
  if (!dragged) return;  // a click is no move: it would pull the vertex to the cursor, a pixel or so off
  runEdit(QStringLiteral("move-vertex"), {from.x, from.y, at.x, at.y}, forced());
}

void MoveTool::cancel() {
  vertex_ = kNoId;
  star_.clear();
  EditTool::cancel();
  emit hintChanged();
}

}  // namespace harley::ui
