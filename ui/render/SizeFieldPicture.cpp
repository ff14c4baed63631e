#include "render/SizeFieldPicture.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/RenderData.h"
#include "vtk/MeshToVtk.h"

namespace harley::ui {

namespace {

// The x where the curves' segments cross the line at height y, in increasing order: between the first two
// the point is inside the domain, between the next two outside, and so on (a segment counts when y is in
// [lower end, upper end), so a vertex on the line is crossed once).
std::vector<double> crossingsAt(const std::vector<std::vector<Point2>>& curves, double y) {
  std::vector<double> xs;
  for (const std::vector<Point2>& c : curves)
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Point2& a = c[k];
      const Point2& b = c[(k + 1) % c.size()];
      if ((a.y <= y) == (b.y <= y)) continue;
      xs.push_back(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
    }
  std::sort(xs.begin(), xs.end());
  return xs;
}

bool insideAt(const std::vector<double>& crossings, double x) {
  const auto before = std::lower_bound(crossings.begin(), crossings.end(), x) - crossings.begin();
  return before % 2 == 1;
}

}  // namespace

SizeFieldPicture sizeFieldPicture(const SizeField& h, const std::vector<std::vector<Point2>>& curves) {
  SizeFieldPicture picture;
  MeshField& field = picture.field;
  field.location = MeshField::Location::Point;
  field.name = "size";
  field.title = QStringLiteral("Size h");
  ModelBounds box;
  for (const std::vector<Point2>& c : curves)
    for (const Point2& p : c) box.add(p);
  const double longer = std::max(box.width(), box.height());
  if (box.empty() || !(box.width() > 0) || !(box.height() > 0)) return picture;
  const double s = longer / (kPictureNodes - 1);
  const int nx = int(std::ceil(box.width() / s)) + 1, ny = int(std::ceil(box.height() / s)) + 1;
  std::vector<Point2> nodes;
  nodes.reserve(std::size_t(nx) * std::size_t(ny));
  field.values.reserve(nodes.capacity());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Point2 p{box.xmin + i * s, box.ymin + j * s};
      nodes.push_back(p);
      field.values.push_back(h.sizeAt(p));
    }
  const auto id = [nx](int i, int j) { return vtkIdType(j) * nx + i; };
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int j = 0; j + 1 < ny; ++j) {
    const std::vector<double> crossings = crossingsAt(curves, box.ymin + (j + 0.5) * s);
    for (int i = 0; i + 1 < nx; ++i) {
      if (!insideAt(crossings, box.xmin + (i + 0.5) * s)) continue;
      const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const vtkIdType first[3] = {a, b, d}, second[3] = {b, c, d};  // cut along (i+1, j) - (i, j+1)
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
      for (vtkIdType v : {a, b, c, d}) {
        lo = std::min(lo, field.values[std::size_t(v)]);
        hi = std::max(hi, field.values[std::size_t(v)]);
      }
    }
  }
  if (lo > hi) lo = hi = 0.0;  // no square inside
  field.min = field.colourMin = lo;
  field.max = field.colourMax = hi;
  if (!(field.colourMax > field.colourMin)) field.colourMax = field.colourMin + 1.0;
  picture.data = vtkSmartPointer<vtkPolyData>::New();
  picture.data->SetPoints(renderPoints(nodes));
  picture.data->SetPolys(triangles);
  picture.data->GetPointData()->AddArray(vtkio::scalarArray(field.values, field.name.c_str()));
  return picture;
}

}  // namespace harley::ui
