#include "DomainCase.h"

#include <unistd.h>

#include <iomanip>
#include <ostream>
#include <sstream>

#include "CaseRunner.h"
#include "LayerOptions.h"
#include "Output.h"
#include "PartitionCase.h"
#include "Questions.h"
#include "SizeOptions.h"
#include "pipeline/Refine.h"
#include "pipeline/Smooth.h"
#include "pipeline/Triangulate.h"
#include "quality/CellQuality.h"
#include "refine/Refinement.h"

namespace harley::cli {

int runDomainCase(const CommandLine& cl, const PointInput& given, std::istream& in, std::ostream& out,
                  const std::vector<Marker>& markers) {
  const PointInput input = withCurveSpacing(cl, given, out);
  const SwapCriterion criterion = cl.minmax ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
  pipeline::TriangulateRequest request;
  request.criterion = criterion;
  request.order = cl.order;
  request.markers = resolveMarkers(cl, cl.inputPoints, input.curves.size(), markers);
  pipeline::TriangulateOutcome triangulated = pipeline::triangulateInput(input, request);
  const std::vector<CurveSummary>& curves = triangulated.curves;
  for (std::size_t k = 0; k < curves.size(); ++k)
    out << "Reading curve " << k + 1 << " Number of points " << curves[k].points.size() << "\n";
  if (!input.interior.empty()) out << "read interior pts, number of pts " << input.interior.size() << "\n";
  Domain& domain = triangulated.domain;
  if (domain.interiorOutside > 0)
    out << "Interior points outside the domain, skipped: " << domain.interiorOutside << "\n";
  if (domain.interiorOnCurve > 0)
    out << "Interior points on a boundary curve, skipped: " << domain.interiorOnCurve << "\n";
  if (domain.interiorDuplicates > 0)
    out << "Duplicate interior points merged: " << domain.interiorDuplicates << "\n";

  const MeshQuality before = meshQuality(domain.mesh);
  out << "Number of cells so far: " << before.cells << "\n";
  out << "Maximum cell aspect ratio: " << real(before.maxAspectRatio) << "\n";

  // Refinement: the flags answer the question; otherwise it is asked. "/" means none.
  RefinementOptions refine;
  refine.criterion = criterion;
  refine.straightBoundary = cl.straightBoundary;
  if (cl.cornerAngle) refine.cornerAngle = *cl.cornerAngle;
  refine.curveBoundary = curveBoundaryChoices(cl, curves.size(), "input");
  bool refining = false;
  // A size field is a target of its own, met together with --min-angle or --max-ar when given.
  const std::shared_ptr<const GradedSizeField> sizeField = sizeFieldFor(cl, domain, out);
  // Boundary layers go in before refinement, which then meshes the region outside them.
  std::shared_ptr<const LayerCells> layerCells;
  if (cl.layersGiven) {
    const pipeline::BoundaryLayerOutcome layers =
        pipeline::growBoundaryLayers(domain, layerRequestOf(cl, criterion), sizeField.get());
    printLayers(layers, out);
    layerCells = layers.cells;
  }
  if (cl.minAngle || cl.maxAspectRatio || cl.maxCells || sizeField) {
    if (cl.minAngle) {
      refine.measure = ShapeMeasure::MinAngle;
      refine.target = *cl.minAngle;
    } else {
      refine.target = cl.maxAspectRatio.value_or(0.0);
    }
    refine.maxCells = cl.maxCells.value_or(0);
    refining = refine.target > 0 || refine.maxCells > 0 || sizeField;
  } else {
    Questions questions(in, out, !isatty(STDIN_FILENO));
    const std::vector<double> answer = questions.ask("Enter max AR and max cells:");
    if (!answer.empty()) {
      refine.target = answer[0];
      refine.maxCells = answer.size() > 1 && answer[1] > 0 ? static_cast<std::size_t>(answer[1]) : 0;
      if (refine.target != 0 && refine.target < 1) {
        out << "An aspect ratio below 1 is impossible; no refinement.\n";
      } else {
        refining = refine.target > 0 || refine.maxCells > 0;
      }
    }
  }
  const char* measureName = sizeField                                  ? "Max Size Ratio"
                            : refine.measure == ShapeMeasure::MinAngle ? "Min Angle"
                                                                       : "Max Aspect Ratio";
  out << "-----------------------# of Points, # of cells, " << measureName << "-\n";
  if (refining) {
    refine.onPass = [&out](const RefinementPass& p) { printPass(out, p); };
    pipeline::RefineRequest request;
    request.options = refine;
    request.sizeField = sizeField;
    request.sizeSmoothingSweeps = cl.size.smoothingSweeps.value_or(kSizeSmoothingSweeps);
    request.layerCells = layerCells;
    const RefinementReport report = pipeline::refine(domain, nullptr, request).report;
    if (!report.targetReached) out << "Refinement stopped: " << report.stopReason << "\n";
    if (sizeField) printSizeShare(domain.mesh, *sizeField, out);
  } else {
    RefinementPass p;
    p.points = before.points - kBoxCornerCount;  // the box round the curves is not the domain's
    p.cells = before.cells;
    p.worst = before.maxAspectRatio;
    p.final = true;
    printPass(out, p);
  }

  pipeline::SmoothRequest smooth;
  smooth.options = askSmoothing(cl, in, out);
  pipeline::smooth(domain.mesh, nullptr, nullptr, smooth);
  return writeAndPartition(cl, domain, in, out);
}

SmoothingOptions askSmoothing(const CommandLine& cl, std::istream& in, std::ostream& out) {
  // Flags or questions; the defaults (0 iterations) leave the mesh alone.
  SmoothingOptions smooth;
  if (cl.smoothing || cl.smoothingIterations) {
    smooth.coefficient = cl.smoothing.value_or(0.5);
    smooth.iterations = cl.smoothingIterations.value_or(cl.smoothing ? 1 : 0);
  } else {
    Questions questions(in, out, !isatty(STDIN_FILENO));
    const std::vector<double> c = questions.ask("Enter smoothing coefficient [0,1]:");
    const std::vector<double> n = questions.ask("Enter # of smoothing iterations:");
    if (!c.empty() && c[0] >= 0 && c[0] <= 1) smooth.coefficient = c[0];
    if (!n.empty() && n[0] >= 0) smooth.iterations = static_cast<int>(n[0]);
  }
  return smooth;
}

}  // namespace harley::cli
