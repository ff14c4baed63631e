#include "AdaptCase.h"

#include <unistd.h>

#include <iomanip>
#include <ostream>

#include "CaseRunner.h"
#include "DomainCase.h"
#include "Output.h"
#include "PartitionCase.h"
#include "Questions.h"
#include "common/SolutionByExtension.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "pipeline/AdaptCycle.h"
#include "pipeline/GridOutput.h"
#include "pipeline/MeshFormats.h"
#include "pipeline/Smooth.h"
#include "solution/Adaptation.h"
#include "solution/SolutionCheck.h"
#include "util/Errors.h"

namespace harley::cli {

namespace {

void printMeasureForm(std::ostream& out, const SolutionMeasureChoice& choice) {
  if (choice.sobolev()) {
    out << "Sobolev refinement measure was chosen\n"
        << "The form of the refinement measure in each cell is:\n"
        << "error measure = (f_x^2 + f_y^2) * (cell area)\n"
        << "f_x, f_y = gradient of the linear interpolant in the cell\n";
  } else {
    out << "Divided difference refinement measure was chosen\n"
        << "The form of the refinement measure in each cell is:\n"
        << "error measure = max(function divided difference)*(length)^power\n"
        << "length = sqrt(cell area)\n";
  }
}

}  // namespace

int runAdaptCase(const CommandLine& cl, std::istream& in, std::ostream& out) {
  SolutionMeasureChoice choice;
  choice.ival = cl.refineMeasure.value_or(6);
  choice.gamma = cl.gamma;
  out << "Refinement type = " << std::setw(4) << choice.ival << "-> " << solutionMeasureTitle(choice.ival)
      << "\n";
  out << (cl.minmax ? "You have chosen a Min-Max triangulation\n"
                    : "You have chosen a Max-Min triangulation\n");

  std::vector<Marker> markers;
  const Grid grid = readGridSaying(cl, cl.inputGrid, out, markers);
  PointForm inputForm = PointForm::Conservative;
  const Solution input = readSolutionByExtension(cl.inputSolution, grid, cl.gamma, &inputForm);
  checkSolution(input, grid.points.size(), choice.gamma, cl.inputSolution);
  out << "Solution read complete\n";
  out << "Freestream Mach Number = " << std::fixed << std::setprecision(7) << input.fsmach << "\n"
      << std::defaultfloat << std::setprecision(6);

  AdaptiveDomain adaptive = adaptiveDomainFromGrid(grid, input);
  Domain& domain = adaptive.domain;
  domain.markers = markers;
  const InputSolution field(domain.mesh, adaptive.values);

  printMeasureForm(out, choice);
  Questions questions(in, out, !isatty(STDIN_FILENO));
  if (!choice.sobolev()) {
    if (cl.power) {
      choice.power = *cl.power;
    } else {
      const std::vector<double> p = questions.ask("Enter power[0,1]:");
      if (!p.empty() && p[0] >= 0 && p[0] <= 1) choice.power = p[0];
      if (!p.empty() && !(p[0] >= 0 && p[0] <= 1)) out << "The power must be in [0,1]; taking 0.\n";
    }
  }
  const std::size_t cellsBefore = domain.mesh.cellCount();
  const double initial = maximumSolutionMeasure(domain.mesh, adaptive.values, choice);
  out << "Number of cells so far: " << cellsBefore << "\n";
  out << "Maximum error " << real(initial) << "\n";

  pipeline::AdaptRequest request;
  AdaptationOptions& options = request.options;
  options.measure = choice;
  options.criterion = cl.minmax ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
  options.straightBoundary = cl.straightBoundary;
  if (cl.cornerAngle) options.cornerAngle = *cl.cornerAngle;
  options.curveBoundary = curveBoundaryChoices(cl, grid.curveCount(), "grid");
  if (cl.maxError || cl.maxCells) {
    options.maxError = cl.maxError.value_or(0.0);
    options.maxCells = cl.maxCells.value_or(0);
  } else {
    const std::vector<double> answer = questions.ask("Enter max error and/or max cells:");
    if (!answer.empty()) {
      options.maxError = answer[0] > 0 ? answer[0] : 0.0;
      options.maxCells = answer.size() > 1 && answer[1] > 0 ? static_cast<std::size_t>(answer[1]) : 0;
    }
  }
  out << "----------------------# of Points, # of cells, Max Refinement Value--\n";
  options.onPass = [&out](const RefinementPass& p) { printPass(out, p); };
  options.roundingLevel = pipeline::roundingLevelFor(input.encoding);
  const pipeline::AdaptCycleOutcome cycle = pipeline::adaptCycle(domain, adaptive.values, field, request);
  const RefinementReport& report = cycle.report;
  RefinementPass unrefined;  // the final pass line of a cycle that refined nothing
  unrefined.points = grid.points.size();
  unrefined.cells = cellsBefore;
  unrefined.worst = cycle.worst();
  unrefined.final = true;
  if (cycle.start == pipeline::AdaptStart::Refined) {
    if (report.stop == RefinementStop::AtRoundingLevel) {
      out << "Nothing needs refining: the largest measure, " << real(report.worst)
          << ", is at rounding level for this field\n";
      printPass(out, unrefined);
    }
    if (report.stop == RefinementStop::Unreachable || report.stop == RefinementStop::ImplicitCellLimit)
      out << "Refinement stopped: " << report.stopReason << "\n";
  } else {
    if (cycle.start == pipeline::AdaptStart::WithinMaxError)
      out << "Nothing needs refining: the largest measure, " << real(initial)
          << ", is at most the maximum error " << real(options.maxError) << "\n";
    else if (cycle.start == pipeline::AdaptStart::AtCellLimit)
      out << "The grid has " << cellsBefore << " cells already: no refinement\n";
    printPass(out, unrefined);
  }

  pipeline::SmoothRequest smooth;
  smooth.options = askSmoothing(cl, in, out);
  pipeline::smooth(domain.mesh, &adaptive.values, &field, smooth);

  const pipeline::GridOutcome result = pipeline::gridOf(domain);
  const Solution adapted = solutionForGrid(input, adaptive.values, result.meshVertexOfGridPoint);
  printGridSummary(out, result);
  // The refinement measure per cell, for a .vtu and the partition's files (both carry it).
  std::vector<double> measure;
  if (anyVtuOutput(cl) || cl.partition) measure = solutionCellMeasures(domain.mesh, adaptive.values, choice);
  pipeline::SolutionData carried;
  carried.values = adaptive.values;
  carried.gamma = choice.gamma;
  carried.cellMeasure = measure;
  carried.measureName = solutionMeasureTitle(choice.ival);
  pipeline::MeshOutput output;
  output.mesh = &domain.mesh;
  output.grid = &result.grid;
  output.solution = &carried;
  output.markers = result.markers;
  output.meshVertexOfGridPoint = result.meshVertexOfGridPoint;
  writeGridOutput(cl, output, out);
  std::vector<std::string> solutionPaths{cl.outputSolution};
  solutionPaths.insert(solutionPaths.end(), cl.moreSolutionOutputs.begin(), cl.moreSolutionOutputs.end());
  for (const std::string& path : solutionPaths)
    writeSolutionByExtension(path, result.grid, adapted, cl.solutionEncoding.value_or(input.encoding),
                             inputForm, choice.gamma);
  out << "Solution write complete\n";
  if (cl.partition) {  // Case 5 on the adapted grid; a .vtu or .pvtu carries the solution too
    PartitionSubject subject;
    subject.grid = &result.grid;
    subject.values = adapted.values;
    subject.gamma = choice.gamma;
    subject.cellMeasure = inGridCellOrder(domain.mesh, measure);
    subject.measureName = solutionMeasureTitle(choice.ival);
    return runPartitionCase(cl, subject, in, out);
  }
  return kExitOk;
}

}  // namespace harley::cli
