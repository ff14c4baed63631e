#include "solution/Adaptation.h"

#include <numeric>
#include <stdexcept>

#include "domain/DomainFromGrid.h"
#include "solution/SolutionField.h"
#include "triangulate/SpatialSort.h"
#include "util/Errors.h"

namespace harley {

AdaptiveDomain adaptiveDomainFromGrid(const Grid& grid, const Solution& solution) {
  if (solution.values.size() != grid.points.size())
    throw std::invalid_argument("the solution has " + std::to_string(solution.values.size()) +
                                " points, the grid " + std::to_string(grid.points.size()));
  AdaptiveDomain result{domainFromGrid(grid), solution.values};
  // The corners of the box round the curves belong to no cell and are never interpolated from; they take
  // the first vertex's state so that every vertex has a valid one.
  result.values.resize(result.domain.mesh.vertexCount(),
                       solution.values.empty() ? Conserved{} : solution.values[0]);
  return result;
}

RefinementReport adaptDomain(Domain& domain, std::vector<Conserved>& values, const InputSolution& input,
                             const AdaptationOptions& options) {
  options.measure.validate();
  if (values.size() != domain.mesh.vertexCount())
    throw std::invalid_argument("the solution has " + std::to_string(values.size()) + " values for " +
                                std::to_string(domain.mesh.vertexCount()) + " vertices");
  if (options.maxCells == 0 && !(options.maxError > 0.0))
    throw ImpossibleRequest("adaptation needs a maximum error or a maximum number of cells");
  if (solutionMeasureAtRoundingLevel(domain.mesh, values, options.measure, options.roundingLevel)) {
    RefinementReport report;
    report.stop = RefinementStop::AtRoundingLevel;
    report.worst = maximumSolutionMeasure(domain.mesh, values, options.measure);
    report.targetReached = !(options.maxError > 0.0) || report.worst <= options.maxError;
    report.stopReason = "nothing needs refining: every cell's " + solutionMeasureTitle(options.measure.ival) +
                        " is at rounding level (the largest is " + std::to_string(report.worst) + ")";
    return report;
  }
  SolutionField field(domain.mesh, values, input, options.measure.scalar(), options.measure.gamma);
  if (options.maxCells > domain.mesh.cellCount())  // a new vertex per two cells, as Refinement reserves
    field.reserve(domain.mesh.vertexCount() + (options.maxCells - domain.mesh.cellCount()) / 2 + 16);
  const SolutionRefinementMeasure measure(options.measure, options.maxError, field.scalars());
  RefinementOptions refine;
  refine.maxCells = options.maxCells;
  refine.criterion = options.criterion;
  refine.straightBoundary = options.straightBoundary;
  refine.curveBoundary = options.curveBoundary;
  refine.cornerAngle = options.cornerAngle;
  refine.observer = options.observer;
  refine.insertionObserver = &field;
  refine.onPass = options.onPass;
  refine.onTakeCell = options.onTakeCell;
  return refineDomain(domain, measure, refine);
}

SmoothingReport smoothAdapted(Mesh& mesh, std::vector<Conserved>& values, const InputSolution& input,
                              const SmoothingOptions& options) {
  const std::vector<Point2> before = mesh.points();
  const SmoothingReport report = smoothMesh(mesh, options);
  std::vector<std::uint32_t> moved;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.point(v).x != before[v].x || mesh.point(v).y != before[v].y) moved.push_back(v);
  // In Hilbert order, each walk in the input grid starting where the last one ended.
  hilbertSort(mesh.points(), moved);
  TriangleId hint = kNoId;
  for (const VertexId v : moved) {
    if (v < input.vertexCount() && input.cellOf(v) != kNoId) hint = input.cellOf(v);
    values[v] = input.at(mesh.point(v), hint);
  }
  return report;
}

Solution solutionForGrid(const Solution& header, const std::vector<Conserved>& values,
                         const std::vector<VertexId>& meshVertexOfGridPoint) {
  Solution s;
  s.fsmach = header.fsmach;
  s.alpha = header.alpha;
  s.re = header.re;
  s.time = header.time;
  s.encoding = header.encoding;
  s.values.reserve(meshVertexOfGridPoint.size());
  for (const VertexId v : meshVertexOfGridPoint) s.values.push_back(values.at(v));
  return s;
}

}  // namespace harley
