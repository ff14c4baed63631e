#include "pipeline/GridOutput.h"

#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"
#include "util/Parallel.h"

namespace harley::pipeline {

namespace {
// Below this many triangle slots the count is not worth a thread of its own.
constexpr std::size_t kConcurrentCountSlots = std::size_t{1} << 17;
}  // namespace

GridOutcome gridOf(const Domain& domain) {
  GridOutcome outcome;
  const auto convert = [&] {
    if (domain.curves.empty())
      outcome.grid = gridFromMesh(domain.mesh);
    else
      outcome.grid =
          gridFromDomain(domain.mesh, curveVertices(domain.curves), &outcome.meshVertexOfGridPoint);
  };
  // Both read the mesh only. With threads to spare, the flood fill (one thread, latency-bound) runs beside
  // the conversion, whose own steps use every thread but not all of the time.
  if (threadCount() < 2 || domain.mesh.triangleSlotCount() < kConcurrentCountSlots) {
    convert();
    outcome.unreachableCells = unreachableCellCount(domain.mesh);
  } else {
    runParts(2, [&](std::size_t part) {
      if (part == 0)
        convert();
      else
        outcome.unreachableCells = unreachableCellCount(domain.mesh, 1);
    });
  }
  outcome.markers = markersForCurves(domain.markers, outcome.grid.curveCount());
  return outcome;
}

}  // namespace harley::pipeline
