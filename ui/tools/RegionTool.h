#pragma once
/// \file RegionTool.h
/// Select a region: drag a box, or draw a lasso (freehand polygon), shown as a rubber band and kept
/// after the release; Refine region and Smooth region work on the cells inside it.

#include <optional>
#include <vector>

#include "edit/Region.h"
#include "tools/EditTool.h"

namespace harley::ui {

class RegionTool : public EditTool {
  Q_OBJECT
 public:
  enum class Shape { Box, Lasso };
  RegionTool(Shape shape, EditController* controller, MeshView* view, QObject* parent = nullptr);

  QString name() const override;
  QString hint() const override;
  bool press(const Point2& at) override;
  void drag(const Point2& at) override;
  void release(const Point2& at) override;
  void cancel() override;

  /// The region selected last (nullopt before any); cleared by clear().
  const std::optional<Region>& region() const { return region_; }
  void clear();
  /// Draws the selected region again (after another tool drew over the view).
  void showRegion();

 signals:
  void regionChanged();

 private:
  std::vector<Point2> outline() const;

  Shape shape_;
  bool dragging_ = false;
  std::vector<Point2> points_;  // box: the two corners; lasso: the path
  std::optional<Region> region_;
  std::vector<Point2> selectedOutline_;  // the selected region's rubber band
};

}  // namespace harley::ui
