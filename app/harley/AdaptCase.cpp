#include "AdaptCase.h"

#include <unistd.h>

#include <iomanip>
#include <ostream>

#include "CaseRunner.h"
#include "DomainCase.h"
#include "Output.h"
#include "PartitionCase.h"
#include "Questions.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "mesh/Connectivity.h"
#include "mesh/GridConversion.h"
#include "solution/Adaptation.h"
#ifdef HARLEY_WITH_VTK
#include "vtk/VtuWriter.h"
#endif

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

void writeAdaptedGrid(const std::string& path, const Mesh& mesh, const Grid& grid,
                      const std::vector<Conserved>& values, const SolutionMeasureChoice& choice) {
  if (!wantsVtu(path)) {
    writeGridFile(path, grid);
    return;
  }
#ifdef HARLEY_WITH_VTK
  const std::vector<double> measure = solutionCellMeasures(mesh, values, choice);
  vtkio::VtuSolution solution;
  solution.values = values;
  solution.gamma = choice.gamma;
  solution.cellMeasure = measure;
  solution.measureName = solutionMeasureTitle(choice.ival);
  vtkio::writeVtu(path, mesh, solution);
#else
  (void)mesh, (void)values, (void)choice;
  throw OutputError("cannot write " + path + ": .vtu output needs a build with VTK");
#endif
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

  out << "Begin grid read\n";
  const Grid grid = readGridFile(cl.inputGrid);
  out << "Number of cells = " << grid.cellCount << "\n"
      << "Number of nodes = " << grid.points.size() << "\n"
      << "Number of edges = " << grid.edgeVertices.size() << "\n"
      << "Number of bc edges = " << grid.boundaryEdges.size() << "\n"
      << "Number of curves = " << grid.curveCount() << "\n"
      << "Grid read complete\n";
  const Solution input = readSolutionFile(cl.inputSolution);
  checkSolution(input, grid.points.size(), choice.gamma, cl.inputSolution);
  out << "Solution read complete\n";
  out << "Freestream Mach Number = " << std::fixed << std::setprecision(7) << input.fsmach << "\n"
      << std::defaultfloat << std::setprecision(6);

  AdaptiveDomain adaptive = adaptiveDomainFromGrid(grid, input);
  Domain& domain = adaptive.domain;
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

  AdaptationOptions options;
  options.measure = choice;
  options.criterion = cl.minmax ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
  options.straightBoundary = cl.straightBoundary;
  if (cl.cornerAngle) options.cornerAngle = *cl.cornerAngle;
  for (const auto& [curve, mode] : cl.curveBoundary) {
    if (curve > grid.curveCount())
      throw UsageError("--curve-boundary " + std::to_string(curve) + ": the grid has " +
                       std::to_string(grid.curveCount()) + (grid.curveCount() == 1 ? " curve" : " curves"));
    options.curveBoundary.resize(grid.curveCount(), CurveBoundary::Auto);
    options.curveBoundary[curve - 1] = mode;
  }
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
  const bool refining = options.maxError > 0 || options.maxCells > 0;
  const bool nothingToDo = options.maxError > 0 && initial <= options.maxError;
  if (refining && !nothingToDo && !(options.maxCells > 0 && options.maxCells <= cellsBefore)) {
    options.onPass = [&out](const RefinementPass& p) { printPass(out, p); };
    if (input.encoding.kind == SolutionEncoding::Kind::Binary && input.encoding.realBytes == 4)
      options.roundingLevel = 1e-6;  // REAL*4 data carry about 7 digits
    const RefinementReport report = adaptDomain(domain, adaptive.values, field, options);
    if (report.stop == RefinementStop::AtRoundingLevel) {
      out << "Nothing needs refining: the largest measure, " << real(report.worst)
          << ", is at rounding level for this field\n";
      RefinementPass p;
      p.points = grid.points.size();
      p.cells = cellsBefore;
      p.worst = report.worst;
      p.final = true;
      printPass(out, p);
    }
    if (report.stop == RefinementStop::Unreachable || report.stop == RefinementStop::ImplicitCellLimit)
      out << "Refinement stopped: " << report.stopReason << "\n";
  } else {
    if (nothingToDo)
      out << "Nothing needs refining: the largest measure, " << real(initial)
          << ", is at most the maximum error " << real(options.maxError) << "\n";
    else if (refining)
      out << "The grid has " << cellsBefore << " cells already: no refinement\n";
    RefinementPass p;
    p.points = grid.points.size();
    p.cells = cellsBefore;
    p.worst = initial;
    p.final = true;
    printPass(out, p);
  }

  const SmoothingOptions smooth = askSmoothing(cl, in, out);
  if (smooth.iterations > 0 && smooth.coefficient > 0)
    smoothAdapted(domain.mesh, adaptive.values, field, smooth);

  std::vector<std::vector<VertexId>> boundary;
  for (const DomainCurve& c : domain.curves) boundary.push_back(c.vertices);
  std::vector<VertexId> meshVertexOfGridPoint;
  const Grid result = gridFromDomain(domain.mesh, boundary, &meshVertexOfGridPoint);
  const Solution adapted = solutionForGrid(input, adaptive.values, meshVertexOfGridPoint);
  out << "Number of cells " << result.cellCount << "\n";
  out << "Number of edges " << result.edgeVertices.size() << "\n";
  out << "Number of unreachable cells was: " << unreachableCellCount(domain.mesh) << "\n";
  if (!partitionWritesOutput(cl)) {
    writeAdaptedGrid(cl.outputGrid, domain.mesh, result, adaptive.values, choice);
    out << "Grid write complete\n";
  }
  writeSolutionFile(cl.outputSolution, adapted, cl.solutionEncoding.value_or(input.encoding));
  out << "Solution write complete\n";
  if (cl.partition) {  // Case 5 on the adapted grid; a .vtu or .pvtu carries the solution too
    PartitionSubject subject;
    subject.grid = &result;
    subject.values = adapted.values;
    subject.gamma = choice.gamma;
    subject.cellMeasure =
        inGridCellOrder(domain.mesh, solutionCellMeasures(domain.mesh, adaptive.values, choice));
    subject.measureName = solutionMeasureTitle(choice.ival);
    return runPartitionCase(cl, subject, in, out);
  }
  return kExitOk;
}

}  // namespace harley::cli
