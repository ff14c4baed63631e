#pragma once
/// \file ParallelDelaunay.h
/// The Delaunay triangulation of a point cloud on two threads (issue 20 item 5), exact.
///
/// The points are cut at xm, the median x of an even sample of them: L holds those with x < xm, R those with
/// x >= xm, and DT(L) and DT(R) are made at once, each by the one insertion loop (triangulatePointCloud in
/// order). A triangle of DT(L) whose circumcircle lies strictly left of the line x = xm holds no point of R
/// either, so it is a triangle of DT(L u R): it is *final* (likewise right of the line for R). The test is
/// conservative: when rounding could matter it says "not final", which only makes the merge do more. The
/// triangles that are not final are found by a walk from the hull's ghosts through those the test finds not
/// final (they are connected to the ghosts that way), so the test runs near the cut only. Every
/// other triangle of DT(L u R) has its three corners in S, the corners of the non-final triangles (ghosts
/// included): a vertex p all of whose triangles are final has its Voronoi cell in L, the hull of their
/// circumcentres, strictly left of the line, and since c.x + |c - p| is convex in c and below xm at each
/// circumcentre, every circle through p centred in that cell, so every empty circle through p, is strictly
/// left of the line too. So DT(S) is made, and its triangles that are not final on their own side join the
/// final ones.
///
/// The merge checks itself before it answers: every edge of the assembly is met from both sides, the cell
/// count is Euler's (2V - H - 2 for H hull edges), and every edge with a merged triangle on a side is
/// locally Delaunay by the exact incircle predicate. When a check fails (or a half cannot be triangulated,
/// being collinear), it answers nothing and the caller triangulates the points in order.
///
/// The whole is assembled in DT(L)'s own arrays (reserved for all the points when L is triangulated, so
/// nothing is copied but R's part): vertices are numbered L's first (in L's insertion order), then R's; L's
/// final triangles keep their slots, and the merged ones (the hull's ghosts among them), then R's final
/// ones, take DT(L)'s other slots in order and then the slots after its last. On inputs in general position
/// the cells are the sequential run's (the Delaunay triangulation is unique); with cocircular points either
/// is Delaunay.

#include <optional>
#include <span>

#include "triangulate/Triangulation.h"

namespace harley {

/// The triangulation of `points` (finite, at least 3) made as above with `options.criterion` MaxMin, or
/// nothing when the parallel path gives up. Throws OperationCancelled when the observer asks.
std::optional<PointCloudTriangulation> triangulateInHalves(std::span<const Point2> points,
                                                           const TriangulationOptions& options);
/// The same for points the call may free (triangulatePointCloud's owning form): `owned` holds the points
/// `points` views, and is emptied once the halves have their shares. When the parallel path then gives up,
/// `owned` is given the points again, in input order, from the halves, so the caller can go in order.
std::optional<PointCloudTriangulation> triangulateInHalves(std::span<const Point2> points,
                                                           std::vector<Point2>* owned,
                                                           const TriangulationOptions& options);

}  // namespace harley
