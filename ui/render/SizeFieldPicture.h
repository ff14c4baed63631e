#pragma once
/// \file SizeFieldPicture.h
/// The size field h drawn before there is a mesh to colour (issue 19: "h shown as a colour map with
/// contours before meshing"): a uniform grid over the curves' bounding box, at most kPictureNodes nodes
/// along its longer side, each node holding h there; the grid's squares whose centre is inside the domain
/// (inside the outer curve and outside every hole: an odd number of curves round it) are drawn, each as two
/// triangles, so the picture is the domain to within one square. The mesh view colours it with the mesh's
/// lookup table and draws its contour lines with the mesh's contour filter (render/ContourLines.h).

#include <vtkSmartPointer.h>

#include <vector>

#include "geometry/Point.h"
#include "model/Fields.h"
#include "size/SizeField.h"

class vtkPolyData;

namespace harley::ui {

/// Nodes along the longer side of the curves' box.
inline constexpr int kPictureNodes = 400;

struct SizeFieldPicture {
  /// The grid's nodes (model coordinates, z = 0) with the point array "size", and the triangles of the
  /// squares inside the domain; null when the curves bound no area.
  vtkSmartPointer<vtkPolyData> data;
  /// h per node (Location::Point), with its range over the drawn triangles' corners.
  MeshField field;
};

/// The picture of `h` over the domain the closed polygons `curves` bound.
SizeFieldPicture sizeFieldPicture(const SizeField& h, const std::vector<std::vector<Point2>>& curves);

}  // namespace harley::ui
