#pragma once
/// \file SizeSmoothing.h
/// The size smoothing that follows refinement to a size field (issue 19's gradation "in the result"):
/// refinement alone leaves each cell's longest edge anywhere in about [0.7, 1.4] h, so that two cells side
/// by side differ by up to 2x even where h is constant. Each sweep moves every free vertex (the one
/// smoothing loop, Smoothing.h's smoothVertices, with a rule of its own) toward the average of the points
/// its neighbours would put it at, each at kSpringRestLength from it in the field's metric at the edge's
/// midpoint (a spring of that rest length along each edge), over-relaxed, then swaps the edges round the
/// moved vertices back to the criterion. A move is refused when it would take the smallest angle of the
/// vertex's cells below both what it was and `keepAngle`, so smoothing does not undo a minimum-angle
/// refinement.
///
/// A vertex is swept again only while it or a neighbour moved by more than 1% of h in the sweep before.
///
/// Fixed: what smoothing always fixes (the ends of constrained edges, so curve and boundary-layer vertices,
/// the hull, holes). Only the edges of cells with a moved corner are given to the swaps, and a swap's
/// propagation stops at constrained edges; so a boundary layer's cells, whose corners are all fixed and
/// whose sides are all constrained, keep their MinMax diagonals. The number of sweeps is fixed, so it ends;
/// refinement runs again afterwards (pipeline/Refine.cpp) to restore its target where a move lengthened
/// an edge.

#include <cstddef>

#include "mesh/Mesh.h"
#include "size/SizeField.h"
#include "triangulate/SwapCriterion.h"
#include "util/Progress.h"

namespace harley {

/// Sweeps after a refinement to a size field: the share of neighbouring cells within the grading ratio
/// plus 10% against the time (docs/performance.md, "Size field (issue 19)").
inline constexpr int kSizeSmoothingSweeps = 3;
/// Each move goes this many times the step to the springs' average (successive over-relaxation): on the
/// NLR 7301 case 3 sweeps at 1.5 even the cells out as well as 4 to 6 at 1 (docs/performance.md).
inline constexpr double kSizeSmoothingOverRelaxation = 1.5;
/// The springs' rest length in the metric: above 1, as DistMesh's 1.2, so that they push apart and spread
/// the refined points evenly instead of letting them bunch (refinement leaves edges of about 0.9 h).
inline constexpr double kSpringRestLength = 1.15;
/// With no minimum angle asked, the angle a move may not push a cell below (unless it was below already).
inline constexpr double kSizeSmoothingKeepAngle = 30.0;

struct SizeSmoothingOptions {
  int sweeps = kSizeSmoothingSweeps;
  SwapCriterion criterion = SwapCriterion::MaxMin;
  /// Degrees, in (0, 60): see the file comment.
  double keepAngle = kSizeSmoothingKeepAngle;
  ProgressObserver* observer = nullptr;
};

struct SizeSmoothingReport {
  std::size_t moved = 0, refused = 0;  ///< over all sweeps
  int sweeps = 0;
};

/// Smooths `mesh` toward `field` as above; the mesh is valid after every move and every swap. Throws
/// OperationCancelled when the observer asks (the mesh so far is valid).
SizeSmoothingReport smoothToSize(Mesh& mesh, const SizeField& field, const SizeSmoothingOptions& options);

}  // namespace harley
