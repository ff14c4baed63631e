#include "render/CellNumbers.h"

#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <string>

namespace harley::ui {

CellNumbers::CellNumbers(vtkRenderer* renderer) : renderer_(renderer) {}

CellNumbers::~CellNumbers() { clear(); }

void CellNumbers::clear() {
  for (auto& a : labels_) renderer_->RemoveActor2D(a);
  labels_.clear();
  shown_ = 0;
}

long long CellNumbers::update(const Mesh& mesh, std::span<const TriangleId> slots,
                              std::span<const std::size_t> number, const ViewFrame& frame,
                              const double box[4], long long limit) {
  struct Label {
    double x, y;
    std::size_t n;
  };
  std::vector<Label> inView;
  long long count = 0;
  for (TriangleId t : slots) {
    const Triangle& T = mesh.triangle(t);
    const Point2 &a = mesh.point(T.v[0]), &b = mesh.point(T.v[1]), &c = mesh.point(T.v[2]);
    const auto r = frame.toRender({(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0});
    if (r[0] < box[0] || r[0] > box[1] || r[1] < box[2] || r[1] > box[3]) continue;
    if (++count <= limit) inView.push_back({r[0], r[1], t < number.size() ? number[t] : 0});
  }
  if (count > limit) inView.clear();
  while (labels_.size() < inView.size()) {
    auto a = vtkSmartPointer<vtkTextActor>::New();
    a->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    a->GetTextProperty()->SetFontSize(12);
    a->GetTextProperty()->SetColor(0.05, 0.05, 0.05);
    a->GetTextProperty()->SetJustificationToCentered();
    a->GetTextProperty()->SetVerticalJustificationToCentered();
    renderer_->AddActor2D(a);
    labels_.push_back(a);
  }
  for (std::size_t k = 0; k < labels_.size(); ++k) {
    const bool on = k < inView.size();
    labels_[k]->SetVisibility(on);
    if (!on) continue;
    labels_[k]->SetInput(std::to_string(inView[k].n).c_str());
    labels_[k]->GetPositionCoordinate()->SetValue(inView[k].x, inView[k].y, 0.0);
  }
  shown_ = int(inView.size());
  return count;
}

}  // namespace harley::ui
