// Refinement to a size field (issue 19): 10^6 cells with a threshold attractor on the NLR 7301 (main element
// and flap in a far-field circle of radius 10, as the case, the sizes scaled down to reach 10^6
// cells) and with a uniform size on the unit square. Prints the time to build the graded field (sampling
// the parts on the background grid and the four grading sweeps) and to refine, best of K, and the share of
// edges within [0.7, 1.4] of h at their midpoint. Not a CTest test; the figures go to docs/performance.md
// ("Size field (issue 19)"). The target: 10^6 cells in under 2 s.
//
//   harley_bench_size_field [--cells N] [--reps K] [--gmsh]
//
// --gmsh: first the case itself (sizes 0.01 and 0.5, about 20,000 cells) by ours and, in the same
// run, by Gmsh 4.8's Frontal-Delaunay and Delaunay with the same Threshold field (gmsh_size_field.py
// beside this file, through Debian's /usr/bin/python3 and python3-gmsh): cells, time, the share of edges in
// the window (each against its own field: ours graded, Gmsh's the Threshold itself), angles, and the share
// of neighbouring cells whose longest edges are within the grading ratio plus 10%. Every run of ours is
// timed with the size smoothing (refine/SizeSmoothing.h) and without it.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "domain/DomainTriangulation.h"
#include "pipeline/Refine.h"
#include "refine/SizeSmoothing.h"
#include "size/BuildSizeField.h"
#include "support/Generators.h"
#include "support/TestData.h"

namespace {

using namespace harley;
using Clock = std::chrono::steady_clock;

Domain makeDomain(const std::vector<std::vector<Point2>>& curves) {
  std::vector<bool> ccw;
  for (const auto& c : curves) ccw.push_back(test::signedArea(c) > 0);
  return triangulateDomain(curves, ccw, {}, DomainOptions{});
}

struct Run {
  double buildSeconds = 0, refineSeconds = 0;
  double buildCpu = 0, refineCpu = 0;  // this process's CPU time (the machine is shared: less load-bound)
  std::size_t cells = 0;
  double share = 0;
  // Cells sharing an edge: the share whose longest edges are within 1.2 x 1.1 (the grading plus 10%), within
  // 1.8, and the worst ratio; the cells' smallest and largest angles.
  double pairShare = 0, pairShareWide = 0, worstPair = 0;
  double smallestAngle = 180, largestAngle = 0;
};

void measureCells(const Mesh& m, Run& r) {
  std::vector<double> longest(m.triangleSlotCount(), 0);
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    double side[3];
    for (int i = 0; i < 3; ++i) {
      const Point2 a = m.point(T.v[(i + 1) % 3]), b = m.point(T.v[(i + 2) % 3]);
      side[i] = std::hypot(b.x - a.x, b.y - a.y);
    }
    longest[t] = std::max({side[0], side[1], side[2]});
    for (int i = 0; i < 3; ++i) {
      const double a = side[i], b = side[(i + 1) % 3], c = side[(i + 2) % 3];
      const double angle =
          std::acos(std::clamp((b * b + c * c - a * a) / (2 * b * c), -1.0, 1.0)) * 180 / M_PI;
      r.smallestAngle = std::min(r.smallestAngle, angle);
      r.largestAngle = std::max(r.largestAngle, angle);
    }
  }
  std::size_t pairs = 0, within = 0, wide = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    for (TriangleId u : m.triangle(t).n) {
      if (!m.isCell(u) || u < t) continue;
      const double q = std::max(longest[t], longest[u]) / std::min(longest[t], longest[u]);
      ++pairs;
      within += q <= 1.2 * 1.1;
      wide += q <= 1.8;
      r.worstPair = std::max(r.worstPair, q);
    }
  }
  r.pairShare = double(within) / double(pairs);
  r.pairShareWide = double(wide) / double(pairs);
}

double windowShare(const Mesh& m, const SizeField& field) {
  std::size_t edges = 0, in = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    for (int i = 0; i < 3; ++i) {
      if (m.isCell(T.n[i]) && T.n[i] < t) continue;
      const Point2 a = m.point(T.v[(i + 1) % 3]), b = m.point(T.v[(i + 2) % 3]);
      const double r = std::hypot(b.x - a.x, b.y - a.y) / field.sizeAt({(a.x + b.x) / 2, (a.y + b.y) / 2});
      ++edges;
      in += r >= 0.7 && r <= 1.4;
    }
  }
  return double(in) / double(edges);
}

