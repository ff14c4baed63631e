#pragma once
/// \file Triangulation.h
/// Triangulating a point cloud (the manual's Case 1): the public entry of the engine for bulk insertion.

#include <cstddef>
#include <span>
#include <vector>

#include "geometry/Point.h"
#include "mesh/Mesh.h"
#include "triangulate/SwapCriterion.h"
#include "util/Progress.h"

namespace harley {

/// In which order the points are inserted.
enum class InsertionOrder {
  Spatial,  ///< randomised rounds, each sorted along a Hilbert curve (BRIO): short walks, fast
  File,     ///< the order of the input, as HARLEY did
};

struct TriangulationOptions {
  SwapCriterion criterion = SwapCriterion::MaxMin;
  InsertionOrder order = InsertionOrder::Spatial;
  ProgressObserver* observer = nullptr;
};

struct PointCloudTriangulation {
  /// The triangulation. Its vertices are the distinct input points, numbered in insertion order.
  Mesh mesh;
  /// For each input point, the mesh vertex it became (exact duplicates share the vertex of the first one).
  std::vector<VertexId> vertexOfInput;
  /// How many input points were exact duplicates of an earlier one and were merged.
  std::size_t duplicateCount = 0;
};

/// Triangulates the convex hull of `points` by incremental insertion and local edge swapping with the chosen
/// criterion. Throws GeometryError when the points are fewer than three distinct ones, all collinear, or not
/// finite; OperationCancelled when the observer asks (the partial result is discarded).
PointCloudTriangulation triangulatePointCloud(std::span<const Point2> points,
                                              const TriangulationOptions& options);

}  // namespace harley
