#include "PartitionCase.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "CaseRunner.h"
#include "Output.h"
#include "Questions.h"
#include "common/ModuleFormats.h"
#include "domain/DomainFromGrid.h"
#include "io/GridFile.h"
#include "mesh/GridConversion.h"
#include "partition/CommunicationGraph.h"
#include "partition/Partition.h"
#include "pipeline/FormatRegistry.h"
#include "pipeline/Partition.h"
#include "util/Errors.h"

namespace harley::cli {

namespace {

constexpr int kDefaultDimension = 3;
constexpr PartitionMethod kDefaultMethod = PartitionMethod::CoordinateBisection;
constexpr double kDefaultAlpha = 1.0, kDefaultBeta = 0.01;

// A Fiedler value as the manual prints it: Fortran's E format with 14 decimals ("-1.67828261852264E+00").
std::string fortranE(double v) {
  if (v == 0) v = 0;  // no "-0"
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.14E", v);
  return buffer;
}

// A cost as the schedule prints it: 6 significant digits.
std::string cost6(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

// The -o path without a .vtu or .pvtu extension: what the part and schedule files are named after.
std::string partBase(std::string output) {
  // "case/constant/polyMesh/" names the polyMesh folder: its files go beside it, as for "...polyMesh".
  while (output.size() > 1 && output.back() == '/') output.pop_back();
  if (wantsPvtu(output)) return output.substr(0, output.size() - 5);  // any case, as the writers are picked
  if (wantsVtu(output)) return output.substr(0, output.size() - 4);
  return output;
}

}  // namespace

bool parsePartitionOption(const std::string& arg, const std::function<std::string(const char*)>& value,
                          CommandLine& cl) {
  if (arg == "--partition-dim") {
    const std::string v = value("a dimension 0..12");
    char* end = nullptr;
    const long d = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end != '\0' || d < 0 || d > kMaxPartitionDimension)
      throw UsageError("--partition-dim takes a whole number from 0 to 12 (2^D parts), not \"" + v + "\"");
    cl.partitionDimension = static_cast<int>(d);
  } else if (arg == "--partition-type") {
    const std::string v = value("1, 2, 3, 4, coordinate, cuthill-mckee, spectral or metis");
    cl.partitionType = pipeline::partitionMethodNamed(v);
    if (!cl.partitionType)
      throw UsageError("--partition-type takes 1|coordinate, 2|cuthill-mckee, 3|spectral or 4|metis, not \"" +
                       v + "\"");
  } else if (arg == "--balance") {
    const std::string v = value("cells or edges");
    if (v == "cells")
      cl.balance = PartitionBalance::Cells;
    else if (v == "edges")
      cl.balance = PartitionBalance::Edges;
    else
      throw UsageError("--balance takes cells or edges, not \"" + v + "\"");
  } else if (arg == "--graph") {
    cl.inputGraph = value("a METIS/Chaco graph file name");
  } else if (arg == "--refine-cut") {
    cl.refineCut = true;
  } else if (arg == "--cm-split") {
    const std::string v = value("median or level-set");
    if (v == "median")
      cl.cuthillMcKeeSplit = CuthillMcKeeSplit::Median;
    else if (v == "level-set")
      cl.cuthillMcKeeSplit = CuthillMcKeeSplit::LevelSet;
    else
      throw UsageError("--cm-split takes median or level-set, not \"" + v + "\"");
  } else if (arg == "--coordinate-axis") {
    const std::string v = value("alternate or longer");
    if (v == "alternate")
      cl.coordinateAxis = CoordinateAxis::Alternate;
    else if (v == "longer")
      cl.coordinateAxis = CoordinateAxis::LongerExtent;
    else
      throw UsageError("--coordinate-axis takes alternate or longer, not \"" + v + "\"");
  } else if (arg == "--metis-scheme") {
    const std::string v = value("recursive or kway");
    if (v == "recursive")
      cl.metisScheme = MetisScheme::RecursiveBisection;
    else if (v == "kway")
      cl.metisScheme = MetisScheme::KWay;
    else
      throw UsageError("--metis-scheme takes recursive or kway, not \"" + v + "\"");
  } else if (arg == "--spectral") {
    const std::string v = value("multilevel or exact");
    if (v == "multilevel")
      cl.spectralSolver = SpectralSolver::Multilevel;
    else if (v == "exact")
      cl.spectralSolver = SpectralSolver::Exact;
    else
      throw UsageError("--spectral takes multilevel or exact, not \"" + v + "\"");
  } else if (arg == "--imbalance") {
    const std::string v = value("a tolerance such as 0.03");
    char* end = nullptr;
    const double t = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !(t >= 0 && t <= 1))
      throw UsageError(
          "--imbalance takes a tolerance from 0 to 1 (0.03: parts within 3% of the average), not \"" + v +
          "\"");
    cl.imbalance = t;
  } else if (arg == "--message-cost") {
    const std::string v = value("ALPHA,BETA");
    const std::size_t comma = v.find(',');
    char *end1 = nullptr, *end2 = nullptr;
    const std::string a = comma == std::string::npos ? v : v.substr(0, comma);
    const std::string b = comma == std::string::npos ? "" : v.substr(comma + 1);
    const double alpha = std::strtod(a.c_str(), &end1), beta = std::strtod(b.c_str(), &end2);
    if (comma == std::string::npos || end1 == a.c_str() || *end1 != '\0' || end2 == b.c_str() ||
        *end2 != '\0' || !std::isfinite(alpha) || !std::isfinite(beta) || alpha < 0 || beta < 0)
      throw UsageError("--message-cost takes ALPHA,BETA, two numbers >= 0, not \"" + v + "\"");
    cl.messageCost = {alpha, beta};
  } else {
    return false;
  }
  return true;
}

