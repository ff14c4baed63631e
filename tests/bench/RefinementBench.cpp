// Steiner refinement speed and cell economy: our refineDomain against CGAL's Delaunay_mesher_2 over a
// Constrained_Delaunay_triangulation_2 (Epick), on the same domains, from one executable. Not a CTest
// test; run by hand, results go to docs/performance.md ("Steiner refinement (issue 4)").
//
//   harley_bench_refinement [--max-cells N] [--quick] [--reps K] [--timeout S] [--cgal-timeout S]
//                           [--input case3.input]
//   harley_bench_refinement --profile square|airfoil N [--reps K]   (only ours, in process: for perf)
//   harley_bench_refinement --cells N,N,... [--timeout S]   (scale: ours only, time and memory per cell)
//
// Domains: (a) the unit square; (b) the three-element airfoil of examples/case3.input (slat, NLR 7301 main
// element and flap in a far-field circle), read with readPointFile, checked with validateCurves.
//
// Criteria. CGAL's shape bound B is the bound on the SQUARED SINE of the smallest angle (its is_bad
// computes area^2 / (l_max^2 l_mid^2) and compares it with B): B = 0.125 is 20.7 degrees, and in general
// B = sin^2(angle). Its size bound S bounds the longest edge of every face. Our refinement has no size bound:
// it stops at the target or at maxCells. So:
//  1. sizes (10^5, 10^6 cells): CGAL with B = 0.125 and S calibrated to give about N cells; ours with the
//     minimum-angle measure and (i) target 20.7, maxCells N (as asked: it stops at the target, long before N
//     cells, when the target is reachable), (ii) target 0 (refine by count only: the worst angle first)
//     with maxCells N, which is what reaches N cells, (iii) target 20.7 and maxCells = CGAL's cell count,
//     (iv) target 0 and maxCells = CGAL's cell count: the same number of cells, which gives the throughput
//     ratio ours/CGAL and the minimum angle each reached;
//  2. the same minimum angle and no cell limit: ours maxCells 0, target 20.7 / 25 / 30; CGAL S = 0 and
//     B = sin^2(angle): the number of cells each makes.
// Each run: best of K (default 2) by steady_clock of the refinement only (ours: refineDomain; CGAL: the
// mesher's set_seeds + refine_mesh, which includes its initial scan), the domain's constrained triangulation
// built before the clock starts. Every run is done in a forked child of this process with a time limit, so
// a crash or a hang of either engine is reported, not fatal. The minimum angle is computed from the final
// meshes with the same formula (minAngleDegrees): ours over its cells (meshQuality), CGAL's over the faces
// in the domain; only in-domain faces are counted. Ours is checked with Mesh::isValid after every run.
//
// Scale (issue 20, --cells 1000000,10000000): ours alone by count (target 0, maxCells N) on both domains,
// once each in a forked child: wall and CPU time of refineDomain, its peak resident set's growth over the
// resident set before it (the domain's triangulation built; Linux's VmHWM reset, BenchSupport's
// PeakResident) and what is resident after it, each also in bytes per cell made.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "BenchSupport.h"
#include "domain/CurveValidation.h"
#include "domain/DomainTriangulation.h"
#include "io/PointFile.h"
#include "quality/CellQuality.h"
#include "refine/Refinement.h"

#ifndef HARLEY_EXAMPLES_DIR
#define HARLEY_EXAMPLES_DIR "examples"
#endif

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Mesher = CGAL::Delaunay_mesher_2<Cdt, Criteria>;
using CgalPoint = Kernel::Point_2;
using Clock = std::chrono::steady_clock;

constexpr double kAngle = 20.7;  // degrees: CGAL's default B = 0.125 = sin^2(20.7 degrees)
// A cell counts as below an angle when it is below by more than this: rounding puts cells at the target less
// a few ulps (our stop test compares 60 - angle with 60 - target).
constexpr double kAngleTolerance = 1e-9;

double sinSquared(double degrees) {
  const double s = std::sin(degrees * std::numbers::pi / 180.0);
  return s * s;
}

