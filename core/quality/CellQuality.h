#pragma once
/// \file CellQuality.h
/// Shape measures of a triangle and their summary over a mesh: what the Quality panel and `harley`'s screen
/// output show. Refinement's own measures (refine/RefinementMeasure.h) order cells without trigonometry.

#include <array>
#include <cstddef>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"

namespace harley {

/// HARLEY's aspect ratio: circumradius over twice the inradius; 1 for an equilateral triangle, growing
/// without bound as the triangle degenerates (infinity for a zero-area one).
double aspectRatio(const Point2& a, const Point2& b, const Point2& c);
/// The smallest and largest interior angles, in degrees.
double minAngleDegrees(const Point2& a, const Point2& b, const Point2& c);
double maxAngleDegrees(const Point2& a, const Point2& b, const Point2& c);

/// The measures a cell can be coloured by.
enum class CellMeasure { MinAngle, MaxAngle, AspectRatio, Area };
const char* cellMeasureName(CellMeasure m);

/// Per-cell values of one measure, in cell order (the real triangles in slot order, as gridFromMesh numbers
/// them).
std::vector<double> cellMeasure(const Mesh& mesh, CellMeasure measure);

struct MeshQuality {
  std::size_t cells = 0, edges = 0, points = 0, boundaryEdges = 0;
  double minAngle = 0.0, maxAngle = 0.0;  ///< degrees, over all cells
  double maxAspectRatio = 0.0;
  /// Histogram of the cells' minimum angles: bin k counts angles in [k*6, (k+1)*6) degrees (60 is the most a
  /// minimum angle can be, and falls in the last bin).
  std::array<std::size_t, 10> minAngleHistogram{};
};

MeshQuality meshQuality(const Mesh& mesh);

}  // namespace harley
