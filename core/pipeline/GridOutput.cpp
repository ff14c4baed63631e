#include "pipeline/GridOutput.h"

#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"

namespace harley::pipeline {

GridOutcome gridOf(const Domain& domain) {
  GridOutcome outcome;
  if (domain.curves.empty())
    outcome.grid = gridFromMesh(domain.mesh);
  else
    outcome.grid = gridFromDomain(domain.mesh, curveVertices(domain.curves), &outcome.meshVertexOfGridPoint);
  outcome.unreachableCells = unreachableCellCount(domain.mesh);
  outcome.markers = markersForCurves(domain.markers, outcome.grid.curveCount());
  return outcome;
}

}  // namespace harley::pipeline
