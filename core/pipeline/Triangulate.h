#pragma once
/// \file Triangulate.h
/// The first operation of every meshing run, as `harley -i` and the studio's Triangulate both do it: a point
/// cloud is triangulated whole (Case 1); curves are checked first, so a bad one is named before anything is
/// built, then the domain they bound is triangulated with its interior points (Cases 2 and 3).

#include <cstddef>
#include <vector>

#include "domain/CurveValidation.h"
#include "domain/DomainTriangulation.h"
#include "io/PointFile.h"
#include "triangulate/SwapCriterion.h"
#include "triangulate/Triangulation.h"
#include "util/Progress.h"

namespace harley::pipeline {

struct TriangulateRequest {
  SwapCriterion criterion = SwapCriterion::MaxMin;
  InsertionOrder order = InsertionOrder::Spatial;
  /// The curves' markers in input order (io/Markers.h); missing ones are the defaults, extra ones dropped.
  std::vector<Marker> markers;
  ProgressObserver* observer = nullptr;
};

struct TriangulateOutcome {
  /// The mesh, and for curves the domain's curves and its interior-point counts. A point cloud's domain has
  /// no curves: its boundary is the convex hull.
  Domain domain;
  /// The checked curves in input order (the outer one last); empty for a point cloud.
  std::vector<CurveSummary> curves;
  /// A point cloud's exact copies of earlier points, merged (a domain counts its own in
  /// domain.interiorDuplicates).
  std::size_t cloudDuplicates = 0;

  bool pointCloud() const { return curves.empty(); }
};

/// Triangulates `input`. Throws CurveError (an InputError naming file, line, curve and point) for a bad
/// curve, GeometryError for input that spans no area, OperationCancelled on request.
TriangulateOutcome triangulateInput(const PointInput& input, const TriangulateRequest& request);
/// The same, taking the input: a point cloud's points (and their lines) are freed as soon as the
/// triangulation holds its own copies (triangulatePointCloud's owning form), so that the mesh's arrays reuse
/// their memory. `harley`'s Case 1, where the points are read for this run alone.
TriangulateOutcome triangulateInput(PointInput&& input, const TriangulateRequest& request);

}  // namespace harley::pipeline
