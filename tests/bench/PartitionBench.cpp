// Mesh partitioning speed and quality (issue 8): every method of core/partition, with and without cut
// refinement, against METIS 5.1's recursive bisection and k-way on the same dual graph in the same run.
// Not a CTest test; run by hand, results go to docs/performance.md ("Mesh partitioning (issue 8)").
//
//   harley_bench_partition [--cells N,N,...] [--parts P,P,...] [--mesh square|airfoil|both] [--reps K]
//                          [--input case3.input] [--skip-slow] [--methods KEY,KEY,...]
//
// Meshes (default N = 10^5 and 10^6 cells):
//  - square: the unit square with N/2 uniformly random interior points (Case 2, no refinement): uniform;
//  - airfoil: the three-element airfoil of examples/case3.input refined by Case 3 (refineDomain, aspect
//    ratio, maxCells = N) with straight boundaries (--straight-boundary): graded towards the elements. (With
//    spline boundaries Case 3 puts 73% of 10^6 cells within 0.05 of one point of the far-field circle, which
//    is no mesh to partition.)
// Each method partitions the
// same dual graph (cell-wise balance, tolerance 3%) into P parts (default 8, 16, 64); the time is that of
// partitionGraph alone (best of K, default 1), the graph and the centroids being built once beforehand.
// Every result is checked: each cell in one part, and the cut recounted from the grid's edges.
// --skip-slow leaves out Cuthill-McKee's level-set split, the unrefined spectral run and the exact spectral
// solve (spectral + FM is the multilevel solve, the default). --methods runs only the methods named by
// their keys (metis-rb, metis-kway, coordinate, coordinate-fm, cm, cm-fm, cm-levels, spectral, spectral-fm,
// exact-spectral-fm); the two METIS rows always run, as the ratios' references.
//
// Memory (issue 20): the grid and its dual graph, weights and centroids are resident before the methods run
// (printed once per mesh, in bytes per cell); each method's peak is the growth of the resident set's
// high-water mark over the resident set before its call (BenchSupport's PeakResident: its temporaries and
// its result), printed in MB and in bytes per cell. With --reps K the peak is that of the fastest run.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "domain/CurveValidation.h"
#include "domain/DomainTriangulation.h"
#include "io/PointFile.h"
#include "mesh/GridConversion.h"
#include "partition/Partition.h"
#include "refine/Refinement.h"