struct Case {
  std::string name;
  std::vector<std::vector<harley::Point2>> curves;  // the outer one last
  std::vector<bool> ccw;
  std::vector<harley::Point2> holeSeeds;  // one point inside each inner curve (CGAL's seeds)
  double area = 0.0;                      // of the domain
};

/// What one run reports through its pipe (plain data).
struct Result {
  enum Status : int { Ok = 0, Timeout = 1, Crashed = 2, Threw = 3, NotRun = 4 };
  int status = NotRun;
  int signal = 0;
  double seconds = 0.0;
  std::size_t cells = 0;
  double minAngle = 0.0;
  std::size_t belowAngle =
      0;  // cells whose minimum angle is below the run's angle (default kAngle), less 1e-9
  bool valid = true;
  bool targetReached = false;
  std::size_t cellsLeftBad = 0;
  double cpuSeconds = 0.0;     // the scale runs: the process's CPU time of the refinement
  double peakMegabytes = 0.0;  // the scale runs: peak resident growth during the refinement
  double heldMegabytes = 0.0;  // the scale runs: resident growth left after it (the refined mesh)
  char why[512] = {};          // isValid's description, or the exception's what()
  char stop[160] = {};         // our stop reason
};

void copyText(char* dst, std::size_t n, const std::string& s) { std::snprintf(dst, n, "%s", s.c_str()); }

/// Runs `run` in a forked child; waits at most `timeoutSeconds` for its report, then kills it.
Result runInChild(const std::function<Result()>& run, double timeoutSeconds) {
  int fds[2];
  Result r;
  if (pipe(fds) != 0) return r;
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return r;
  }
  if (pid == 0) {
    close(fds[0]);
    Result out;
    try {
      out = run();
      out.status = Result::Ok;
    } catch (const std::exception& e) {
      out.status = Result::Threw;
      copyText(out.why, sizeof out.why, e.what());
    }
    const ssize_t w = write(fds[1], &out, sizeof out);
    close(fds[1]);
    _exit(w == static_cast<ssize_t>(sizeof out) ? 0 : 1);
  }
  close(fds[1]);
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutSeconds);
  std::size_t got = 0;
  bool timedOut = false;
  while (got < sizeof r) {
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int k = poll(&p, 1, static_cast<int>(std::min(left * 1000.0 + 1.0, 1e9)));
    if (k == 0) continue;
    if (k < 0) break;
    const ssize_t n = read(fds[0], reinterpret_cast<char*>(&r) + got, sizeof r - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fds[0]);
  if (timedOut) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (timedOut) {
    Result t;
    t.status = Result::Timeout;
    t.seconds = timeoutSeconds;
    return t;
  }
  if (got != sizeof r) {
    Result c;
    c.status = Result::Crashed;
    c.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    return c;
  }
  return r;
}

/// Best of `reps` by time; a failure (timeout, crash, exception, invalid mesh) is returned at once.
Result bestOf(int reps, double timeoutSeconds, const std::function<Result()>& run) {
  Result best;
  best.seconds = std::numeric_limits<double>::infinity();
  for (int k = 0; k < reps; ++k) {
    const Result r = runInChild(run, timeoutSeconds);
    if (r.status != Result::Ok || !r.valid) return r;
    if (r.seconds < best.seconds) best = r;
  }
  return best;
}

// ---- ours ----

harley::Domain makeDomain(const Case& c) {
  return harley::triangulateDomain(c.curves, c.ccw, {}, harley::DomainOptions{});
}

Result runOurs(const Case& c, double target, std::size_t maxCells, double below = kAngle, bool check = true) {
  harley::Domain d = makeDomain(c);
  harley::RefinementOptions o;
  o.measure = harley::ShapeMeasure::MinAngle;
  o.target = target;
  o.maxCells = maxCells;
  const auto t0 = Clock::now();
  const harley::RefinementReport report = harley::refineDomain(d, o);
  const auto t1 = Clock::now();
  Result r;
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  copyText(r.stop, sizeof r.stop, report.stopReason);
  r.targetReached = report.targetReached;
  r.cellsLeftBad = report.cellsLeftBad;
  if (!check) {
    r.cells = d.mesh.cellCount();
    return r;
  }
  const harley::MeshQuality q = harley::meshQuality(d.mesh);
  r.cells = q.cells;
  r.minAngle = q.minAngle;
  for (double a : harley::cellMeasure(d.mesh, harley::CellMeasure::MinAngle))
    if (a < below - kAngleTolerance) ++r.belowAngle;
  std::string why;
  r.valid = d.mesh.isValid(&why);
  copyText(r.why, sizeof r.why, why);
  return r;
}

