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
  /// Threads (0: the process's count, util/Parallel.h). With 2 or more, a MaxMin (Delaunay) triangulation
  /// in the spatial order of at least `parallelFromPoints` points is made in two halves at once and merged
  /// exactly (triangulate/ParallelDelaunay.h); MinMax and the file order are made in order.
  unsigned threads = 0;
  std::size_t parallelFromPoints = 100000;
  /// The mesh's arrays are reserved for at least this many vertices (and twice as many triangles), so that
  /// the parallel merge can assemble the whole in the left half's arrays without moving them.
  std::size_t reserveVertices = 0;
  /// For the test of the fallback only: the merge drops one triangle, so its own check must fail and the
  /// triangulation be made in order.
  bool spoilMergeForTesting = false;
};

/// How a triangulation was made.
enum class TriangulationPath {
  InOrder,   ///< one insertion loop over every point
  Halves,    ///< two halves at once, merged exactly (ParallelDelaunay.h)
  FellBack,  ///< the halves' merge failed its own check, so the points were inserted in order after all
};

struct PointCloudTriangulation {
  /// The triangulation. Its vertices are the distinct input points, numbered in insertion order.
  Mesh mesh;
  /// For each input point, the mesh vertex it became (exact duplicates share the vertex of the first one).
  std::vector<VertexId> vertexOfInput;
  /// How many input points were exact duplicates of an earlier one and were merged.
  std::size_t duplicateCount = 0;
  TriangulationPath path = TriangulationPath::InOrder;
  /// With Halves: how many points the merge triangulated again (the vertices near the cut).
  std::size_t mergePoints = 0;
};

/// Triangulates the convex hull of `points` by incremental insertion and local edge swapping with the chosen
/// criterion. Throws GeometryError when the points are fewer than three distinct ones, all collinear, or not
/// finite; OperationCancelled when the observer asks (the partial result is discarded).
PointCloudTriangulation triangulatePointCloud(std::span<const Point2> points,
                                              const TriangulationOptions& options);
/// The same, taking the points: their memory is given back as soon as the triangulation holds the copies it
/// works on (the halves' shares, the points in insertion order), before the mesh's arrays are reserved, so
/// those arrays reuse it and the run's peak holds one copy of the points less (issue 20 item 5). The result
/// is the one the span form gives. `points` is emptied once those copies are made (so a cancelled call may
/// leave it empty); a call refused for its points (too few, all on a line, not finite) leaves it as it was.
PointCloudTriangulation triangulatePointCloud(std::vector<Point2>&& points,
                                              const TriangulationOptions& options);

}  // namespace harley
