// Point-cloud triangulation speed and memory: our engine against CGAL's Delaunay_triangulation_2 (the
// reference), in one process, on the same points. Not a CTest test; run by hand, results go to
// docs/performance.md.
//
//   harley_bench_triangulation [--max-n N] [--reps K] [--no-minmax] [--no-memory]
//   harley_bench_triangulation --profile N [--reps K]   (only ours, uniform N points: for perf / callgrind)
//
// For n = 1e4, 1e5, 1e6 (up to --max-n) and three distributions (uniform in the unit square; 100 Gaussian
// clusters of sigma 0.01; a square lattice of side round(sqrt(n))):
//  - time: best of K runs (steady_clock; ours and CGAL alternate) of only the call:
//  triangulatePointCloud(points, {MaxMin, Spatial})
//    for ours, the range insert dt.insert(begin, end) for CGAL (which includes CGAL's own spatial sort);
//  - peak memory: each run in a forked child, which reports getrusage(RUSAGE_SELF).ru_maxrss minus its
//    resident set just before the call through a pipe, so no run's memory hides another's;
//  - cell counts of both (any triangulation of the same points has 2n - h - 2 cells: a mismatch is a bug).
// With MinMax timing for ours on the uniform points (no CGAL counterpart).

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "geometry/Predicates.h"
#include "support/Generators.h"
#include "triangulate/Triangulation.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel>;
using CgalPoint = Kernel::Point_2;
using Clock = std::chrono::steady_clock;

/// Resident set size of this process now, in KiB (from /proc/self/statm).
long residentKiB() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return -1;
  long size = 0, resident = 0;
  const int got = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  if (got != 2) return -1;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/// What one run reports.
struct Run {
  double seconds = 0.0;
  std::size_t cells = 0;
};

/// What a forked memory run reports through its pipe.
struct MemoryReport {
  long peakKiB = -1;    ///< ru_maxrss at the end
  long beforeKiB = -1;  ///< resident set just before the call
  std::size_t cells = 0;
};

/// Runs `run` once in a forked child and returns the growth of the child's peak resident set over its
/// resident set just before the call, in MiB (negative on failure).
double peakMiBInChild(const std::function<Run()>& run, std::size_t* cells) {
  int fds[2];
  if (pipe(fds) != 0) return -1.0;
  std::fflush(stdout);
  // Give back the heap memory this process freed but kept, before forking: the child's peak starts at its
  // resident set at the fork (the kernel sets its high-water mark then), and it must not be able to reuse
  // already resident free pages without its peak showing them.
  malloc_trim(0);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return -1.0;
  }
  if (pid == 0) {
    close(fds[0]);
    MemoryReport report;
    report.beforeKiB = residentKiB();
    const Run r = run();
    struct rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    report.peakKiB = usage.ru_maxrss;  // KiB on Linux
    report.cells = r.cells;
    const ssize_t w = write(fds[1], &report, sizeof report);
    close(fds[1]);
    _exit(w == static_cast<ssize_t>(sizeof report) ? 0 : 1);
  }
  close(fds[1]);
  MemoryReport report;
  std::size_t got = 0;
  while (got < sizeof report) {
    const ssize_t k = read(fds[0], reinterpret_cast<char*>(&report) + got, sizeof report - got);
    if (k <= 0) break;
    got += static_cast<std::size_t>(k);
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got != sizeof report || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  if (cells) *cells = report.cells;
  return double(report.peakKiB - report.beforeKiB) / 1024.0;
}

Run runOurs(const std::vector<harley::Point2>& points, harley::SwapCriterion criterion) {
  const auto t0 = Clock::now();
  harley::PointCloudTriangulation r =
      harley::triangulatePointCloud(points, {criterion, harley::InsertionOrder::Spatial, nullptr});
  const auto t1 = Clock::now();
  return {std::chrono::duration<double>(t1 - t0).count(), r.mesh.cellCount()};  // r is freed after timing
}

Run runCgal(const std::vector<CgalPoint>& points) {
  Delaunay dt;
  const auto t0 = Clock::now();
  dt.insert(points.begin(), points.end());
  const auto t1 = Clock::now();
  return {std::chrono::duration<double>(t1 - t0).count(), dt.number_of_faces()};
}

Run bestOf(int reps, const std::function<Run()>& run) {
  Run best{std::numeric_limits<double>::infinity(), 0};
  for (int k = 0; k < reps; ++k) {
    const Run r = run();
    if (r.seconds < best.seconds) best = r;
  }
  return best;
}

/// Best of `reps` runs of each of a and b, alternating a, b, a, b, ...: on a shared machine both then see
/// the same spells of contention, which keeps their ratio honest.
std::pair<Run, Run> bestOfAlternating(int reps, const std::function<Run()>& a,
                                      const std::function<Run()>& b) {
  Run bestA{std::numeric_limits<double>::infinity(), 0}, bestB = bestA;
  for (int k = 0; k < reps; ++k) {
    const Run ra = a();
    if (ra.seconds < bestA.seconds) bestA = ra;
    const Run rb = b();
    if (rb.seconds < bestB.seconds) bestB = rb;
  }
  return {bestA, bestB};
}