namespace {

using namespace harley;
using Clock = std::chrono::steady_clock;

// The CPU time of the process (every method here runs on one thread).
double cpuNow() { return bench::processCpuSeconds(); }

struct Method {
  const char* key;  // for --methods
  const char* name;
  PartitionMethod method;
  bool refine = false;
  MetisScheme scheme = MetisScheme::RecursiveBisection;
  CuthillMcKeeSplit split = CuthillMcKeeSplit::Median;
  bool slow = false;
  SpectralSolver solver = SpectralSolver::Multilevel;
};

const std::vector<Method> kMethods = {
    {"metis-rb", "METIS recursive", PartitionMethod::Metis, false, MetisScheme::RecursiveBisection},
    {"metis-kway", "METIS k-way", PartitionMethod::Metis, false, MetisScheme::KWay},
    {"coordinate", "coordinate", PartitionMethod::CoordinateBisection},
    {"coordinate-fm", "coordinate + FM", PartitionMethod::CoordinateBisection, true},
    {"cm", "Cuthill-McKee", PartitionMethod::CuthillMcKee},
    {"cm-fm", "Cuthill-McKee + FM", PartitionMethod::CuthillMcKee, true},
    {"cm-levels", "CM level sets", PartitionMethod::CuthillMcKee, false, MetisScheme::RecursiveBisection,
     CuthillMcKeeSplit::LevelSet, true},
    {"spectral", "spectral", PartitionMethod::Spectral, false, MetisScheme::RecursiveBisection,
     CuthillMcKeeSplit::Median, true},
    {"spectral-fm", "spectral + FM", PartitionMethod::Spectral, true},
    {"exact-spectral-fm", "exact spectral + FM", PartitionMethod::Spectral, true,
     MetisScheme::RecursiveBisection, CuthillMcKeeSplit::Median, true, SpectralSolver::Exact},
};

std::vector<std::size_t> numberList(const std::string& s) {
  std::vector<std::size_t> v;
  std::size_t start = 0;
  while (start < s.size()) {
    const std::size_t comma = s.find(',', start);
    v.push_back(static_cast<std::size_t>(std::atof(s.substr(start, comma - start).c_str())));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return v;
}

Grid mesh(const std::vector<std::vector<Point2>>& curves, const std::vector<bool>& ccw, std::size_t cells,
          bool uniform) {
  std::vector<Point2> interior;
  if (uniform) {
    std::uint64_t state = 12345;
    const auto next = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return 0.001 + 0.998 * (static_cast<double>(state >> 11) * 0x1.0p-53);
    };
    for (std::size_t i = 0; i < cells / 2; ++i) interior.push_back({next(), next()});
  }
  Domain d = triangulateDomain(curves, ccw, interior, DomainOptions{});
  if (!uniform) {
    RefinementOptions o;
    o.maxCells = cells;
    o.straightBoundary = true;
    refineDomain(d, o);
  }
  std::vector<std::vector<VertexId>> boundary;
  for (const DomainCurve& c : d.curves) boundary.push_back(c.vertices);
  return gridFromDomain(d.mesh, boundary);
}

std::size_t gridCut(const Grid& g, const std::vector<std::uint32_t>& part) {
  std::size_t cut = 0;
  for (const auto& [l, r] : g.edgeCells)
    if (l != kNoId && r != kNoId && part[l] != part[r]) ++cut;
  return cut;
}

struct Row {
  double seconds = 1e300;
  double cpuSeconds = 1e300;   // the process's CPU time: what a loaded machine does not inflate
  double peakMegabytes = 0.0;  // the call's peak resident growth
  PartitionResult result;
};

bool named(const std::string& list, const char* key) {
  if (list.empty()) return true;
  const std::string k(key);
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    if (list.compare(start, comma - start, k) == 0) return true;
    start = comma + 1;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes{100000, 1000000}, partCounts{8, 16, 64};
  std::string meshes = "both";
  std::string input = std::string(HARLEY_EXAMPLES_DIR) + "/case3.input";
  int reps = 1;
  bool skipSlow = false;
  std::string methods;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const auto next = [&]() -> std::string {
      if (k + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++k];
    };
    if (a == "--cells")
      sizes = numberList(next());
    else if (a == "--parts")
      partCounts = numberList(next());
    else if (a == "--mesh")
      meshes = next();
    else if (a == "--reps")
      reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--input")
      input = next();
    else if (a == "--skip-slow")
      skipSlow = true;
    else if (a == "--methods")
      methods = next();
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }

  struct Shape {
    std::string name;
    std::vector<std::vector<Point2>> curves;
    std::vector<bool> ccw;
  };
  std::vector<Shape> shapes;
  if (meshes == "square" || meshes == "both")
    shapes.push_back({"square", {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true}});
  if (meshes == "airfoil" || meshes == "both") {
    const PointInput in = readPointFile(input);
    Shape s{"airfoil", {}, {}};
    for (const CurveSummary& c : validateCurves(in)) {
      s.curves.push_back(c.points);
      s.ccw.push_back(c.counterClockwise);
    }
    shapes.push_back(s);
  }

