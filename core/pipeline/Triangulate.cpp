#include "pipeline/Triangulate.h"

#include <utility>

namespace harley::pipeline {

namespace {

TriangulationOptions cloudOptions(const TriangulateRequest& request) {
  TriangulationOptions o;
  o.criterion = request.criterion;
  o.order = request.order;
  o.observer = request.observer;
  return o;
}

TriangulateOutcome cloudOutcome(PointCloudTriangulation cloud) {
  TriangulateOutcome outcome;
  outcome.cloudDuplicates = cloud.duplicateCount;
  outcome.domain.mesh = std::move(cloud.mesh);
  return outcome;
}

}  // namespace

TriangulateOutcome triangulateInput(PointInput&& input, const TriangulateRequest& request) {
  if (!input.curves.empty()) return triangulateInput(std::as_const(input), request);
  std::vector<Point2> points = std::move(input.interior);
  input = {};
  return cloudOutcome(triangulatePointCloud(std::move(points), cloudOptions(request)));
}

TriangulateOutcome triangulateInput(const PointInput& input, const TriangulateRequest& request) {
  if (input.curves.empty()) return cloudOutcome(triangulatePointCloud(input.interior, cloudOptions(request)));
  TriangulateOutcome outcome;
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
