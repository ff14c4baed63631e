// Partition quality on the Walshaw archive's graphs (issue 20): spectral bisection with cut refinement
// (multilevel and exact solves) and METIS 5.1 (recursive bisection and k-way) on the same graph in the same
// run, at 2 parts against the archive's best cut and at 8 to 64 parts against METIS k-way. Not a CTest test;
// results go to docs/performance.md ("Graph partitioning records").
//
//   harley_bench_walshaw [--imbalance T] [--parts P,P,...] [--starts S] [--no-exact] [DIR]
//
// DIR: tests/data/walshaw by default; T: 0.03; P: 2,8,16,32,64; S: PartitionOptions::refinementStarts (the
// cut refinement's grown starts, 48); --no-exact leaves out the exact spectral solve's row. The cut is
// recounted from the parts here, and the heaviest part of ours is checked against the tolerance.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/MetisGraphFile.h"
#include "partition/Partition.h"

using namespace harley;

namespace {

struct Record {
  const char* name;
  std::size_t best;  // the archive's best two-part cut
};
constexpr Record kGraphs[] = {{"3elt", 87}, {"4elt", 137}, {"crack", 182}, {"whitaker3", 126}};

struct Method {
  const char* name;
  PartitionMethod method;
  SpectralSolver solver = SpectralSolver::Multilevel;
  MetisScheme scheme = MetisScheme::RecursiveBisection;
};
const std::vector<Method> kMethods = {
    {"METIS recursive", PartitionMethod::Metis},
    {"METIS k-way", PartitionMethod::Metis, SpectralSolver::Multilevel, MetisScheme::KWay},
    {"spectral + FM", PartitionMethod::Spectral},
    {"exact spectral + FM", PartitionMethod::Spectral, SpectralSolver::Exact},
};

}  // namespace

int main(int argc, char** argv) {
  std::string dir = HARLEY_WALSHAW_DIR;
  double tolerance = 0.03;
  std::vector<int> dims = {1, 3, 4, 5, 6};
  std::vector<Method> methods = kMethods;
  int starts = PartitionOptions().refinementStarts;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--imbalance" && k + 1 < argc) {
      tolerance = std::atof(argv[++k]);
    } else if (a == "--parts" && k + 1 < argc) {
      dims.clear();
      for (const char* p = argv[++k]; *p;) {
        char* end = nullptr;
        const unsigned long parts = std::strtoul(p, &end, 10);
        int dim = 0;
        while ((2ul << dim) <= parts) ++dim;
        if (end == p || parts < 2 || (1ul << dim) != parts) {
          std::fprintf(stderr, "--parts: a list of powers of two from 2, such as 2,8\n");
          return 2;
        }
        dims.push_back(dim);
        p = *end == ',' ? end + 1 : end;
      }
    } else if (a == "--starts" && k + 1 < argc) {
      starts = std::atoi(argv[++k]);
    } else if (a == "--no-exact") {
      methods.pop_back();
    } else {
      dir = a;
    }
  }
  std::printf("| graph | parts | method | cut | cut / best | cut / METIS k-way | imbalance | time s |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Record& g : kGraphs) {
    MetisGraph file = readMetisGraph(dir + "/" + g.name + ".graph");
    DualGraph graph;
    graph.offsets = std::move(file.offsets);
    graph.adjacency = std::move(file.adjacency);
    for (const int dim : dims) {
      std::vector<PartitionResult> results;
      std::vector<double> seconds;
      for (const Method& m : methods) {
        PartitionOptions o;
        o.dimension = dim;
        o.method = m.method;
        o.spectralSolver = m.solver;
        o.metisScheme = m.scheme;
        o.refineCut = m.method != PartitionMethod::Metis;
        o.tolerance = tolerance;
        o.refinementStarts = starts;
        const auto t0 = std::chrono::steady_clock::now();
        PartitionResult r = partitionGraph(graph, file.weight, {}, o);
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (cutEdges(graph, r.part) != r.cut) {
          std::fprintf(stderr, "%s: the reported cut is wrong\n", m.name);
          return 1;
        }
        // Ours keep every part within the tolerance (METIS may pass it: docs/performance.md, "Held-out").
        std::vector<std::uint64_t> load(r.partCount, 0);
        std::uint64_t total = 0;
        for (std::size_t v = 0; v < r.part.size(); ++v)
          load[r.part[v]] += file.weight[v], total += file.weight[v];
        const std::uint64_t heaviest = *std::max_element(load.begin(), load.end());
        if (m.method != PartitionMethod::Metis &&
            double(heaviest) > (1.0 + tolerance) * double(total) / double(r.partCount)) {
          std::fprintf(stderr, "%s: a part of weight %llu passes the tolerance\n", m.name,
                       static_cast<unsigned long long>(heaviest));
          return 1;
        }
        results.push_back(std::move(r));
      }
      const double kway = double(results[1].cut);
      for (std::size_t m = 0; m < methods.size(); ++m) {
        const PartitionResult& r = results[m];
        char best[32] = "";
        if (dim == 1) std::snprintf(best, sizeof best, "%.3f", double(r.cut) / double(g.best));
        std::printf("| %s | %u | %s | %zu | %s | %.3f | %.4f | %.3f |\n", g.name, 1u << dim, methods[m].name,
                    r.cut, best, double(r.cut) / kway, r.imbalance, seconds[m]);
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
