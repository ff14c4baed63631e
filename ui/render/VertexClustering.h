#pragma once
/// \file VertexClustering.h
/// A coarse copy of a triangle data set for drawing while the camera moves (render/InteractionLod.h):
/// vertex clustering on a uniform grid of square bins over the bounds of the cells' corners. Each point of
/// a cell maps to its bin's representative, the point of the bin nearest the mean of the bin's points (an
/// input point, so the outline keeps roughly its shape); a triangle survives when its three corners map to
/// three different bins, once per set of three bins. Cells larger than a bin therefore survive (their
/// corners move within their bins, not at all when they are alone in them), so a graded mesh keeps its
/// coarse cells. The data travel generically: the point data of each representative and the cell data of
/// each surviving triangle are copied (vtkPointData / vtkCellData CopyAllocate and CopyData), whatever the
/// arrays. vtkQuadricClustering does the like with optimal positions but drops the point data.

#include <vtkSmartPointer.h>

#include <cstdint>

class vtkPolyData;

namespace harley::ui {

/// The grid of square bins: bin (i, j) holds x in [x0 + i size, x0 + (i + 1) size) (the last column and
/// row also their upper edge), likewise y; bins are numbered i + nx j.
struct ClusterGrid {
  double x0 = 0.0, y0 = 0.0, size = 1.0;
  int nx = 1, ny = 1;
  /// The bin of a point (points outside are clamped into the edge bins).
  std::int64_t binOf(double x, double y) const;
  std::int64_t binCount() const { return std::int64_t(nx) * ny; }
};

/// The grid of about `bins` square bins over the bounds of the corners of `input`'s polys (one bin when
/// they have no extent).
ClusterGrid clusterGridFor(vtkPolyData* input, double bins);

/// The clustered copy of `input`'s triangles (its other polys, lines and vertices are not carried) on
/// `grid`: points are the representatives used, in the order first used, with their point data; polys are
/// the surviving triangles, in the order of their first input cell, with that cell's cell data.
vtkSmartPointer<vtkPolyData> clusterVertices(vtkPolyData* input, const ClusterGrid& grid);

/// A clustered copy of at most about `targetCells` triangles: the grid starts at targetCells /
/// kCellsPerBin bins and is made coarser while the copy has more (a few tries). `grid` receives the grid
/// used.
vtkSmartPointer<vtkPolyData> clusterToTarget(vtkPolyData* input, long long targetCells,
                                             ClusterGrid* grid = nullptr);

/// Surviving triangles per bin on a fine uniform mesh, for the first grid clusterToTarget tries: 2.0 was
/// measured on the benchmark's 10^6-cell square (docs/performance.md); a little more, so the first grid
/// lands under the target.
inline constexpr double kCellsPerBin = 2.1;

}  // namespace harley::ui
