#include "CaseRunner.h"

#include <functional>
#include <ostream>

#include "AdaptCase.h"
#include "DomainCase.h"
#include "Output.h"
#include "PartitionCase.h"
#include "SizeOptions.h"
#include "io/PointFile.h"
#include "pipeline/Triangulate.h"
#include "util/Errors.h"

namespace harley::cli {

namespace {

// The flags of Case 4 belong together: -a needs -ig and -is, and they (with -os and -r) need -a.
std::string adaptationMisuse(const CommandLine& cl) {
  if (cl.adapt) {
    if (cl.inputGrid.empty()) return "-a needs an input grid (-ig FILE)";
    if (cl.inputSolution.empty()) return "-a needs an input solution (-is FILE)";
    if (!cl.inputPoints.empty()) return "-a adapts the grid of -ig; -i is for Cases 1 to 3";
    return "";
  }
  if (!cl.inputGrid.empty() && !cl.partition)
    return "-ig is the grid of a solution-adaptive run (give -a and -is too) or of a partitioning run (-p)";
  if (!cl.inputSolution.empty()) return "-is is the solution of a solution-adaptive run: give -a and -ig too";
  if (cl.outputSolutionGiven) return "-os is written by a solution-adaptive run: give -a, -ig and -is";
  if (cl.refineMeasure) return "-r chooses the measure of a solution-adaptive run: give -a, -ig and -is";
  if (cl.power || cl.maxError) return "--power and --max-error belong to a solution-adaptive run (-a)";
  return "";
}

int triangulateCloud(const CommandLine& cl, const PointInput& input, std::istream& in, std::ostream& out) {
  out << "Reading curve 1 Number of points " << input.interior.size() << "\n";
  pipeline::TriangulateRequest request;
  request.criterion = cl.minmax ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
  request.order = cl.order;
  const pipeline::TriangulateOutcome result = pipeline::triangulateInput(input, request);
  if (result.cloudDuplicates > 0)
    out << "Merged " << result.cloudDuplicates << " duplicate points (exact copies of earlier points)\n";
  return writeAndPartition(cl, result.domain, in, out);
}

// Runs a case, turning the errors a user can act on into "harley: ..." and their exit codes; a geometry
// error is about the input file, which it names.
int reportingErrors(const std::string& input, std::ostream& err, const std::function<int()>& work) {
  try {
    return work();
  } catch (const InputError& e) {
    err << "harley: " << e.what() << "\n";
  } catch (const GeometryError& e) {
    err << "harley: " << input << ": " << e.what() << "\n";
  } catch (const OutputError& e) {
    err << "harley: " << e.what() << "\n";
  } catch (const ImpossibleRequest& e) {  // a request no input can meet: the reason, exit 1
    err << "harley: " << e.what() << "\n";
  }
  return kExitInputError;
}

}  // namespace

int runCommandLine(const CommandLine& cl, std::istream& in, std::ostream& out, std::ostream& err) {
#ifndef HARLEY_WITH_VTK
  if (wantsVtu(cl.outputGrid) || wantsPvtu(cl.outputGrid)) {
    err << "harley: .vtu output is not available in this build (built without VTK)\n";
    return kExitUsage;
  }
#endif
  if (const std::string misuse = partitionMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (const std::string misuse = adaptationMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (const std::string misuse = sizeMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (cl.adapt) return reportingErrors(cl.inputGrid, err, [&] { return runAdaptCase(cl, in, out); });
  if (!cl.inputGrid.empty())  // -ig -p: partition the grid read (Case 5 on a grid)
    return reportingErrors(cl.inputGrid, err, [&] { return runGridPartitionCase(cl, in, out); });
  if (cl.inputPoints.empty()) {
    err << "harley: no input point file given (use -i FILE; harley --help lists the options)\n";
    return kExitUsage;
  }
  out << (cl.minmax ? "You have chosen a Min-Max triangulation\n"
                    : "You have chosen a Max-Min triangulation\n");
  return reportingErrors(cl.inputPoints, err, [&] {
    const CommandLine sized = withSizeFieldFile(cl);  // a bad size-field file: its line, exit 1
    validateSizeSpec(sized.size);  // a bad size or ratio is refused before the input is read
    const PointInput input = readPointFile(cl.inputPoints);
    if (!sized.size.empty() && input.curves.empty())
      throw ImpossibleRequest("the size field options (--size-max, --attractor, ...) refine a domain, and " +
                              cl.inputPoints + " has no curves");
    if (!input.curves.empty()) return runDomainCase(sized, input, in, out);
    return triangulateCloud(cl, input, in, out);
  });
}

}  // namespace harley::cli
