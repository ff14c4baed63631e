#include "render/ColourLegend.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace harley::ui {

namespace {

// Logical pixels (times the device pixel ratio when laid out).
constexpr double kMargin = 12.0, kSwatch = 16.0, kGap = 6.0, kRowGap = 3.0;
constexpr int kRampSteps = 64, kRampLabels = 5;
constexpr int kTitleSize = 14, kLabelSize = 12;

void styleText(vtkTextActor* t, int size) {
  vtkTextProperty* p = t->GetTextProperty();
  p->SetFontSize(size);
  p->SetColor(1.0, 1.0, 1.0);
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToTop();
  p->SetShadow(true);
}

// The text's size in device pixels at `dpi`: width and height (0 for an empty text).
std::array<double, 2> measure(vtkTextActor* t, int dpi) {
  const char* text = t->GetInput();
  if (!text || !*text) return {0.0, 0.0};
  int bbox[4] = {0, 0, 0, 0};
  if (!vtkTextRenderer::GetInstance()->GetBoundingBox(t->GetTextProperty(), text, bbox, dpi))
    return {0.0, 0.0};
  return {double(bbox[1] - bbox[0] + 1), double(bbox[3] - bbox[2] + 1)};
}

void addQuad(vtkPoints* points, vtkCellArray* cells, vtkUnsignedCharArray* colours, double x0, double y0,
             double x1, double y1, const double rgb[3]) {
  const vtkIdType first = points->GetNumberOfPoints();
  points->InsertNextPoint(x0, y0, 0.0);
  points->InsertNextPoint(x1, y0, 0.0);
  points->InsertNextPoint(x1, y1, 0.0);
  points->InsertNextPoint(x0, y1, 0.0);
  const vtkIdType ids[4] = {first, first + 1, first + 2, first + 3};
  cells->InsertNextCell(4, ids);
  colours->InsertNextTuple3(std::lround(rgb[0] * 255), std::lround(rgb[1] * 255), std::lround(rgb[2] * 255));
}

}  // namespace

ColourLegend::ColourLegend(vtkRenderer* renderer) : renderer_(renderer) {
  title_ = vtkSmartPointer<vtkTextActor>::New();
  styleText(title_, kTitleSize);
  title_->GetTextProperty()->BoldOn();
  swatchData_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(swatchData_);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  swatches_ = vtkSmartPointer<vtkActor2D>::New();
  swatches_->SetMapper(mapper);
  renderer_->AddActor2D(swatches_);
  renderer_->AddActor2D(title_);
  hide();
}

ColourLegend::~ColourLegend() {
  renderer_->RemoveActor2D(swatches_);
  renderer_->RemoveActor2D(title_);
  clearLabels();
}

void ColourLegend::clearLabels() {
  for (const auto& l : labels_) renderer_->RemoveActor2D(l);
  labels_.clear();
}

vtkTextActor* ColourLegend::label(std::size_t k) {
  while (labels_.size() <= k) {
    labels_.push_back(vtkSmartPointer<vtkTextActor>::New());
    styleText(labels_.back(), kLabelSize);
    renderer_->AddActor2D(labels_.back());
  }
  return labels_[k];
}

void ColourLegend::showRamp(const QString& title, vtkScalarsToColors* colours, double min, double max) {
  visible_ = true;
  categorical_ = false;
  colours_ = colours;
  min_ = min;
  max_ = max;
  entries_.clear();
  rampLabels_.clear();
  clearLabels();
  title_->SetInput(title.toUtf8().constData());
  for (int k = 0; k < kRampLabels; ++k) {
    rampLabels_.push_back(QString::number(min + (max - min) * k / (kRampLabels - 1), 'g', 4));
    label(std::size_t(k))->SetInput(rampLabels_.back().toUtf8().constData());
  }
}

void ColourLegend::showCategories(const QString& title, std::vector<Entry> entries) {
  visible_ = true;
  categorical_ = true;
  colours_ = nullptr;
  entries_ = std::move(entries);
  rampLabels_.clear();
  clearLabels();
  title_->SetInput(title.toUtf8().constData());
}

void ColourLegend::hide() {
  visible_ = false;
  entries_.clear();
  rampLabels_.clear();
  clearLabels();
  shownEntries_ = 0;
  title_->SetInput("");
  title_->SetVisibility(false);
  swatches_->SetVisibility(false);
  box_ = {};
}

double ColourLegend::reservedWidth() const { return visible_ ? box_[2] - box_[0] + 2 * margin_ : 0.0; }

