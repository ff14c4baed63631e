#include "tools/RegionTool.h"

#include <algorithm>

#include "render/MeshView.h"

namespace harley::ui {

RegionTool::RegionTool(Shape shape, EditController* controller, MeshView* view, QObject* parent)
    : EditTool(controller, view, parent), shape_(shape) {}

QString RegionTool::name() const { return shape_ == Shape::Box ? tr("Box region") : tr("Lasso region"); }

QString RegionTool::hint() const {
  const QString select = shape_ == Shape::Box ? tr("drag a box to select the cells inside it")
                                              : tr("draw round the cells to select them");
  if (region_) return select + tr("; Refine region or Smooth region works on the selection");
  return select;
}

std::vector<Point2> RegionTool::outline() const {
  if (shape_ == Shape::Lasso || points_.size() < 2) return points_;
  const Point2 &a = points_[0], &b = points_[1];
  return {{a.x, a.y}, {b.x, a.y}, {b.x, b.y}, {a.x, b.y}};
}

bool RegionTool::press(const Point2& at) {
  dragging_ = true;
  points_ = {at, at};
  if (shape_ == Shape::Lasso) points_ = {at};
  return true;
}

void RegionTool::drag(const Point2& at) {
  if (!dragging_) return;
  if (shape_ == Shape::Box)
    points_[1] = at;
  else if (points_.empty() || points_.back().x != at.x || points_.back().y != at.y)
    points_.push_back(at);
  view_->setOverlay({outline()}, true);
}

void RegionTool::release(const Point2& at) {
  if (!dragging_) return;
  drag(at);
  dragging_ = false;
  if (shape_ == Shape::Box) {
    const Point2 lo{std::min(points_[0].x, points_[1].x), std::min(points_[0].y, points_[1].y)};
    const Point2 hi{std::max(points_[0].x, points_[1].x), std::max(points_[0].y, points_[1].y)};
    region_ = Region::box(lo, hi);
  } else {
    region_ = Region::polygon(points_);
  }
  if (!region_->problem().empty()) {
    region_.reset();
    selectedOutline_.clear();
    view_->setOverlay({});
  } else {
    selectedOutline_ = outline();
  }
  emit regionChanged();
  emit hintChanged();
}

void RegionTool::cancel() {
  dragging_ = false;
  if (region_)
    showRegion();
  else
    EditTool::cancel();
}

void RegionTool::clear() {
  region_.reset();
  points_.clear();
  selectedOutline_.clear();
  view_->setOverlay({});
  emit regionChanged();
  emit hintChanged();
}

void RegionTool::showRegion() {
  view_->setOverlay(
      region_ ? std::vector<std::vector<Point2>>{selectedOutline_} : std::vector<std::vector<Point2>>{},
      true);
}

}  // namespace harley::ui
