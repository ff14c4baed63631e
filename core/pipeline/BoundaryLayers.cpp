#include "pipeline/BoundaryLayers.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "layers/FirstHeight.h"
#include "layers/LayerPlanning.h"
#include "util/Errors.h"

namespace harley::pipeline {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The option the first height came from, with its value, for messages.
std::string heightOption(const BoundaryLayerRequest& r) {
  return r.firstHeight ? "--first-height " + number(*r.firstHeight) : "--yplus " + number(r.yplus->yplus);
}

}  // namespace

void checkLayerWalls(const BoundaryLayerRequest& r, std::size_t curveCount) {
  if (r.walls.empty()) throw ImpossibleRequest("--layers: name at least one wall curve");
  for (std::size_t k = 0; k < r.walls.size(); ++k) {
    const std::size_t c = r.walls[k];
    if (c < 1 || c > curveCount)
      throw ImpossibleRequest("--layers " + std::to_string(c) + ": there is no curve " + std::to_string(c) +
                              " (the input has " + std::to_string(curveCount) + " curves)");
    if (std::find(r.walls.begin(), r.walls.begin() + k, c) != r.walls.begin() + k)
      throw ImpossibleRequest("--layers: curve " + std::to_string(c) + " is named twice");
  }
}

void checkLayerOptions(const BoundaryLayerRequest& r) {
  if (!(r.growth >= 1.0) || !std::isfinite(r.growth))
    throw ImpossibleRequest("--growth " + number(r.growth) + ": the growth ratio must be at least 1");
  if (r.thicknessGiven && !(r.thickness > 0.0 && std::isfinite(r.thickness)))
    throw ImpossibleRequest("--layer-thickness " + number(r.thickness) + ": the thickness must be positive");
  if (r.maxLayersGiven && r.maxLayers < 1)
    throw ImpossibleRequest("--max-layers " + std::to_string(r.maxLayers) + ": grow at least one layer");
  if (r.fanPerPi < 0 || r.fanPerPi > 1000)
    throw ImpossibleRequest("--fan " + std::to_string(r.fanPerPi) + ": between 0 and 1000 fan cells per pi");
}

void checkLayerValues(const BoundaryLayerRequest& r, std::size_t curveCount) {
  checkLayerWalls(r, curveCount);
  checkLayerOptions(r);
}

namespace {

// Layers that cannot fit: a wall on which no point grows even the first layer, or, when a thickness is
// asked for, a point whose front the gap to another curve holds below it.
void checkFit(const BoundaryLayerRequest& r, const Domain& domain, const LayerPlan& plan) {
  for (const WallLayerPlan& wall : plan.walls) {
    const std::string curve = std::to_string(wall.curve + 1);
    std::size_t most = 0;
    for (const LayerColumn& c : wall.columns) most = std::max(most, c.layers);
    if (most == 0)
      throw ImpossibleRequest(heightOption(r) + ": the first layer (" + number(plan.firstHeight) +
                              " high) does not fit anywhere on curve " + curve);
    if (!r.thicknessGiven) continue;
    for (const LayerColumn& c : wall.columns)
      if (c.stop == LayerStop::Gap) {
        const Point2& p = domain.mesh.point(c.wall);
        throw ImpossibleRequest("--layer-thickness " + number(r.thickness) +
                                ": the layer cannot fit on curve " + curve + ": at its point (" +
                                number(p.x) + ", " + number(p.y) +
                                ") the gap to the next curve holds it to " + std::to_string(c.layers) +
                                " layers (" + number(plan.offset[c.layers]) + " thick)");
      }
  }
}

WallLayerSummary summaryOf(const WallLayerPlan& wall) {
  WallLayerSummary s;
  s.curve = wall.curve + 1;
  s.columns = wall.columns.size();
  s.fewestLayers = wall.columns.empty() ? 0 : wall.columns.front().layers;
  for (const LayerColumn& c : wall.columns) {
    s.fewestLayers = std::min(s.fewestLayers, c.layers);
    s.mostLayers = std::max(s.mostLayers, c.layers);
    s.points += c.layers;
    ++s.stopped[static_cast<std::size_t>(c.stop)];
  }
  return s;
}

}  // namespace

double firstLayerHeight(const BoundaryLayerRequest& r) {
  if (r.firstHeight && r.yplus) throw ImpossibleRequest("--first-height and --yplus: give one of the two");
  if (r.firstHeight) {
    if (!(*r.firstHeight > 0.0) || !std::isfinite(*r.firstHeight))
      throw ImpossibleRequest("--first-height " + number(*r.firstHeight) + ": the height must be positive");
    return *r.firstHeight;
  }
  if (!r.yplus)
    throw ImpossibleRequest(
        "--layers needs --first-height H, or --yplus Y with --reynolds RE and --ref-length L");
  const YPlusRequest& y = *r.yplus;
  if (!(y.yplus > 0.0) || !std::isfinite(y.yplus))
    throw ImpossibleRequest("--yplus " + number(y.yplus) + ": y+ must be positive");
  if (!(y.reynolds >= 10.0) || !std::isfinite(y.reynolds))
    throw ImpossibleRequest("--reynolds " + number(y.reynolds) +
                            ": the flat-plate estimate needs a Reynolds number of at least 10");
  if (!(y.length > 0.0) || !std::isfinite(y.length))
    throw ImpossibleRequest("--ref-length " + number(y.length) + ": the reference length must be positive");
  return firstHeightForYPlus(y.yplus, y.reynolds, y.length);
}

BoundaryLayerOutcome growBoundaryLayers(Domain& domain, const BoundaryLayerRequest& request,
                                        const SizeField* size, ProgressObserver* observer) {
  BoundaryLayerOutcome outcome;
  outcome.firstHeight = firstLayerHeight(request);
  checkLayerValues(request, domain.curves.size());
  LayerSpec spec;
  for (const std::size_t k : request.walls) spec.walls.push_back(k - 1);
  spec.firstHeight = outcome.firstHeight;
  spec.growth = request.growth;
  spec.maxLayers = request.maxLayers;
  spec.thickness = request.thicknessGiven ? request.thickness : 0.0;
  spec.fanPerPi = request.fanPerPi;
  outcome.plan = planLayers(domain, spec, size, observer);
  checkFit(request, domain, outcome.plan);
  Domain layered = domain;  // the input stays whole until the layer is complete (a Cancel midway)
  LayerMeshResult mesh = insertLayers(layered, outcome.plan, request.outerCriterion, observer);
  outcome.cells = std::make_shared<const LayerCells>(std::move(mesh.cells));
  outcome.vertexOf = std::move(mesh.vertexOf);
  for (const WallLayerPlan& wall : outcome.plan.walls) outcome.walls.push_back(summaryOf(wall));
  outcome.statistics = layerStatistics(layered.mesh, outcome.vertexOf, *outcome.cells);
  domain = std::move(layered);
  return outcome;
}

}  // namespace harley::pipeline
