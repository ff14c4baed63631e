#include "pipeline/GridOutput.h"

#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"
#include "util/Parallel.h"

namespace harley::pipeline {

namespace {
// Below this many triangle slots the count is not worth a thread of its own.
constexpr std::size_t kConcurrentCountSlots = std::size_t{1} << 17;

// The numbering, then `then(numbering)` on the same thread; beside them, with threads to spare, the flood
// fill of the unreachable-cell count (one thread, latency-bound; none for a mesh without cells outside the
// domain). All read the mesh only; the numbering's own steps use every thread but not all of the time.
template <class Then>
GridNumberingOutcome numberBesideCount(const Domain& domain, const Then& then) {
  GridNumberingOutcome outcome;
  const auto number = [&] {
    outcome.numbering = domain.curves.empty() ? numberPointCloudGrid(domain.mesh)
                                              : numberDomainGrid(domain.mesh, curveVertices(domain.curves));
    then(outcome.numbering);
  };
  if (threadCount() < 2 || domain.mesh.triangleSlotCount() < kConcurrentCountSlots) {
    number();
    outcome.unreachableCells = unreachableCellCount(domain.mesh);
  } else {
    runParts(2, [&](std::size_t part) {
      if (part == 0)
        number();
      else
        outcome.unreachableCells = unreachableCellCount(domain.mesh, 1);
    });
  }
  outcome.markers = markersForCurves(domain.markers, outcome.numbering.curveCount());
  return outcome;
}

}  // namespace

GridNumberingOutcome gridNumberingOf(const Domain& domain) {
  return numberBesideCount(domain, [](const GridNumbering&) {});
}

GridOutcome gridOf(const Domain& domain) {
  GridOutcome outcome;
  GridNumberingOutcome numbered = numberBesideCount(
      domain, [&](const GridNumbering& n) { outcome.grid = gridFromNumbering(domain.mesh, n); });
  // A point cloud's grid points need no mesh vertices beside them: its writers find them by coordinates.
  if (!domain.curves.empty()) outcome.meshVertexOfGridPoint = std::move(numbered.numbering.vertexOfPoint);
  outcome.unreachableCells = numbered.unreachableCells;
  outcome.markers = std::move(numbered.markers);
  return outcome;
}

}  // namespace harley::pipeline
