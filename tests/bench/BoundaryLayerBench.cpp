// Boundary layers (issue 19) against Gmsh 4.8's BoundaryLayer field, in the same run: NACA 0012 with the
// closed trailing edge as 400 straight segments (200 cosine-spaced a side) in a far-field circle of radius
// 20, Re 6e6 and y+ 1 (first height 4.465e-6), 30 layers at 1.15, fans at the trailing edge; the outer
// region refined to a minimum angle of 25 degrees. Prints ours: cells, the time of triangulation, layers
// and refinement (wall and CPU: the machine is shared), and the layer's largest angle (max and 99th
// percentile) over its own cells and over the triangles within its thickness of the airfoil (Gmsh's
// side can only measure the latter); then runs gmsh_boundary_layer.py beside this file through Debian's
// /usr/bin/python3 with the airfoil as two splines and as the 400 segments, each in a process of its own,
// and says how each ended.
//
//   harley_bench_boundary_layer [--reps K] [--no-gmsh]
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "pipeline/BoundaryLayers.h"
#include "pipeline/Refine.h"

namespace {

using namespace harley;

std::vector<Point2> naca0012() {
  const auto t = [](double x) {
    return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                  0.1036 * x * x * x * x);
  };
  std::vector<Point2> c;
  for (int i = 200; i >= 0; --i) {
    const double x = (1 - std::cos(std::numbers::pi * i / 200)) / 2;
    c.push_back({x, t(x)});
  }
  for (int i = 1; i < 200; ++i) {
    const double x = (1 - std::cos(std::numbers::pi * i / 200)) / 2;
    c.push_back({x, -t(x)});
  }
  return c;
}

double largestAngle(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 p[3] = {a, b, c};
  double best = 0;
  for (int k = 0; k < 3; ++k) {
    const Point2 &o = p[k], &u = p[(k + 1) % 3], &v = p[(k + 2) % 3];
    const double ux = u.x - o.x, uy = u.y - o.y, vx = v.x - o.x, vy = v.y - o.y;
    const double cosine = (ux * vx + uy * vy) / std::sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy));
    best = std::max(best, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / std::numbers::pi);
  }
  return best;
}

double distanceToPolyline(const Point2& p, const std::vector<Point2>& c) {
  double best = INFINITY;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Point2 &a = c[k], &b = c[(k + 1) % c.size()];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double s = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - a.x - s * dx, p.y - a.y - s * dy));
  }
  return best;
}

struct Stats {
  double max = 0, p99 = 0;
  std::size_t count = 0;
};

Stats statsOf(std::vector<double> a) {
  Stats s;
  s.count = a.size();
  if (a.empty()) return s;
  std::sort(a.begin(), a.end());
  s.max = a.back();
  s.p99 = a[static_cast<std::size_t>(0.99 * (a.size() - 1))];
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 3;
  bool gmsh = true;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--reps") && k + 1 < argc)
      reps = std::max(1, std::atoi(argv[++k]));
    else if (!std::strcmp(argv[k], "--no-gmsh"))
      gmsh = false;
  }
  const std::vector<Point2> airfoil = naca0012();
  std::vector<Point2> far;
  for (int k = 0; k < 64; ++k)
    far.push_back(
        {0.5 + 20 * std::cos(2 * std::numbers::pi * k / 64), 20 * std::sin(2 * std::numbers::pi * k / 64)});
  pipeline::BoundaryLayerRequest request;
  request.walls = {1};
  request.yplus = pipeline::YPlusRequest{1.0, 6e6, 1.0};
  request.growth = 1.15;
  request.maxLayers = 30;
  request.maxLayersGiven = true;

  double bestWall = INFINITY, bestCpu = INFINITY, layerWall = 0, layerCpu = 0;
  Domain domain;
  pipeline::BoundaryLayerOutcome layers;
  for (int r = 0; r < reps; ++r) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    Domain d =
        triangulateDomain({airfoil, far}, {true, true}, {}, DomainOptions{});  // both counter-clockwise
    const auto w1 = std::chrono::steady_clock::now();
    const std::clock_t c1 = std::clock();
    pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, request, nullptr);
    const auto w2 = std::chrono::steady_clock::now();
    const double layersCpu = double(std::clock() - c1) / CLOCKS_PER_SEC;
    pipeline::RefineRequest refine;
    refine.options.measure = ShapeMeasure::MinAngle;
    refine.options.target = 25.0;
    refine.layerCells = out.cells;
    pipeline::refine(d, nullptr, refine);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    if (wall < bestWall) {
      bestWall = wall;
      bestCpu = cpu;
      layerWall = std::chrono::duration<double>(w2 - w1).count();
      layerCpu = layersCpu;
      domain = std::move(d);
      layers = std::move(out);
    }
  }
  const Mesh& m = domain.mesh;
  const double thickness = layers.plan.offset[30];
  std::vector<double> own, near;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    const Point2 a = m.point(T.v[0]), b = m.point(T.v[1]), c = m.point(T.v[2]);
    const double angle = largestAngle(a, b, c);
    if (layers.cells->contains(T.v[0], T.v[1], T.v[2])) own.push_back(angle);
    if (distanceToPolyline(a, airfoil) <= thickness * 1.0001 &&
        distanceToPolyline(b, airfoil) <= thickness * 1.0001 &&
        distanceToPolyline(c, airfoil) <= thickness * 1.0001)
      near.push_back(angle);
  }
  const Stats s = statsOf(own), n = statsOf(near);
  const pipeline::WallLayerSummary& w = layers.walls.front();
  std::printf("first layer height %.3e, %zu columns, %zu to %zu layers\n", layers.firstHeight, w.columns,
              w.fewestLayers, w.mostLayers);
  std::printf(
      "ours (400 segments): %zu cells in %.3f s (CPU %.3f s; layers %.3f s, CPU %.3f s), best of %d; layer "
      "%zu "
      "cells, "
      "largest angle %.1f (99th percentile %.1f); within the layer's thickness %zu triangles, %.1f (%.1f)\n",
      m.cellCount(), bestWall, bestCpu, layerWall, layerCpu, reps, s.count, s.max, s.p99, n.count, n.max,
      n.p99);
  std::fflush(stdout);
  if (!gmsh) return 0;
  for (const char* mode : {"splines", "segments"}) {
    const std::string command =
        "/usr/bin/python3 '" HARLEY_BENCH_DIR "/gmsh_boundary_layer.py' " + std::string(mode);
    const int status = std::system(command.c_str());
    if (status == -1)
      std::printf("gmsh 4.8 %s: could not start %s\n", mode, command.c_str());
    else if (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128))
      std::printf("gmsh 4.8 %s: crashed (signal %d)\n", mode,
                  WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status) - 128);
    else if (WEXITSTATUS(status) != 0)
      std::printf("gmsh 4.8 %s: failed (exit %d)\n", mode, WEXITSTATUS(status));
    std::fflush(stdout);
  }
  return 0;
}
