#pragma once
/// \file MoveTool.h
/// Drag a vertex: press near it (within a few pixels), drag with a live preview (the rubber band of the
/// cells round it, drawn with the vertex at the cursor; the mesh itself is untouched), release to move it
/// there (one edit; refused with a message when a cell would fold or a curve would cross, or when it would
/// change the domain's shape: a curve corner, or a curve point off its straight segment, which Ctrl forces).
/// A click without a drag (the cursor within kClickPixels of the press) moves nothing. A press away from
/// every vertex pans.

#include <array>
#include <vector>

#include "mesh/Mesh.h"
#include "tools/EditTool.h"

namespace harley::ui {

class MoveTool : public EditTool {
  Q_OBJECT
 public:
  /// How close (widget pixels) a press must be to a vertex to take it.
  static constexpr double kGrabPixels = 12.0;
  /// A release within this many widget pixels of the press, the cursor never farther, is a click: no move.
  static constexpr double kClickPixels = 3.0;

  using EditTool::EditTool;
  QString name() const override { return tr("Move"); }
  QString hint() const override;
  bool press(const Point2& at) override;
  void drag(const Point2& at) override;
  void release(const Point2& at) override;
  void cancel() override;

  /// The vertex being dragged (kNoId when none).
  VertexId vertex() const { return vertex_; }

 private:
  void preview(const Point2& at);

  bool farFromPress(const Point2& at) const;

  VertexId vertex_ = kNoId;
  Point2 pressAt_;
  bool dragged_ = false;  // the cursor went farther than kClickPixels from the press
  // The cells round the vertex: their corners, the vertex's own place marked kNoId.
  std::vector<std::array<VertexId, 3>> star_;
};

}  // namespace harley::ui
