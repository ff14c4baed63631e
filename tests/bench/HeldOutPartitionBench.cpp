// Partition quality on held-out shapes (issue 20, item 3): meshes of outlines the partitioning was not
// tuned on, each refined by Case 3 (aspect ratio, maxCells N, straight boundaries) to N cells (20,000 by
// default, the issue's), into 8 and 16 parts, every refined method and the METIS type against METIS's
// recursive bisection on the same dual graph, cell-wise balance, tolerance 3%. Not a CTest test; run by
// hand, results go to docs/performance.md ("Held-out shapes").
//
//   harley_bench_heldout_partition [--cells N] [--parts P,P,...]
//
// The outlines (tests/support/Shapes.h): a fractal coastline (level 8), a spiky star polygon of 200
// corners, the square with two rings of holes, and the glyph 'E'. Each run is judged by the bounds issue 8
// set and the summary line shows: every part within 1 + tolerance of the average (the imbalance
// `harley -p` prints), and for spectral + FM a cut within 1.05 of METIS recursive bisection's (the other
// methods' cuts are shown beside it, with no bound). Every
// result is checked: each cell in one part, the cut and the largest part recounted from the grid.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "partition/Partition.h"
#include "refine/Refinement.h"
#include "support/Shapes.h"

namespace {

using namespace harley;

struct Method {
  const char* name;
  PartitionMethod method;
  bool refine;
  MetisScheme scheme = MetisScheme::RecursiveBisection;
  bool judgedByCut = false;  // against 1.05 x METIS rb (issue 8's bound for spectral + FM)
};

const std::vector<Method> kMethods = {
    {"METIS recursive", PartitionMethod::Metis, false, MetisScheme::RecursiveBisection},
    {"METIS k-way", PartitionMethod::Metis, false, MetisScheme::KWay},
    {"coordinate + FM", PartitionMethod::CoordinateBisection, true},
    {"Cuthill-McKee + FM", PartitionMethod::CuthillMcKee, true},
    {"spectral + FM", PartitionMethod::Spectral, true, MetisScheme::RecursiveBisection, true},
};

Grid refinedGrid(const test::Shape& shape, std::size_t cells) {
  Domain d = triangulateDomain(shape.curves, test::orientations(shape), shape.interior, DomainOptions{});
  RefinementOptions o;
  o.maxCells = cells;
  o.straightBoundary = true;
  refineDomain(d, o);
  std::vector<std::vector<VertexId>> boundary;
  for (const DomainCurve& c : d.curves) boundary.push_back(c.vertices);
  return gridFromDomain(d.mesh, boundary);
}

struct Recount {
  std::size_t cut = 0;
  std::uint32_t largest = 0;
  bool everyCellPlaced = true;
};

Recount recount(const Grid& g, const std::vector<std::uint32_t>& part, std::uint32_t parts) {
  Recount r;
  std::vector<std::uint32_t> cells(parts, 0);
  for (const std::uint32_t p : part) {
    if (p >= parts) {
      r.everyCellPlaced = false;
      continue;
    }
    ++cells[p];
  }
  r.everyCellPlaced = r.everyCellPlaced && part.size() == g.cellCount;
  for (const std::uint32_t c : cells) r.largest = std::max(r.largest, c);
  for (const auto& [l, rr] : g.edgeCells)
    if (l != kNoId && rr != kNoId && part[l] != part[rr]) ++r.cut;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t cells = 20000;
  std::vector<std::size_t> partCounts{8, 16};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--cells" && k + 1 < argc) {
      cells = static_cast<std::size_t>(std::atof(argv[++k]));
    } else if (a == "--parts" && k + 1 < argc) {
      partCounts.clear();
      for (const char* p = argv[++k]; *p;) {
        char* end = nullptr;
        partCounts.push_back(std::strtoull(p, &end, 10));
        if (end == p) break;
        p = *end == ',' ? end + 1 : end;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--cells N] [--parts P,P,...]\n", argv[0]);
      return 2;
    }
  }
  const std::vector<test::Shape> shapes = {test::coastline(8, 1), test::spikyPolygon(200, 1),
                                           test::nestedHoles(2), test::glyph('E')};
  const double tolerance = PartitionOptions{}.tolerance;
  std::printf(
      "| shape | cells | parts | method | cut | cut / METIS rb | imbalance | largest part | CPU s | within "
      "bounds |\n|---|---|---|---|---|---|---|---|---|---|\n");
  int runs = 0, within = 0;
  std::vector<std::string> short_;
  for (const test::Shape& shape : shapes) {
    const Grid grid = refinedGrid(shape, cells);
    const DualGraph graph = dualGraph(grid);
    const std::vector<std::uint32_t> weights = cellWeights(grid, PartitionBalance::Cells);
    const std::vector<Point2> centroids = cellCentroids(grid, gridCellCorners(grid));
    for (const std::size_t parts : partCounts) {
      int dim = 0;
      while ((std::size_t(1) << dim) < parts) ++dim;
      std::size_t metisCut = 0;
      for (const Method& m : kMethods) {
        PartitionOptions o;
        o.dimension = dim;
        o.method = m.method;
        o.refineCut = m.refine;
        o.metisScheme = m.scheme;
        o.tolerance = tolerance;
        const double c0 = bench::processCpuSeconds();
        const PartitionResult r = partitionGraph(graph, weights, centroids, o);
        const double cpu = bench::processCpuSeconds() - c0;
        const Recount own = recount(grid, r.part, r.partCount);
        if (!own.everyCellPlaced || own.cut != r.cut || own.largest != r.largestPartCells) {
          std::fprintf(stderr, "%s, %s: the result does not recount (cut %zu against %zu)\n",
                       shape.name.c_str(), m.name, own.cut, r.cut);
          return 1;
        }
        if (m.method == PartitionMethod::Metis && m.scheme == MetisScheme::RecursiveBisection)
          metisCut = r.cut;
        const double ratio = double(r.cut) / double(metisCut);
        const bool balanced = r.imbalance <= 1.0 + tolerance;
        const bool cutOk = !m.judgedByCut || ratio <= 1.05;
        const bool ok = balanced && cutOk;
        ++runs;
        within += ok;
        if (!ok)
          short_.push_back(shape.name + " into " + std::to_string(parts) + ", " + m.name + ": " +
                           (balanced ? "" : "imbalance over 1 + tolerance ") +
                           (cutOk ? "" : "cut over 1.05x"));
        std::printf("| %s | %u | %zu | %s | %zu | %.3f | %.4f | %u | %.3f | %s |\n", shape.name.c_str(),
                    grid.cellCount, parts, m.name, r.cut, ratio, r.imbalance, r.largestPartCells, cpu,
                    ok ? "yes" : "NO");
        std::fflush(stdout);
      }
    }
  }
  std::printf("\n%d of %d runs within the bounds\n", within, runs);
  for (const std::string& s : short_) std::printf("- %s\n", s.c_str());
  return 0;
}