  for (std::size_t start = 0; start < methods.size();) {  // every key named must be a method's
    const std::size_t comma = std::min(methods.find(',', start), methods.size());
    const std::string key = methods.substr(start, comma - start);
    if (std::none_of(kMethods.begin(), kMethods.end(), [&](const Method& m) { return key == m.key; })) {
      std::fprintf(stderr, "--methods: no method has the key '%s'\n", key.c_str());
      return 2;
    }
    start = comma + 1;
  }
  const auto skipped = [&](std::size_t m) {
    return m >= 2 && ((skipSlow && kMethods[m].slow) || !named(methods, kMethods[m].key));
  };
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    std::printf("load average at start: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  for (const Shape& shape : shapes)
    for (const std::size_t size : sizes) {
      const double before = bench::residentMegabytes();
      const Grid grid = mesh(shape.curves, shape.ccw, size, shape.name == "square");
      const DualGraph graph = dualGraph(grid);
      const std::vector<std::uint32_t> weights = cellWeights(grid, PartitionBalance::Cells);
      const std::vector<Point2> centroids = cellCentroids(grid, gridCellCorners(grid));
      const double held = bench::residentMegabytes() - before;
      std::printf(
          "\n%s, %u cells: the grid, its dual graph, weights and centroids hold %.0f MB (%.1f bytes per "
          "cell)\n\n",
          shape.name.c_str(), grid.cellCount, held, bench::bytesPer(held, grid.cellCount));
      std::printf(
          "| mesh | cells | parts | method | cut | cut / METIS rb | cut / METIS kway | imbalance | time s | "
          "time / METIS rb | CPU s | CPU / METIS rb | peak MB | peak B/cell |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
      for (const std::size_t parts : partCounts) {
        int dim = 0;
        while ((std::size_t(1) << dim) < parts) ++dim;
        std::vector<Row> rows(kMethods.size());
        for (std::size_t m = 0; m < kMethods.size(); ++m) {
          if (skipped(m)) continue;
          PartitionOptions o;
          o.dimension = dim;
          o.method = kMethods[m].method;
          o.refineCut = kMethods[m].refine;
          o.metisScheme = kMethods[m].scheme;
          o.cuthillMcKeeSplit = kMethods[m].split;
          o.spectralSolver = kMethods[m].solver;
          for (int rep = 0; rep < reps; ++rep) {
            bench::PeakResident peak;
            if (!peak.start()) {
              std::fprintf(stderr, "the peak resident set cannot be reset (/proc/self/clear_refs)\n");
              return 1;
            }
            const double c0 = cpuNow();
            const auto t0 = Clock::now();
            PartitionResult r = partitionGraph(graph, weights, centroids, o);
            const double s = std::chrono::duration<double>(Clock::now() - t0).count();
            const double cpu = cpuNow() - c0;
            const double peakMegabytes = peak.growthMegabytes();
            if (gridCut(grid, r.part) != r.cut) {
              std::fprintf(stderr, "%s: the reported cut is wrong\n", kMethods[m].name);
              return 1;
            }
            if (s < rows[m].seconds) rows[m] = {s, cpu, peakMegabytes, std::move(r)};
          }
        }
        const Row& rb = rows[0];
        const Row& kway = rows[1];
        for (std::size_t m = 0; m < kMethods.size(); ++m) {
          if (skipped(m)) continue;
          const Row& r = rows[m];
          std::printf(
              "| %s | %u | %zu | %s | %zu | %.3f | %.3f | %.4f | %.3f | %.2f | %.3f | %.2f | %.0f | %.1f |\n",
              shape.name.c_str(), grid.cellCount, parts, kMethods[m].name, r.result.cut,
              double(r.result.cut) / double(rb.result.cut), double(r.result.cut) / double(kway.result.cut),
              r.result.imbalance, r.seconds, r.seconds / rb.seconds, r.cpuSeconds,
              r.cpuSeconds / rb.cpuSeconds, r.peakMegabytes,
              bench::bytesPer(r.peakMegabytes, grid.cellCount));
          std::fflush(stdout);
        }
      }
    }
  if (getloadavg(load, 3) == 3)
    std::printf("\nload average at the end: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  return 0;
}