bool wantsPvtu(const std::string& path) {
  return pipeline::endsInExtension(pipeline::lowerCaseName(path), ".pvtu");
}

bool partitionWritesOutput(const CommandLine& cl) {
  return cl.partition && (wantsVtu(cl.outputGrid) || wantsPvtu(cl.outputGrid));
}

std::string partitionMisuse(const CommandLine& cl) {
  if (!cl.partition) {
    if (cl.partitionDimension || cl.partitionType || cl.balance || cl.refineCut || cl.cuthillMcKeeSplit ||
        cl.coordinateAxis || cl.metisScheme || cl.messageCost || cl.spectralSolver || cl.imbalance)
      return "the partitioning options (--partition-dim, --partition-type, --balance, --refine-cut, ...) "
             "need -p";
    if (wantsPvtu(cl.outputGrid)) return "a .pvtu output holds one piece per part: give -p";
    return "";
  }
  if (!cl.inputGrid.empty() && !cl.adapt) {
    if (!cl.inputPoints.empty()) return "-ig with -p partitions the grid read; -i is for Cases 1 to 3";
    if (!cl.inputSolution.empty()) return "-is is the solution of a solution-adaptive run: give -a too";
  }
  return "";
}

std::vector<double> inGridCellOrder(const Mesh& mesh, std::span<const double> perSlot) {
  std::vector<double> v;
  v.reserve(mesh.cellCount());
  for (TriangleId t = 0; t < mesh.triangleSlotCount() && t < perSlot.size(); ++t)
    if (mesh.isCell(t)) v.push_back(perSlot[t]);
  return v;
}

pipeline::PartitionRequest askPartitionRequest(const CommandLine& cl, std::istream& in, std::ostream& out) {
  pipeline::PartitionRequest request;
  Questions questions(in, out, !isatty(STDIN_FILENO));
  // The manual's two questions, unless the flags answer them.
  if (cl.partitionDimension) {
    request.dimension = *cl.partitionDimension;
  } else {
    const std::vector<double> d = questions.ask("Enter dimension of coloring:");
    request.dimension = kDefaultDimension;
    if (!d.empty()) {
      if (d[0] >= 0 && d[0] <= kMaxPartitionDimension && d[0] == std::floor(d[0]))
        request.dimension = static_cast<int>(d[0]);
      else
        out << "The dimension of coloring is a whole number from 0 to " << kMaxPartitionDimension
            << "; taking " << kDefaultDimension << ".\n";
    }
  }
  if (cl.partitionType) {
    request.method = *cl.partitionType;
  } else {
    out << "    1 : Coordinate bisection\n"
        << "    2 : Cuthill-McKee\n"
        << "    3 : Spectral\n"
        << "    4 : METIS\n";
    const std::vector<double> t = questions.ask("Enter partitioning type:");
    request.method = kDefaultMethod;
    if (!t.empty()) {
      if (t[0] == 1 || t[0] == 2 || t[0] == 3 || t[0] == 4)
        request.method = static_cast<PartitionMethod>(static_cast<int>(t[0]));
      else
        out << "The partitioning type is 1, 2, 3 or 4; taking " << static_cast<int>(kDefaultMethod) << ".\n";
    }
  }
  request.balance = cl.balance.value_or(PartitionBalance::Cells);
  request.refineCut = cl.refineCut;
  if (cl.cuthillMcKeeSplit) request.cuthillMcKeeSplit = *cl.cuthillMcKeeSplit;
  if (cl.coordinateAxis) request.axis = *cl.coordinateAxis;
  if (cl.metisScheme) request.metisScheme = *cl.metisScheme;
  if (cl.spectralSolver) request.spectralSolver = *cl.spectralSolver;
  if (cl.imbalance) request.tolerance = *cl.imbalance;
  if (cl.refineCut && request.method == PartitionMethod::Metis)
    out << "METIS refines its own cuts: --refine-cut is for types 1 to 3.\n";
  return request;
}