void ColourLegend::layout(int width, int height, int dpi) {
  if (!visible_ || width <= 0 || height <= 0) {
    box_ = {};
    return;
  }
  const double dpr = std::max(1.0, dpi / 72.0);
  const double margin = kMargin * dpr, swatch = kSwatch * dpr, gap = kGap * dpr, rowGap = kRowGap * dpr;
  margin_ = margin;
  const std::array<double, 2> title = measure(title_, dpi);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  double labelWidth = 0.0, labelHeight = 0.0;
  std::size_t labelCount = 0;
  const double usable = std::max(0.0, height - 2 * margin - title[1] - gap);
  if (categorical_) {
    // As many rows as fit in the view's height (and kMaxEntries); the last says how many there are when
    // not all are listed.
    if (!entries_.empty()) {
      label(0)->SetInput(entries_[0].label.toUtf8().constData());
      labelHeight = measure(label(0), dpi)[1];
    }
    const double row = std::max(swatch, labelHeight) + rowGap;
    std::size_t rows = std::min<std::size_t>(entries_.size(), kMaxEntries);
    rows = std::min<std::size_t>(rows, std::size_t(std::max(1.0, std::floor(usable / row))));
    shownEntries_ = rows < entries_.size() && rows > 0 ? rows - 1 : rows;
    labelCount = rows;
    for (std::size_t k = 0; k < shownEntries_; ++k)
      label(k)->SetInput(entries_[k].label.toUtf8().constData());
    if (shownEntries_ < entries_.size() && rows > 0)
      label(shownEntries_)
          ->SetInput(QStringLiteral("\u2026 %1 in all").arg(entries_.size()).toUtf8().constData());
    for (std::size_t k = 0; k < labelCount; ++k) labelWidth = std::max(labelWidth, measure(label(k), dpi)[0]);
    const double contentWidth = std::max(title[0], swatch + gap + labelWidth);
    const double contentHeight = title[1] + gap + rows * row;
    const double x0 = width - margin - contentWidth;
    const double top = std::min(height - margin, 0.5 * (height + contentHeight));
    title_->SetPosition(x0, top);
    double y = top - title[1] - gap;
    for (std::size_t k = 0; k < rows; ++k, y -= row) {
      vtkTextActor* text = label(k);
      text->SetPosition(x0 + swatch + gap, y - 0.5 * (row - rowGap - labelHeight));
      if (k < shownEntries_)
        addQuad(points, cells, rgb, x0, y - swatch, x0 + swatch, y, entries_[k].colour.data());
    }
    box_ = {x0, top - contentHeight, x0 + contentWidth, top};
  } else {
    // A ramp half the view's height at most, its five values beside it from the bottom (min) up.
    for (std::size_t k = 0; k < rampLabels_.size(); ++k) {
      const std::array<double, 2> s = measure(label(k), dpi);
      labelWidth = std::max(labelWidth, s[0]);
      labelHeight = std::max(labelHeight, s[1]);
    }
    labelCount = rampLabels_.size();
    const double bar = std::max(4 * labelHeight, std::min(0.5 * height, usable - labelHeight));
    const double contentWidth = std::max(title[0], swatch + gap + labelWidth);
    const double contentHeight = title[1] + gap + 0.5 * labelHeight + bar + 0.5 * labelHeight;
    const double x0 = width - margin - contentWidth;
    const double top = std::min(height - margin, 0.5 * (height + contentHeight));
    title_->SetPosition(x0, top);
    const double barTop = top - title[1] - gap - 0.5 * labelHeight, barBottom = barTop - bar;
    for (int s = 0; s < kRampSteps; ++s) {
      const double v = min_ + (max_ - min_) * (s + 0.5) / kRampSteps;
      double colour[3] = {0.5, 0.5, 0.5};
      if (colours_) colours_->GetColor(v, colour);
      addQuad(points, cells, rgb, x0, barBottom + bar * s / kRampSteps, x0 + swatch,
              barBottom + bar * (s + 1) / kRampSteps, colour);
    }
    for (std::size_t k = 0; k < labelCount; ++k)
      label(k)->SetPosition(x0 + swatch + gap,
                            barBottom + bar * double(k) / (labelCount - 1) + 0.5 * labelHeight);
    box_ = {x0, top - contentHeight, x0 + contentWidth, top};
  }
  for (std::size_t k = 0; k < labels_.size(); ++k) labels_[k]->SetVisibility(k < labelCount);
  swatchData_->SetPoints(points);
  swatchData_->SetPolys(cells);
  swatchData_->GetCellData()->SetScalars(rgb);
  swatchData_->Modified();
  title_->SetVisibility(true);
  swatches_->SetVisibility(true);
}

}  // namespace harley::ui
