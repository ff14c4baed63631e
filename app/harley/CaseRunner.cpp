#include "CaseRunner.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <ostream>
#include <utility>

#include "AdaptCase.h"
#include "DomainCase.h"
#include "GraphCase.h"
#include "LayerOptions.h"
#include "ModulePreload.h"
#include "Output.h"
#include "PartitionCase.h"
#include "SizeOptions.h"
#include "io/AirfoilFile.h"
#include "io/PointFile.h"
#include "io/TriangleFile.h"
#include "pipeline/AirfoilInput.h"
#include "pipeline/SolverMeshInput.h"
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
  if (!cl.inputGrid.empty() && !cl.partition && !cl.meshInput)
    return "-ig is the grid of a solution-adaptive run (give -a and -is too) or of a partitioning run (-p)";
  if (!cl.inputSolution.empty()) return "-is is the solution of a solution-adaptive run: give -a and -ig too";
  if (cl.outputSolutionGiven) return "-os is written by a solution-adaptive run: give -a, -ig and -is";
  if (cl.refineMeasure) return "-r chooses the measure of a solution-adaptive run: give -a, -ig and -is";
  if (cl.power || cl.maxError) return "--power and --max-error belong to a solution-adaptive run (-a)";
  return "";
}

int triangulateCloud(const CommandLine& cl, PointInput input, std::istream& in, std::ostream& out) {
  out << "Reading curve 1 Number of points " << input.interior.size() << "\n";
  pipeline::TriangulateRequest request;
  request.criterion = cl.minmax ? SwapCriterion::MinMax : SwapCriterion::MaxMin;
  request.order = cl.order;
  // The input is the triangulation's: its points are freed once the halves have their copies, and their
  // memory serves the meshes' arrays.
  pipeline::TriangulateOutcome result = pipeline::triangulateInput(std::move(input), request);
  result.domain.markers = resolveMarkers(cl, cl.inputPoints, 1);  // the hull is the grid's one curve
  if (result.cloudDuplicates > 0)
    out << "Merged " << result.cloudDuplicates << " duplicate points (exact copies of earlier points)\n";
  return writeAndPartition(cl, result.domain, in, out);
}

// A name ending in .dat, whatever the case, that does not begin as a HARLEY point file (a point file
// named .dat is still one).
bool isAirfoilFile(const std::string& path) {
  std::string end = path.size() > 4 ? path.substr(path.size() - 4) : "";
  for (char& c : end) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return end == ".dat" && !startsAsPointFile(path);
}

// -i given more than once is for airfoil elements only, and an airfoil needs a far field round it.
std::string airfoilMisuse(const CommandLine& cl) {
  const bool airfoils = std::any_of(cl.inputFiles.begin(), cl.inputFiles.end(), isAirfoilFile);
  if (!airfoils) {
    if (cl.inputFiles.size() > 1)
      return "-i is given once, except for airfoil elements (FILE.dat, one -i each)";
    if (cl.farField) return "--far-field goes round airfoil elements: give them with -i FILE.dat";
    return "";
  }
  for (const std::string& f : cl.inputFiles)
    if (!isAirfoilFile(f))
      return "-i " + f + ": with airfoil elements every -i is an airfoil file (FILE.dat)";
  if (!cl.farField)
    return "airfoil elements need a far field: --far-field circle:R:N or rect:XMIN,YMIN,XMAX,YMAX:N";
  return "";
}