/// Ours by count to maxCells with the memory measured (the scale table).
Result runScale(const Case& c, std::size_t maxCells) {
  harley::Domain d = makeDomain(c);
  harley::RefinementOptions o;
  o.measure = harley::ShapeMeasure::MinAngle;
  o.target = 0.0;
  o.maxCells = maxCells;
  harley::bench::PeakResident peak;
  if (!peak.start())
    throw std::runtime_error("the peak resident set cannot be reset (/proc/self/clear_refs)");
  const double cpu0 = harley::bench::processCpuSeconds();
  const auto t0 = Clock::now();
  const harley::RefinementReport report = harley::refineDomain(d, o);
  const auto t1 = Clock::now();
  Result r;
  r.cpuSeconds = harley::bench::processCpuSeconds() - cpu0;
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  r.peakMegabytes = peak.growthMegabytes();
  r.heldMegabytes = peak.heldMegabytes();
  copyText(r.stop, sizeof r.stop, report.stopReason);
  const harley::MeshQuality q = harley::meshQuality(d.mesh);
  r.cells = q.cells;
  r.minAngle = q.minAngle;
  std::string why;
  r.valid = d.mesh.isValid(&why);
  copyText(r.why, sizeof r.why, why);
  return r;
}

// ---- CGAL ----

void buildCdt(const Case& c, Cdt& cdt) {
  for (const std::vector<harley::Point2>& curve : c.curves) {
    std::vector<Cdt::Vertex_handle> v;
    v.reserve(curve.size());
    for (const harley::Point2& p : curve) v.push_back(cdt.insert(CgalPoint(p.x, p.y)));
    for (std::size_t k = 0; k < v.size(); ++k) cdt.insert_constraint(v[k], v[(k + 1) % v.size()]);
  }
}

Result runCgal(const Case& c, double shapeBound, double sizeBound, double below = kAngle) {
  Cdt cdt;
  buildCdt(c, cdt);
  std::vector<CgalPoint> seeds;
  for (const harley::Point2& p : c.holeSeeds) seeds.emplace_back(p.x, p.y);
  const auto t0 = Clock::now();
  Mesher mesher(cdt, Criteria(shapeBound, sizeBound));
  mesher.set_seeds(seeds.begin(), seeds.end(), false);  // the seeds mark the regions NOT to mesh
  mesher.refine_mesh();
  const auto t1 = Clock::now();
  Result r;
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  double minAngle = 180.0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    ++r.cells;
    const CgalPoint &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &cc = f->vertex(2)->point();
    const double m = harley::minAngleDegrees({a.x(), a.y()}, {b.x(), b.y()}, {cc.x(), cc.y()});
    minAngle = std::min(minAngle, m);
    if (m < below - kAngleTolerance) ++r.belowAngle;
  }
  r.minAngle = minAngle;
  return r;
}

/// Size bound giving about `cells` cells: cells ~ k / S^2, k measured at a smaller size.
double calibrateSize(const Case& c, std::size_t cells, double timeoutSeconds) {
  // An equilateral triangle of edge s has area s^2 sqrt(3)/4; the mesher's edges average below the bound.
  double s = std::sqrt(c.area / (0.3 * 2e4));
  const Result r = runInChild([&] { return runCgal(c, 0.125, s); }, timeoutSeconds);
  if (r.status != Result::Ok || r.cells == 0) return s * std::sqrt(2e4 / double(cells));
  return s * std::sqrt(double(r.cells) / double(cells));
}

// ---- the domains ----

Case unitSquare() {
  Case c;
  c.name = "unit square";
  c.curves = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  c.ccw = {true};
  c.area = 1.0;
  return c;
}

