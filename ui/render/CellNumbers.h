#pragma once
/// \file CellNumbers.h
/// Cell numbers written at the cells' centroids (numbered as in the exported grid, from 1), drawn only
/// when few cells are in view (DisplayOptions::kMaxNumberedCells): a million labels would be noise and
/// would cost seconds per frame.

#include <vtkSmartPointer.h>

#include <span>
#include <vector>

#include "mesh/Mesh.h"
#include "render/RenderData.h"

class vtkRenderer;
class vtkTextActor;

namespace harley::ui {

class CellNumbers {
 public:
  explicit CellNumbers(vtkRenderer* renderer);
  ~CellNumbers();
  /// Removes every label.
  void clear();
  /// Labels the shown cells (`slots`, each numbered `number[slot]`) whose centroids lie in the render-
  /// coordinate box [x0, x1] x [y0, y1], if at most `limit` do; returns how many are in it.
  long long update(const Mesh& mesh, std::span<const TriangleId> slots, std::span<const std::size_t> number,
                   const ViewFrame& frame, const double box[4], long long limit);
  int labelCount() const { return shown_; }

 private:
  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  int shown_ = 0;
};

}  // namespace harley::ui