// Cases 2 and 3 on airfoil elements in a far field: one curve per element, the far field last.
int runAirfoilCase(const CommandLine& cl, std::istream& in, std::ostream& out) {
  std::vector<AirfoilElement> elements;
  for (const std::string& path : cl.inputFiles) {
    elements.push_back(readAirfoilFile(path));
    const AirfoilElement& e = elements.back();
    out << "Airfoil element " << elements.size() << " " << path << ": " << airfoilLayoutName(e.layout) << ", "
        << e.curve.points.size() << " points" << (e.openTrailingEdge ? ", blunt trailing edge closed" : "")
        << "\n";
  }
  const pipeline::AirfoilDomainInput airfoils = pipeline::airfoilInput(elements, *cl.farField);
  return runDomainCase(cl, airfoils.input, in, out, airfoils.markers);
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

// -i of a mesh made elsewhere (.su2, .msh) is read as -ig reads a grid.
CommandLine meshInputAsGrid(CommandLine cl) {
  if (!cl.inputPoints.empty() && pipeline::isSolverMeshPath(cl.inputPoints)) {
    if (!cl.inputGrid.empty())
      throw UsageError("-i " + cl.inputPoints + " is a mesh, read as a grid: give it or -ig, not both");
    cl.inputGrid = cl.inputPoints;
    cl.inputPoints.clear();
    cl.meshInput = true;
  }
  return cl;
}

// -i FILE.su2|FILE.msh alone: the mesh read and written to every -o.
int convertMesh(const CommandLine& cl, std::ostream& out) {
  std::vector<Marker> markers;
  const Grid grid = readGridSaying(cl, cl.inputGrid, out, markers);
  writeReadGrid(cl, grid, markers, out);
  return kExitOk;
}

// A point file, or a Triangle .poly file (its curves, interior points and holes).
// A .poly file's regions with a maximum area (Triangle's -a) become parts of the size field.
PointInput readInput(const std::string& path, SizeSpec& size) {
  std::string lower = path;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!(lower.size() > 5 && lower.ends_with(".poly"))) return readPointFile(path);
  PolyInput poly = readPolyFile(path);
  for (const PolyRegion& r : poly.regions)
    if (r.maxArea) size.areaRegions.push_back({r.at, *r.maxArea, path, r.line});
  validateSizeSpec(size);
  return std::move(poly.input);
}

int runCommandLine(const CommandLine& given, std::istream& in, std::ostream& out, std::ostream& err) {
  const CommandLine cl = meshInputAsGrid(given);
#ifndef HARLEY_WITH_VTK
  if (anyVtuOutput(cl) || wantsPvtu(cl.outputGrid)) {
    err << "harley: .vtu output is not available in this build (built without VTK)\n";
    return kExitUsage;
  }
#endif
  if (const std::string misuse = graphMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (!cl.inputGraph.empty())  // --graph -p: a METIS/Chaco graph partitioned
    return reportingErrors(cl.inputGraph, err, [&] { return runGraphPartitionCase(cl, in, out); });
  if (const std::string misuse = partitionMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (const std::string misuse = adaptationMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (const std::string misuse = airfoilMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (const std::string misuse = layerMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  if (const std::string misuse = sizeMisuse(cl); !misuse.empty()) {
    err << "harley: " << misuse << "\n";
    return kExitUsage;
  }
  // A format module the run needs and cannot load: its file's error before any work (ModulePreload.h).
  const int modules = reportingErrors(cl.inputPoints, err, [&] {
    loadFormatModulesFor(cl);
    return 0;
  });
  if (modules != 0) return modules;
  if (cl.adapt) return reportingErrors(cl.inputGrid, err, [&] { return runAdaptCase(cl, in, out); });
  if (!cl.inputGrid.empty() && cl.partition)  // -ig -p: partition the grid read (Case 5 on a grid)
    return reportingErrors(cl.inputGrid, err, [&] { return runGridPartitionCase(cl, in, out); });
  if (cl.meshInput) return reportingErrors(cl.inputGrid, err, [&] { return convertMesh(cl, out); });
  if (cl.inputPoints.empty()) {
    err << "harley: no input point file given (use -i FILE; harley --help lists the options)\n";
    return kExitUsage;
  }
  out << (cl.minmax ? "You have chosen a Min-Max triangulation\n"
                    : "You have chosen a Max-Min triangulation\n");
  if (isAirfoilFile(cl.inputPoints))
    return reportingErrors(cl.inputPoints, err, [&] {
      const CommandLine sized = withSizeFieldFile(cl);  // a bad size-field file: its line, exit 1
      validateSizeSpec(sized.size);
      return runAirfoilCase(sized, in, out);
    });
  return reportingErrors(cl.inputPoints, err, [&] {
    CommandLine sized = withSizeFieldFile(cl);  // a bad size-field file: its line, exit 1
    validateSizeSpec(sized.size);               // a bad size or ratio is refused before the input is read
    PointInput input = readInput(cl.inputPoints, sized.size);
    if (!sized.size.empty() && input.curves.empty())
      throw ImpossibleRequest("the size field options (--size-max, --attractor, ...) refine a domain, and " +
                              cl.inputPoints + " has no curves");
    if (cl.layersGiven && input.curves.empty())
      throw ImpossibleRequest("--layers grows boundary layers on a domain's curves, and " + cl.inputPoints +
                              " has no curves");
    if (!input.curves.empty()) return runDomainCase(sized, input, in, out);
    return triangulateCloud(cl, std::move(input), in, out);
  });
}

}  // namespace harley::cli
