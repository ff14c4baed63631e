#include "render/ContourLines.h"

#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>

#include <algorithm>
#include <cmath>

namespace harley::ui {

vtkSmartPointer<vtkPolyData> contourLines(vtkPoints* points, vtkCellArray* triangles,
                                          std::span<const double> scalar, std::span<const double> levels) {
  vtkNew<vtkCellArray> defined;
  vtkNew<vtkIdList> ids;
  triangles->InitTraversal();
  while (triangles->GetNextCell(ids)) {
    bool finite = true;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      const vtkIdType v = ids->GetId(k);
      finite = finite && v >= 0 && std::size_t(v) < scalar.size() && std::isfinite(scalar[std::size_t(v)]);
    }
    if (finite) defined->InsertNextCell(ids);
  }
  vtkNew<vtkDoubleArray> values;
  values->SetName("contoured");
  values->SetNumberOfValues(vtkIdType(scalar.size()));
  for (std::size_t k = 0; k < scalar.size(); ++k)
    values->SetValue(vtkIdType(k), std::isfinite(scalar[k]) ? scalar[k] : 0.0);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(defined);
  input->GetPointData()->SetScalars(values);
  vtkNew<vtkContourFilter> filter;
  filter->SetInputData(input);
  filter->SetNumberOfContours(int(levels.size()));
  for (std::size_t k = 0; k < levels.size(); ++k) filter->SetValue(int(k), levels[k]);
  filter->ComputeScalarsOff();
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(filter->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->Update();
  vtkSmartPointer<vtkPolyData> out = stripper->GetOutput();
  return out;
}

vtkSmartPointer<vtkPolyData> dashedLines(vtkPolyData* lines, double dash, double gap) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> pieces;
  out->SetPoints(points);
  out->SetLines(pieces);
  if (!lines || !lines->GetLines() || !(dash > 0) || !(gap >= 0)) return out;
  const double period = dash + gap;
  vtkCellArray* in = lines->GetLines();
  vtkNew<vtkIdList> ids;
  in->InitTraversal();
  while (in->GetNextCell(ids)) {
    double along = 0.0;  // arc length at the start of the current segment
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k) {
      double a[3], b[3];
      lines->GetPoint(ids->GetId(k), a);
      lines->GetPoint(ids->GetId(k + 1), b);
      const double length = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      if (length <= 0) continue;
      // The dashes [n period, n period + dash) that meet this segment [along, along + length).
      for (double start = std::floor(along / period) * period; start < along + length; start += period) {
        const double s0 = std::max(start, along), s1 = std::min(start + dash, along + length);
        if (s1 <= s0) continue;
        const double t0 = (s0 - along) / length, t1 = (s1 - along) / length;
        const vtkIdType p0 = points->InsertNextPoint(a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1]),
                                                     a[2] + t0 * (b[2] - a[2]));
        const vtkIdType p1 = points->InsertNextPoint(a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1]),
                                                     a[2] + t1 * (b[2] - a[2]));
        const vtkIdType piece[2] = {p0, p1};
        pieces->InsertNextCell(2, piece);
      }
      along += length;
    }
  }
  return out;
}

}  // namespace harley::ui
