#pragma once
/// \file LayerPlanning.h
/// Planning a boundary layer over a domain (issue 19): the columns of every wall curve, their normals
/// (bisectors, fans at convex corners, smoothed along the curve) and how many layers each grows. A front
/// stops at the first of: the layers or thickness asked for; its next layer as high as the outer size (the
/// size field there, or without one the wall's local spacing); its next layer point beyond 0.45 of the
/// distance along its normal to another curve (two facing fronts then leave a tenth of their gap to the
/// outer mesh); a cell that would fold (exact orientation: every triangle strictly counter-clockwise, every
/// quadrilateral strictly convex); an edge that would cross or touch another front's or a curve (exact
/// segment intersection) or a cell that would hold a point already in the domain (an interior point of the
/// input, exact orientation); one layer more than a neighbouring column (so the front steps gently). The
/// last four are settled together, cutting columns until none holds.

#include <cstddef>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "layers/LayerPlan.h"
#include "layers/LayerSpec.h"
#include "size/SizeField.h"
#include "util/Progress.h"

namespace harley {

/// The plan of `spec`'s layers over `domain` (spec valid: pipeline/BoundaryLayers.cpp checks it). `size`
/// is the outer size field, or null. `observer` is told of each round of cuts (stage kLayerPlanStage, of an
/// unknown total) and polled for Cancel there (OperationCancelled; the domain is only read).
LayerPlan planLayers(const Domain& domain, const LayerSpec& spec, const SizeField* size,
                     ProgressObserver* observer = nullptr);

/// The distance from p along the unit direction d to the nearest curve segment of `domain` that does not
/// end at `wall` (+infinity when the ray meets none).
double rayDistanceToCurves(const Domain& domain, VertexId wall, const Point2& p, const Point2& d);

}  // namespace harley
