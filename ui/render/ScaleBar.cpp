#include "render/ScaleBar.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <cmath>

namespace harley::ui {

namespace {
constexpr double kTargetPixels = 100.0;  // logical pixels
constexpr double kMargin = 20.0;
}  // namespace

ScaleBar::ScaleBar(vtkRenderer* renderer) {
  points_ = vtkSmartPointer<vtkPoints>::New();
  points_->SetNumberOfPoints(6);
  for (int k = 0; k < 6; ++k) points_->SetPoint(k, 0, 0, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType bar[2] = {0, 1}, left[2] = {2, 3}, right[2] = {4, 5};
  lines->InsertNextCell(2, bar);
  lines->InsertNextCell(2, left);
  lines->InsertNextCell(2, right);
  vtkNew<vtkPolyData> data;
  data->SetPoints(points_);
  data->SetLines(lines);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(data);
  bar_ = vtkSmartPointer<vtkActor2D>::New();
  bar_->SetMapper(mapper);
  bar_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  bar_->GetProperty()->SetLineWidth(2);
  text_ = vtkSmartPointer<vtkTextActor>::New();
  text_->GetTextProperty()->SetFontSize(13);
  text_->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  text_->GetTextProperty()->SetJustificationToCentered();
  renderer->AddActor2D(bar_);
  renderer->AddActor2D(text_);
}

ScaleBar::~ScaleBar() = default;

void ScaleBar::setVisible(bool on) {
  visible_ = on;
  bar_->SetVisibility(on && pixels_ > 0);
  text_->SetVisibility(on && pixels_ > 0);
}

double ScaleBar::roundLength(double atMost) {
  if (!(atMost > 0.0) || !std::isfinite(atMost)) return 0.0;
  const double power = std::pow(10.0, std::floor(std::log10(atMost)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * power <= atMost * (1 + 1e-12)) return m * power;
  return power;
}

void ScaleBar::update(double modelPerPixel, double dpr) {
  length_ = roundLength(kTargetPixels * dpr * modelPerPixel);
  pixels_ = length_ > 0.0 ? length_ / modelPerPixel : 0.0;
  label_ = QString::number(length_, 'g', 3);
  const double x0 = kMargin * dpr, y0 = kMargin * dpr, x1 = x0 + pixels_, tick = 5 * dpr;
  points_->SetPoint(0, x0, y0, 0);
  points_->SetPoint(1, x1, y0, 0);
  points_->SetPoint(2, x0, y0 - tick, 0);
  points_->SetPoint(3, x0, y0 + tick, 0);
  points_->SetPoint(4, x1, y0 - tick, 0);
  points_->SetPoint(5, x1, y0 + tick, 0);
  points_->Modified();
  text_->SetInput(label_.toUtf8().constData());
  text_->SetPosition(0.5 * (x0 + x1), y0 + tick + 2 * dpr);
  setVisible(visible_);
}

}  // namespace harley::ui