Run runOnce(const std::vector<std::vector<Point2>>& curves, const SizeSpec& spec,
            int smoothingSweeps = kSizeSmoothingSweeps) {
  Domain d = makeDomain(curves);
  Run r;
  const std::clock_t c0 = std::clock();
  const auto t0 = Clock::now();
  const auto field = buildSizeField(spec, d);
  const auto t1 = Clock::now();
  const std::clock_t c1 = std::clock();
  pipeline::RefineRequest request;
  request.sizeField = field;
  request.sizeSmoothingSweeps = smoothingSweeps;
  pipeline::refine(d, nullptr, request);
  const auto t2 = Clock::now();
  const std::clock_t c2 = std::clock();
  r.buildCpu = double(c1 - c0) / CLOCKS_PER_SEC;
  r.refineCpu = double(c2 - c1) / CLOCKS_PER_SEC;
  r.buildSeconds = std::chrono::duration<double>(t1 - t0).count();
  r.refineSeconds = std::chrono::duration<double>(t2 - t1).count();
  r.cells = d.mesh.cellCount();
  r.share = windowShare(d.mesh, *field);
  measureCells(d.mesh, r);
  return r;
}

void printCells(const char* name, const Run& r) {
  std::printf(
      "%-44s neighbouring cells within 1.32: %.2f%%, within 1.8: %.3f%%, worst %.3f; angles %.2f to %.2f\n",
      name, 100 * r.pairShare, 100 * r.pairShareWide, r.worstPair, r.smallestAngle, r.largestAngle);
}

// Sizes scaled by f: cells grow about as 1 / f^2, so one trial run at f = 1 gives f for N cells.
template <class SpecOf>
void bench(const char* name, const std::vector<std::vector<Point2>>& curves, SpecOf specOf, double cells,
           int reps) {
  const Run trial = runOnce(curves, specOf(1.0));
  double f = std::sqrt(double(trial.cells) / cells);
  // A second step corrects for the sizes the grading and the boundary do not scale.
  const Run second = runOnce(curves, specOf(f));
  f *= std::sqrt(double(second.cells) / cells);
  for (int sweeps : {kSizeSmoothingSweeps, 0}) {
    Run best;
    best.buildSeconds = best.refineSeconds = INFINITY;
    for (int k = 0; k < reps; ++k) {
      const Run r = runOnce(curves, specOf(f), sweeps);
      if (r.buildSeconds + r.refineSeconds < best.buildSeconds + best.refineSeconds) best = r;
    }
    std::printf(
        "%-44s scale %.4f, %d smoothing sweeps: %zu cells, field %.3f s + refine %.3f s = %.3f s, %.1f%% of "
        "edges in [0.7, 1.4] h\n",
        name, f, sweeps, best.cells, best.buildSeconds, best.refineSeconds,
        best.buildSeconds + best.refineSeconds, 100 * best.share);
    std::printf("%-44s CPU of that run: field %.3f s + refine %.3f s = %.3f s\n", "", best.buildCpu,
                best.refineCpu, best.buildCpu + best.refineCpu);
    printCells("", best);
  }
}

}  // namespace

int main(int argc, char** argv) {
  double cells = 1e6;
  int reps = 3;
  bool gmsh = false;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--cells") && k + 1 < argc)
      cells = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--reps") && k + 1 < argc)
      reps = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--gmsh"))
      gmsh = true;
  }
  const auto main = test::readAirfoil("NLR7301-main.dat"), flap = test::readAirfoil("NLR7301-flap.dat");
  const std::vector<std::vector<Point2>> nlr{main, flap, test::circleCurve(0.5, 0, 10, 80)};
  const auto nlrSpec = [](double f) {
    SizeSpec s;
    for (std::size_t k : {1u, 2u})
      s.attractors.push_back({SizeAttractor::Kind::Curve, k, {}, 0.01 * f, 0.1, 0.5 * f, 2});
    return s;
  };
  if (gmsh) {
    Run best;
    best.buildSeconds = best.refineSeconds = INFINITY;
    for (int k = 0; k < reps; ++k) {
      const Run r = runOnce(nlr, nlrSpec(1.0));
      if (r.buildSeconds + r.refineSeconds < best.buildSeconds + best.refineSeconds) best = r;
    }
    std::printf(
        "ours, the issue's case (scale 1): %zu cells in %.3f s (CPU %.3f s), %.1f%% of edges in [0.7, 1.4] "
        "h\n",
        best.cells, best.buildSeconds + best.refineSeconds, best.buildCpu + best.refineCpu, 100 * best.share);
    printCells("", best);
    std::fflush(stdout);
    const std::string command = "/usr/bin/python3 '" HARLEY_BENCH_DIR "/gmsh_size_field.py' '" +
                                test::testDataPath("nlr7301/NLR7301-main.dat") + "' '" +
                                test::testDataPath("nlr7301/NLR7301-flap.dat") + "'";
    if (std::system(command.c_str()) != 0) std::printf("Gmsh's run failed: %s\n", command.c_str());
  }
  bench("NLR 7301, threshold attractor, grading 1.2", nlr, nlrSpec, cells, reps);
  const std::vector<std::vector<Point2>> square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  bench(
      "unit square, uniform --size-max", square,
      [](double f) {
        SizeSpec s;
        s.sizeMax = 0.05 * f;
        return s;
      },
      cells, reps);
  return 0;
}
