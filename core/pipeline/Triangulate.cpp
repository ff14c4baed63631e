#include "pipeline/Triangulate.h"

#include <utility>

namespace harley::pipeline {

TriangulateOutcome triangulateInput(const PointInput& input, const TriangulateRequest& request) {
  TriangulateOutcome outcome;
  if (input.curves.empty()) {
    TriangulationOptions o;
    o.criterion = request.criterion;
    o.order = request.order;
    o.observer = request.observer;
    PointCloudTriangulation cloud = triangulatePointCloud(input.interior, o);
    outcome.cloudDuplicates = cloud.duplicateCount;
    outcome.domain.mesh = std::move(cloud.mesh);
    return outcome;
  }
  outcome.curves = validateCurves(input);
  std::vector<std::vector<Point2>> polygons;
  std::vector<bool> counterClockwise;
  for (const CurveSummary& c : outcome.curves) {
    polygons.push_back(c.points);
    counterClockwise.push_back(c.counterClockwise);
  }
  DomainOptions o;
  o.criterion = request.criterion;
  o.order = request.order;
  o.observer = request.observer;
  outcome.domain = triangulateDomain(polygons, counterClockwise, input.interior, o);
  outcome.domain.markers = markersForCurves(request.markers, outcome.domain.curves.size());
  return outcome;
}

}  // namespace harley::pipeline