double polygonArea(const std::vector<harley::Point2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const harley::Point2 &u = p[k], &v = p[(k + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * std::abs(a);
}

/// A point strictly inside the polygon: the middle of the first chord between two vertices about half
/// the curve apart whose middle is inside.
harley::Point2 insidePoint(const std::vector<harley::Point2>& poly) {
  const std::size_t n = poly.size();
  for (std::size_t shift = n / 2; shift >= 2; --shift)
    for (std::size_t k = 0; k < n; ++k) {
      const harley::Point2 &a = poly[k], &b = poly[(k + shift) % n];
      const harley::Point2 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
      if (harley::pointInPolygon(m, poly)) return m;
    }
  throw std::runtime_error("no inside point found for a hole seed");
}

Case airfoil(const std::string& path) {
  const harley::PointInput input = harley::readPointFile(path);
  const std::vector<harley::CurveSummary> curves = harley::validateCurves(input);
  Case c;
  c.name = "3-element airfoil";
  for (const harley::CurveSummary& s : curves) {
    c.curves.push_back(s.points);
    c.ccw.push_back(s.counterClockwise);
  }
  c.area = polygonArea(c.curves.back());
  for (std::size_t k = 0; k + 1 < c.curves.size(); ++k) {
    c.holeSeeds.push_back(insidePoint(c.curves[k]));
    c.area -= polygonArea(c.curves[k]);
  }
  return c;
}

// ---- printing ----

std::string describe(const Result& r) {
  char b[800];
  switch (r.status) {
    case Result::Timeout:
      std::snprintf(b, sizeof b, "TIMEOUT after %.0f s", r.seconds);
      return b;
    case Result::Crashed:
      std::snprintf(b, sizeof b, "CRASHED (signal %d: %s)", r.signal, strsignal(r.signal));
      return b;
    case Result::Threw:
      std::snprintf(b, sizeof b, "THREW: %s", r.why);
      return b;
    case Result::NotRun:
      return "not run";
    default:
      break;
  }
  if (!r.valid) {
    std::snprintf(b, sizeof b, "INVALID MESH: %s", r.why);
    return b;
  }
  return "ok";
}

bool ok(const Result& r) { return r.status == Result::Ok && r.valid; }

/// The scale table: every domain to every size of `sizes`, one run each.
int scaleTable(const std::vector<Case>& cases, const std::vector<std::size_t>& sizes, double timeout) {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    std::printf("load average at start: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  std::printf("ours by count (min angle, target 0), one run each in a forked child (limit %.0f s)\n\n",
              timeout);
  std::printf(
      "| domain | N | cells | wall s | CPU s | cells/s (CPU) | peak MB | peak B/cell | held MB | held B/cell "
      "| "
      "min angle | valid |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  int failures = 0;
  for (const Case& c : cases)
    for (const std::size_t n : sizes) {
      const Result r = runInChild([&] { return runScale(c, n); }, timeout);
      if (!ok(r)) {
        ++failures;
        std::printf("| %s | %zu | %s | | | | | | | | | |\n", c.name.c_str(), n, describe(r).c_str());
      } else {
        std::printf("| %s | %zu | %zu | %.2f | %.2f | %.3g | %.0f | %.1f | %.0f | %.1f | %.2f | yes |\n",
                    c.name.c_str(), n, r.cells, r.seconds, r.cpuSeconds, double(r.cells) / r.cpuSeconds,
                    r.peakMegabytes, harley::bench::bytesPer(r.peakMegabytes, r.cells), r.heldMegabytes,
                    harley::bench::bytesPer(r.heldMegabytes, r.cells), r.minAngle);
      }
      std::fflush(stdout);
    }
  if (getloadavg(load, 3) == 3)
    std::printf("\nload average at the end: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  return failures > 0 ? 1 : 0;
}

void usage(const char* argv0) {
  std::fprintf(
      stderr,
      "usage: %s [--max-cells N] [--quick] [--reps K] [--timeout S] [--cgal-timeout S] [--input FILE]\n"
      "       %s --profile square|airfoil N [--reps K] [--input FILE]\n"
      "       %s --cells N,N,... [--timeout S] [--input FILE]\n",
      argv0, argv0, argv0);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t maxCells = 1000000;
  bool quick = false;
  int reps = 2;
  double timeout = 120.0;     // ours, and CGAL's calibration and unbounded runs
  double cgalTimeout = 60.0;  // CGAL's timed size runs: beyond it the size is skipped for CGAL
  std::string inputPath = std::string(HARLEY_EXAMPLES_DIR) + "/case3.input";
  std::string profileCase;
  std::size_t profileN = 0;
  std::vector<std::size_t> scaleSizes;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--max-cells" && k + 1 < argc) {
      maxCells = std::strtoull(argv[++k], nullptr, 10);
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--reps" && k + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++k]));
    } else if (a == "--timeout" && k + 1 < argc) {
      timeout = std::atof(argv[++k]);
    } else if (a == "--cgal-timeout" && k + 1 < argc) {
      cgalTimeout = std::atof(argv[++k]);
    } else if (a == "--input" && k + 1 < argc) {
      inputPath = argv[++k];
    } else if (a == "--cells" && k + 1 < argc) {
      for (const char* p = argv[++k]; *p;) {  // N,N,...: whole numbers or 1e7-style
        char* end = nullptr;
        scaleSizes.push_back(static_cast<std::size_t>(std::strtod(p, &end)));
        p = *end == ',' ? end + 1 : end;
        if (end == p && *p) break;
      }
    } else if (a == "--profile" && k + 2 < argc) {
      profileCase = argv[++k];
      profileN = std::strtoull(argv[++k], nullptr, 10);
    } else {
      usage(argv[0]);
      return 2;
    }
  }
#ifndef NDEBUG
  std::printf("WARNING: built without NDEBUG (not a Release build): the timings mean little.\n");
#endif

  std::vector<Case> cases;
  try {
    cases.push_back(unitSquare());
    cases.push_back(airfoil(inputPath));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }

  if (!scaleSizes.empty()) return scaleTable(cases, scaleSizes, timeout);

  if (profileN > 0) {
    // Only ours, by count, in this process, without the quality and validity checks: for perf record.
    const Case& c = profileCase == "square" ? cases[0] : cases[1];
    for (int k = 0; k < reps; ++k) {
      const Result r = runOurs(c, 0.0, profileN, kAngle, false);
      std::printf("ours %s, count only, maxCells %zu: %.4f s, %zu cells\n", c.name.c_str(), profileN,
                  r.seconds, r.cells);
    }
    return 0;
  }

  std::vector<std::size_t> sizes;
  for (std::size_t s : {std::size_t(100000), std::size_t(1000000)})
    if (s <= maxCells && !(quick && s > 100000)) sizes.push_back(s);
  if (sizes.empty()) sizes.push_back(maxCells);

  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    std::printf("load average at start: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  std::printf(
      "best of %d, refinement only; each run in a forked child (limit %.0f s; CGAL size runs %.0f s)\n", reps,
      timeout, cgalTimeout);
  std::printf(
      "CGAL: Delaunay_mesher_2, Epick CDT, Delaunay_mesh_size_criteria_2(B, S); B = sin^2(min angle)\n");
  for (const Case& c : cases)
    std::printf(
        "%s: %zu curves, %zu boundary points, area %.4f, %zu hole seeds\n", c.name.c_str(), c.curves.size(),
        [&] {
          std::size_t n = 0;
          for (auto& v : c.curves) n += v.size();
          return n;
        }(),
        c.area, c.holeSeeds.size());
  std::printf("\n");

  int failures = 0;
  std::vector<std::string> failureLines;
  auto note = [&](const std::string& what, const Result& r) {
    if (ok(r)) return;
    ++failures;
    failureLines.push_back(what + ": " + describe(r));
  };

  // ---- 1. sizes ----
  std::printf("### Refinement to about N cells (min angle target %.1f degrees)\n\n", kAngle);
  std::printf(
      "| domain | N | engine / options | cells | time s | cells/s | min angle | cells < %.1f | stop |\n",
      kAngle);
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---|\n");
  struct Summary {
    std::string domain;
    std::size_t n;
    Result count, cgal, ours207, oursLike, countLike;
    bool cgalSkipped = false;
  };
  std::vector<Summary> summaries;
  for (const Case& c : cases) {
    double size = 0.0;
    std::size_t prevCells = 0;
    double prevSize = 0.0;
    bool cgalSkip = false;
    for (std::size_t n : sizes) {
      Summary s;
      s.domain = c.name;
      s.n = n;
      auto row = [&](const char* engine, const Result& r) {
        if (!ok(r)) {
          std::printf("| %s | %zu | %s | %s | | | | | |\n", c.name.c_str(), n, engine, describe(r).c_str());
        } else {
          std::printf("| %s | %zu | %s | %zu | %.3f | %.3g | %.2f | %zu | %s |\n", c.name.c_str(), n, engine,
                      r.cells, r.seconds, double(r.cells) / r.seconds, r.minAngle, r.belowAngle,
                      r.stop[0] ? r.stop : "-");
        }
        std::fflush(stdout);
      };
      // Ours by count only: the throughput.
      s.count = bestOf(reps, timeout, [&] { return runOurs(c, 0.0, n); });
      note(c.name + ", ours MinAngle target 0 maxCells " + std::to_string(n), s.count);
      row("ours, target 0 (count only), maxCells N", s.count);
      // Ours as asked: target 20.7, maxCells N.
      s.ours207 = bestOf(reps, timeout, [&] { return runOurs(c, kAngle, n); });
      note(c.name + ", ours MinAngle target 20.7 maxCells " + std::to_string(n), s.ours207);
      row("ours, target 20.7, maxCells N", s.ours207);
      // CGAL: B = 0.125 and a size bound for about n cells.
      if (cgalSkip) {
        s.cgalSkipped = true;
        std::printf(
            "| %s | %zu | CGAL B=0.125 | skipped: the smaller size took over %.0f s / 10 | | | | | |\n",
            c.name.c_str(), n, cgalTimeout);
      } else {
        size = prevCells > 0 ? prevSize * std::sqrt(double(prevCells) / double(n))
                             : calibrateSize(c, n, timeout);
        s.cgal = bestOf(reps, cgalTimeout, [&] { return runCgal(c, 0.125, size); });
        char label[120];
        std::snprintf(label, sizeof label, "CGAL B=0.125, S=%.4g", size);
        if (s.cgal.status == Result::Timeout) {
          s.cgalSkipped = true;
          std::printf("| %s | %zu | %s | skipped: over %.0f s | | | | | |\n", c.name.c_str(), n, label,
                      cgalTimeout);
        } else {
          note(c.name + ", CGAL N " + std::to_string(n), s.cgal);
          row(label, s.cgal);
        }
        if (ok(s.cgal)) {
          prevCells = s.cgal.cells;
          prevSize = size;
          if (s.cgal.seconds * 10.0 > cgalTimeout * 1.5) cgalSkip = true;
        }
      }
      // Like with like: ours with target 20.7 and CGAL's cell count as the limit.
      if (ok(s.cgal)) {
        s.oursLike = bestOf(reps, timeout, [&] { return runOurs(c, kAngle, s.cgal.cells); });
        note(c.name + ", ours MinAngle target 20.7 maxCells " + std::to_string(s.cgal.cells), s.oursLike);
        row("ours, target 20.7, maxCells = CGAL's cells", s.oursLike);
        s.countLike = bestOf(reps, timeout, [&] { return runOurs(c, 0.0, s.cgal.cells); });
        note(c.name + ", ours MinAngle target 0 maxCells " + std::to_string(s.cgal.cells), s.countLike);
        row("ours, target 0 (count only), maxCells = CGAL's cells", s.countLike);
      }
      summaries.push_back(s);
    }
  }

  std::printf(
      "\n### Throughput at the same cell count: ours (target 0, maxCells = CGAL's cells) against CGAL (B = "
      "0.125, size bound for N)\n\n");
  std::printf(
      "| domain | N | cells | ours s | CGAL s | ours cells/s | CGAL cells/s | ours/CGAL | ours min angle | "
      "CGAL min "
      "angle | ours s at N |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  double worstRatio = std::numeric_limits<double>::infinity();
  double oursAt1e6 = 0.0;
  for (const Summary& s : summaries) {
    const double ct = ok(s.cgal) ? double(s.cgal.cells) / s.cgal.seconds : 0.0;
    const double ot = ok(s.countLike) ? double(s.countLike.cells) / s.countLike.seconds : 0.0;
    if (s.n >= 1000000 && ok(s.count)) oursAt1e6 = std::max(oursAt1e6, s.count.seconds);
    if (ot > 0 && ct > 0) {
      worstRatio = std::min(worstRatio, ot / ct);
      std::printf("| %s | %zu | %zu | %.3f | %.3f | %.3g | %.3g | %.2f | %.2f | %.2f | %.3f |\n",
                  s.domain.c_str(), s.n, s.cgal.cells, s.countLike.seconds, s.cgal.seconds, ot, ct, ot / ct,
                  s.countLike.minAngle, s.cgal.minAngle, s.count.seconds);
    } else {
      std::printf("| %s | %zu | | | %s | %.3g (at N) | | | %.2f | | %.3f |\n", s.domain.c_str(), s.n,
                  s.cgalSkipped ? "skipped" : "failed",
                  ok(s.count) ? double(s.count.cells) / s.count.seconds : 0.0, s.count.minAngle,
                  s.count.seconds);
    }
  }

  // ---- 2. the same minimum angle, no cell limit ----
  std::printf("\n### Same minimum angle, no cell limit: cells made\n\n");
  std::printf(
      "| domain | angle | B = sin^2 | ours cells | ours s | ours min angle | ours cells < angle | ours stop "
      "| "
      "CGAL cells | CGAL s | CGAL min angle | CGAL cells < angle | ours/CGAL cells |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|\n");
  bool fewerEverywhere = true;
  for (const Case& c : cases) {
    for (double angle : {kAngle, 25.0, 30.0}) {
      const double b = angle == kAngle ? 0.125 : sinSquared(angle);
      const Result o = bestOf(reps, timeout, [&] { return runOurs(c, angle, 0, angle); });
      note(c.name + ", ours MinAngle target " + std::to_string(angle) + " maxCells 0", o);
      const Result g = bestOf(reps, timeout, [&] { return runCgal(c, b, 0.0, angle); });
      if (g.status != Result::Ok) note(c.name + ", CGAL B " + std::to_string(b) + " S 0", g);
      std::string oc = ok(o) ? std::to_string(o.cells) : describe(o);
      std::string gc = ok(g) ? std::to_string(g.cells) : describe(g);
      char ratio[32] = "";
      if (ok(o) && ok(g)) {
        std::snprintf(ratio, sizeof ratio, "%.3f", double(o.cells) / double(g.cells));
        if (o.cells > g.cells) fewerEverywhere = false;
      } else {
        fewerEverywhere = false;
      }
      std::printf("| %s | %.1f | %.4f | %s | %.4f | %.4f | %zu | %s | %s | %.4f | %.4f | %zu | %s |\n",
                  c.name.c_str(), angle, b, oc.c_str(), o.seconds, o.minAngle, o.belowAngle, o.stop,
                  gc.c_str(), g.seconds, g.minAngle, g.belowAngle, ratio);
      std::fflush(stdout);
    }
  }

  std::printf("\n### Targets\n\n");
  if (std::isfinite(worstRatio))
    std::printf("- throughput >= 4x CGAL: %s (lowest ours/CGAL = %.2f)\n",
                worstRatio >= 4.0 ? "MET" : "NOT MET", worstRatio);
  if (oursAt1e6 > 0)
    std::printf("- 10^6 cells in under 2 s: %s (slowest %.3f s)\n", oursAt1e6 < 2.0 ? "MET" : "NOT MET",
                oursAt1e6);
  std::printf("- no more cells than CGAL for the same minimum angle: %s\n",
              fewerEverywhere ? "MET" : "NOT MET");
  if (getloadavg(load, 3) == 3)
    std::printf("\nload average at the end: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  if (failures > 0) {
    std::printf("\nFAILURES (%d):\n", failures);
    for (const std::string& l : failureLines) std::printf("- %s\n", l.c_str());
  } else {
    std::printf("\nno failures: every run of ours finished with a valid mesh\n");
  }
  return failures > 0 ? 1 : 0;
}