struct Distribution {
  const char* name;
  std::function<std::vector<harley::Point2>(std::size_t)> make;
};

void usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--max-n N] [--reps K] [--no-minmax] [--no-memory] | --profile N [--reps K]\n",
               argv0);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t maxN = 1000000;
  int reps = 3;
  bool minmax = true;
  bool memory = true;
  std::size_t profileN = 0;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--max-n" && k + 1 < argc) {
      maxN = std::strtoull(argv[++k], nullptr, 10);
    } else if (a == "--reps" && k + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++k]));
    } else if (a == "--no-minmax") {
      minmax = false;
    } else if (a == "--no-memory") {
      memory = false;
    } else if (a == "--profile" && k + 1 < argc) {
      profileN = std::strtoull(argv[++k], nullptr, 10);
    } else {
      usage(argv[0]);
      return 2;
    }
  }
#ifndef NDEBUG
  std::printf("WARNING: built without NDEBUG (not a Release build): the timings mean little.\n");
#endif
  if (profileN > 0) {
    // Only our engine, on uniform points, K times: a clean process to run under perf or callgrind.
    const std::vector<harley::Point2> points = harley::test::uniformPoints(profileN, 12345);
    for (int k = 0; k < reps; ++k) {
      harley::resetPredicateStats();
      const Run r = runOurs(points, harley::SwapCriterion::MaxMin);
      const harley::PredicateStats stats = harley::predicateStats();
      std::printf("ours MaxMin uniform n=%zu: %.4f s, %zu cells; exact stage: %llu orient2d, %llu incircle\n",
                  profileN, r.seconds, r.cells, stats.orientExact, stats.incircleExact);
    }
    return 0;
  }

  const std::vector<Distribution> distributions = {
      {"uniform", [](std::size_t n) { return harley::test::uniformPoints(n, 12345); }},
      {"clusters", [](std::size_t n) { return harley::test::gaussianClusters(n, 100, 0.01, 23456); }},
      {"lattice",
       [](std::size_t n) {
         return harley::test::squareLattice(std::size_t(std::llround(std::sqrt(double(n)))));
       }},
  };
  const std::size_t sizes[] = {10000, 100000, 1000000};

  std::printf("best of %d; memory = peak RSS growth of a forked child over its RSS before the call\n\n",
              reps);
  std::printf("%-9s %8s %10s %10s %7s %9s %9s %7s %10s %10s\n", "dist", "n", "ours s", "CGAL s", "ratio",
              "ours MB", "CGAL MB", "ratio", "ours cells", "CGAL cells");
  std::vector<std::string> warnings, minmaxLines;
  for (const Distribution& d : distributions) {
    for (std::size_t size : sizes) {
      if (size > maxN) continue;
      const std::vector<harley::Point2> points = d.make(size);
      std::vector<CgalPoint> cgalPoints;
      cgalPoints.reserve(points.size());
      for (const harley::Point2& p : points) cgalPoints.emplace_back(p.x, p.y);
      const std::size_t n = points.size();

      auto ours = [&] { return runOurs(points, harley::SwapCriterion::MaxMin); };
      auto cgal = [&] { return runCgal(cgalPoints); };

      // Memory first, while the parent's heap is still small; then the timings.
      double oursMiB = -1.0, cgalMiB = -1.0;
      if (memory) {
        oursMiB = peakMiBInChild(ours, nullptr);
        cgalMiB = peakMiBInChild(cgal, nullptr);
      }
      const auto [o, c] = bestOfAlternating(reps, ours, cgal);

      std::printf("%-9s %8zu %10.4f %10.4f %7.2f %9.1f %9.1f %7.2f %10zu %10zu\n", d.name, n, o.seconds,
                  c.seconds, o.seconds / c.seconds, oursMiB, cgalMiB, memory ? oursMiB / cgalMiB : 0.0,
                  o.cells, c.cells);
      std::fflush(stdout);
      if (o.cells != c.cells)
        warnings.push_back(std::string("WARNING: ") + d.name + " n=" + std::to_string(n) + ": ours has " +
                           std::to_string(o.cells) + " cells, CGAL " + std::to_string(c.cells));

      if (minmax && std::strcmp(d.name, "uniform") == 0) {
        const Run m = bestOf(reps, [&] { return runOurs(points, harley::SwapCriterion::MinMax); });
        char line[200];
        std::snprintf(line, sizeof line, "MinMax uniform n=%zu: ours %.4f s (%.2fx our MaxMin), %zu cells", n,
                      m.seconds, m.seconds / o.seconds, m.cells);
        minmaxLines.push_back(line);
      }
    }
  }
  std::printf("\n");
  for (const std::string& l : minmaxLines) std::printf("%s\n", l.c_str());
  for (const std::string& w : warnings) std::printf("%s\n", w.c_str());
  if (warnings.empty()) std::printf("cell counts: ours == CGAL everywhere\n");
  return warnings.empty() ? 0 : 1;
}