void printFiedlerValues(const pipeline::PartitionRequest& request, const PartitionResult& result,
                        std::ostream& out) {
  if (request.method != PartitionMethod::Spectral) return;
  // The manual's sign: its Laplacian is L = -D + A, whose eigenvalues are ours negated.
  for (const double lambda : result.fiedlerValues())
    out << "Fiedler Value = " << (std::isnan(lambda) ? std::string("(not converged)") : fortranE(-lambda))
        << "\n";
  if (result.spectralFallbacks > 0)
    out << "The eigen-solver did not converge for " << result.spectralFallbacks
        << (result.spectralFallbacks == 1 ? " bisection" : " bisections") << ": split by Cuthill-McKee\n";
}

int runPartitionCase(const CommandLine& cl, const PartitionSubject& subject, std::istream& in,
                     std::ostream& out) {
  const Grid& grid = *subject.grid;
  const pipeline::PartitionRequest request = askPartitionRequest(cl, in, out);
  const std::uint32_t parts = 1u << request.dimension;
  if (const std::optional<std::string> why = pipeline::partitionRefusal(grid.cellCount, request))
    throw ImpossibleRequest(*why);
  out << "number of partitions = " << parts << "\n" << std::flush;
  const pipeline::PartitionOutcome outcome = pipeline::partition(grid, request, nullptr);
  const PartitionResult& result = outcome.result;
  const CommunicationGraph& comm = outcome.communication;
  printFiedlerValues(request, result, out);
  // Files: the .vtu / .pvtu (when -o names one), the part file and the schedule beside it.
  const std::string& output = cl.outputGrid;
  if (partitionWritesOutput(cl)) {
#ifdef HARLEY_WITH_VTK
    vtkio::PartitionedGrid pg;
    pg.grid = &grid;
    pg.part = result.part;
    pg.partCount = result.partCount;
    pg.values = subject.values;
    pg.gamma = subject.gamma;
    pg.cellMeasure = subject.cellMeasure;
    pg.measureName = subject.measureName;
    writePartitionedVtk(output, pg, wantsPvtu(output));
    out << "Grid write complete\n";
#else
    throw OutputError("cannot write " + output + ": VTK output needs a build with VTK");
#endif
  }
  const std::string base = partBase(output);
  writePartFile(partFileName(base, parts), result.part);
  writeScheduleFile(scheduleFileName(base, parts), comm);
  out << "Partitioning write complete\n";

  out << pipeline::partitionSummaryLine(result, comm) << "\n";
  const double alpha = cl.messageCost ? cl.messageCost->first : kDefaultAlpha;
  const double beta = cl.messageCost ? cl.messageCost->second : kDefaultBeta;
  const CommunicationCost cost = communicationCost(comm, alpha, beta);
  out << "Communication schedule (cycle: parts exchanging and their shared vertices; cost alpha + beta m of "
         "the "
         "longest message m, alpha = "
      << cost6(alpha) << ", beta = " << cost6(beta) << "):\n";
  std::size_t e = 0;
  for (std::uint32_t c = 0; c < comm.cycleCount; ++c) {
    out << "cycle " << c + 1 << ":";
    for (; e < comm.exchanges.size() && comm.exchanges[e].cycle == c; ++e)
      out << " " << comm.exchanges[e].a << "-" << comm.exchanges[e].b << " ("
          << comm.exchanges[e].sharedVertices << ")";
    out << "  cost " << cost6(cost.perCycle[c]) << "\n";
  }
  out << "Communication cost " << cost6(cost.total) << " over " << comm.cycleCount
      << (comm.cycleCount == 1 ? " cycle" : " cycles") << "\n";
  return kExitOk;
}

void writeReadGrid(const CommandLine& cl, const Grid& grid, const std::vector<Marker>& markers,
                   std::ostream& out) {
  std::optional<Domain> domain;  // a .vtu is written from the mesh: rebuilt only when one is asked for
  if (anyVtuOutput(cl)) domain = domainFromGrid(grid);
  pipeline::MeshOutput output;
  output.mesh = domain ? &domain->mesh : nullptr;
  output.grid = &grid;
  output.markers = markers;
  writeGridOutput(cl, output, out);
}

int runGridPartitionCase(const CommandLine& cl, std::istream& in, std::ostream& out) {
  std::vector<Marker> markers;
  const Grid grid = readGridSaying(cl, cl.inputGrid, out, markers);
  writeReadGrid(cl, grid, markers, out);
  PartitionSubject subject;
  subject.grid = &grid;
  return runPartitionCase(cl, subject, in, out);
}

}  // namespace harley::cli
