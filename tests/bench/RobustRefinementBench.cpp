// Refinement on hard shapes (issue 10): the MinMax/MaxMin speed ratio of our refineDomain, and termination
// and cell economy against CGAL's Delaunay_mesher_2, on spiky star polygons, the three-element NLR 7301
// airfoil of examples/case3.input, fractal coastlines, rings of holes, the slit and the unit square. Not a
// CTest test; run by hand, results go to docs/performance.md ("Refinement on hard shapes (issue 10)").
//
//   harley_bench_robust_refinement [--quick] [--reps K] [--only SUBSTRING] [--input case3.input]
//                                  [--timeout S] [--cgal-timeout S] [--mem-gb G] [--part 1|2]
//                                  [--straight-boundary]   (ours with every curve straight: a comparison)
//
// Part 1, MinMax against MaxMin: refineDomain with each criterion, (a) aspect-ratio target 1.5 and
// (b) minimum-angle target 20.7 degrees, maxCells 200000 both, default boundary. The domain is triangulated
// with the run's criterion (as `harley -minmax` does) before the clock starts; the clock covers refineDomain
// only. Best of K by wall time (of up to 15 for runs under 50 ms), the two criteria interleaved run by run.
// Issue 10's target: MinMax time / MaxMin time
// <= 3 on every input. The "per cell" column is the ratio of seconds per cell made, which tells a slower
// step from a refinement that makes more cells.
//
// Part 2, termination and economy: ours (MaxMin, minimum angle 20.7, maxCells 5e6, default boundary) against
// CGAL's Delaunay_mesher_2 over an Epick Constrained_Delaunay_triangulation_2 with
// Delaunay_mesh_size_criteria_2(B = 0.125, S = 0): B bounds the squared sine of the smallest angle, so 0.125
// is 20.7 degrees, and no size bound. CGAL's clock covers the mesher's construction, init (its initial scan)
// and the refinement steps; its CDT is built before. CGAL may never finish next to tiny input angles: each
// run is cut off at its time limit and reported as not finished, with the vertices it had made by then.
//
// Every run is a forked child of this process with a time limit and an address-space limit, so a crash, a
// hang or an allocation failure of either engine is reported, not fatal. A child reports its result, and its
// progress while it runs, through a shared anonymous mapping. Cell counts and angles are computed from the
// final meshes with one formula (minAngleDegrees), ours over its cells, CGAL's over its in-domain faces.
// Ours is checked with Mesh::isValid after every run (outside the clock).
//
// Defaults: K = 3, ours cut off at 60 s (the child's whole life: triangulation, refinement, checks), CGAL at
// 30 s, 6 GB of address space per child; about two to three minutes on two cores. --quick: K = 1, no
// 10^4-gon and no coastlines above level 8, ours cut off at 20 s and CGAL at 10 s; a quarter of a minute.

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <new>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "domain/CurveValidation.h"
#include "domain/DomainTriangulation.h"
#include "io/PointFile.h"
#include "quality/CellQuality.h"
#include "refine/Refinement.h"
#include "support/Shapes.h"

#ifndef HARLEY_EXAMPLES_DIR
#define HARLEY_EXAMPLES_DIR "examples"
#endif

namespace {

using Clock = std::chrono::steady_clock;
using Curve = std::vector<harley::Point2>;

constexpr double kAngle = 20.7;  // degrees; CGAL's B = 0.125 = sin^2(20.7 degrees)
constexpr double kAspect = 1.5;  // issue 10's aspect-ratio target
constexpr std::size_t kPart1Cells = 200000;
constexpr std::size_t kPart2Cells = 5000000;
// A cell is counted as under the angle when it is under by more than this (cells refined to the target sit
// a few ulps below it).
constexpr double kAngleSlack = 1e-9;
constexpr double kTinyRun = 0.02;  // seconds: a MinMax/MaxMin ratio of runs this short is reported apart

// ---- the shapes ----

struct Shape {
  std::string name;
  std::vector<Curve> curves;  // validated; the outer curve last
  std::vector<bool> ccw;
  std::vector<harley::Point2> holeSeeds;  // a point inside each inner curve, for CGAL
  std::size_t points = 0;
  double smallestCorner = 180.0;  // the domain's smallest corner angle, degrees
  std::size_t sharpCorners = 0;   // corners of the domain under kAngle
};

/// A point strictly inside a simple polygon: the middle of a chord between two of its vertices.
harley::Point2 pointInside(const Curve& poly) {
  const std::size_t n = poly.size();
  for (std::size_t gap = n / 2; gap >= 2; --gap)
    for (std::size_t i = 0; i < n; ++i) {
      const harley::Point2& a = poly[i];
      const harley::Point2& b = poly[(i + gap) % n];
      const harley::Point2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
      if (harley::pointInPolygon(mid, poly)) return mid;
    }
  throw std::runtime_error("found no point inside a hole");
}

/// The smallest angle of the domain at a curve vertex (the domain's side of the corner, so reflex corners
/// count as over 180).
double smallestDomainCorner(const std::vector<Curve>& curves, const std::vector<bool>& ccw,
                            std::size_t& sharp) {
  double best = 360.0;
  sharp = 0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const Curve& c = curves[k];
    const bool outer = k + 1 == curves.size();
    const bool domainOnLeft = ccw[k] == outer;
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n; ++i) {
      const harley::Point2& a = c[(i + n - 1) % n];
      const harley::Point2& b = c[i];
      const harley::Point2& d = c[(i + 1) % n];
      const double ux = d.x - b.x, uy = d.y - b.y;  // towards the next point
      const double vx = a.x - b.x, vy = a.y - b.y;  // towards the previous one
      double t = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy) * 180.0 / std::numbers::pi;
      if (t < 0) t += 360.0;  // counter-clockwise from the next segment to the previous: the left side
      const double corner = domainOnLeft ? t : 360.0 - t;
      best = std::min(best, corner);
      if (corner < kAngle) ++sharp;
    }
  }
  return best;
}

Shape fromCurves(std::string name, const harley::PointInput& input) {
  const std::vector<harley::CurveSummary> summaries = harley::validateCurves(input);
  Shape s;
  s.name = std::move(name);
  for (const harley::CurveSummary& c : summaries) {
    s.curves.push_back(c.points);
    s.ccw.push_back(c.counterClockwise);
    s.points += c.points.size();
  }
  for (std::size_t k = 0; k + 1 < s.curves.size(); ++k) s.holeSeeds.push_back(pointInside(s.curves[k]));
  s.smallestCorner = smallestDomainCorner(s.curves, s.ccw, s.sharpCorners);
  return s;
}

Shape fromTestShape(std::string name, const harley::test::Shape& shape) {
  return fromCurves(std::move(name), harley::test::toPointInput(shape));
}

std::vector<Shape> makeShapes(bool quick, const std::string& airfoilPath, const std::string& only) {
  struct Maker {
    std::string name;
    bool inQuick;
    std::function<Shape()> make;
  };
  using harley::test::coastline;
  using harley::test::nestedHoles;
  using harley::test::slitDomain;
  using harley::test::spikyPolygon;
  const std::vector<Maker> makers = {
      {"spiky n=1000", true, [] { return fromTestShape("spiky n=1000", spikyPolygon(1000, 1)); }},
      {"spiky n=10^4", false, [] { return fromTestShape("spiky n=10^4", spikyPolygon(10000, 1)); }},
      {"NLR 7301 (case3)", true,
       [&] { return fromCurves("NLR 7301 (case3)", harley::readPointFile(airfoilPath)); }},
      {"coastline L8", true, [] { return fromTestShape("coastline L8", coastline(8, 1)); }},
      {"coastline L9", false, [] { return fromTestShape("coastline L9", coastline(9, 1)); }},
      {"coastline L10", false, [] { return fromTestShape("coastline L10", coastline(10, 1)); }},
      {"nested holes", true, [] { return fromTestShape("nested holes", nestedHoles(3)); }},
      {"slit", true, [] { return fromTestShape("slit", slitDomain()); }},
      {"unit square", true,
       [] {
         harley::test::Shape s;
         s.name = "square";
         s.curves = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
         return fromTestShape("unit square", s);
       }},
  };
  std::vector<Shape> shapes;
  for (const Maker& m : makers) {
    if (quick && !m.inQuick) continue;
    if (!only.empty() && m.name.find(only) == std::string::npos) continue;
    shapes.push_back(m.make());
  }
  return shapes;
}

// ---- one run, in a child ----

/// Plain data, written by the child into the shared mapping.
struct Outcome {
  enum Kind : int { NotRun, Finished, TimedOut, Crashed, Threw };
  int kind = NotRun;
  int signal = 0;
  double seconds = 0.0;     // wall clock (steady_clock) of the timed part
  double cpuSeconds = 0.0;  // the child's CPU time over the same part (the machine may be shared)
  std::size_t initialCells = 0;
  std::size_t cells = 0;
  std::size_t under = 0;  // cells under kAngle
  double minAngle = 0.0;
  double worst = 0.0;  // ours: the report's worst measure
  bool valid = true;
  bool targetReached = false;
  bool stoppedByItself = false;
  std::size_t cellsLeftBad = 0;
  std::uint64_t progress = 0;  // on a time-out: what the child had made (ours: cells; CGAL: vertices)
  char stop[200] = {};
  char message[256] = {};
};

struct SharedBlock {
  Outcome outcome;
  std::atomic<std::uint64_t> progress{0};
  std::atomic<int> written{0};
};

void setText(char* to, std::size_t size, const std::string& text) {
  std::snprintf(to, size, "%s", text.c_str());
}

double memoryLimitGb = 6.0;

/// Runs `body` in a forked child, killed after `limitSeconds`. `body` gets the shared progress counter.
Outcome inChild(double limitSeconds, const std::function<Outcome(std::atomic<std::uint64_t>&)>& body) {
  void* map = mmap(nullptr, sizeof(SharedBlock), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (map == MAP_FAILED) {
    Outcome o;
    o.kind = Outcome::Threw;
    setText(o.message, sizeof o.message, "mmap failed");
    return o;
  }
  SharedBlock* block = new (map) SharedBlock();
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t child = fork();
  if (child == 0) {
    if (memoryLimitGb > 0) {
      const rlim_t bytes = static_cast<rlim_t>(memoryLimitGb * 1024.0 * 1024.0 * 1024.0);
      rlimit lim{bytes, bytes};
      setrlimit(RLIMIT_AS, &lim);
    }
    Outcome o;
    try {
      o = body(block->progress);
      o.kind = Outcome::Finished;
    } catch (const std::bad_alloc&) {
      o.kind = Outcome::Threw;
      setText(o.message, sizeof o.message,
              "out of memory (the child's limit is " + std::to_string(memoryLimitGb) + " GB)");
    } catch (const std::exception& e) {
      o.kind = Outcome::Threw;
      setText(o.message, sizeof o.message, e.what());
    }
    block->outcome = o;
    block->written.store(1, std::memory_order_release);
    _exit(0);
  }
  Outcome result;
  if (child < 0) {
    result.kind = Outcome::Threw;
    setText(result.message, sizeof result.message, "fork failed");
    munmap(map, sizeof(SharedBlock));
    return result;
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(limitSeconds);
  int status = 0;
  bool killed = false;
  for (;;) {
    const pid_t w = waitpid(child, &status, WNOHANG);
    if (w == child) break;
    if (Clock::now() > deadline) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      killed = true;
      break;
    }
    const timespec nap{0, 2000000};  // 2 ms
    nanosleep(&nap, nullptr);
  }
  if (killed) {
    result.kind = Outcome::TimedOut;
    result.seconds = limitSeconds;
    result.progress = block->progress.load();
  } else if (block->written.load(std::memory_order_acquire) == 1) {
    result = block->outcome;
  } else {
    result.kind = Outcome::Crashed;
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    result.progress = block->progress.load();
  }
  block->~SharedBlock();
  munmap(map, sizeof(SharedBlock));
  return result;
}

/// This process's CPU time, seconds.
double cpuNow() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

bool good(const Outcome& o) { return o.kind == Outcome::Finished && o.valid; }

/// The refinement's progress, into the shared counter (refineDomain reports every 2048 cells).
class CellCounter : public harley::ProgressObserver {
 public:
  explicit CellCounter(std::atomic<std::uint64_t>& to) : to_(to) {}
  void progress(std::string_view, std::size_t done, std::size_t) override {
    to_.store(done, std::memory_order_relaxed);
  }

 private:
  std::atomic<std::uint64_t>& to_;
};

struct OursRun {
  harley::SwapCriterion criterion = harley::SwapCriterion::MaxMin;
  harley::ShapeMeasure measure = harley::ShapeMeasure::MinAngle;
  double target = kAngle;
  std::size_t maxCells = kPart1Cells;
};

bool straightBoundary = false;  // --straight-boundary: ours keeps every curve's polygon (not the default)

Outcome runOurs(const Shape& s, const OursRun& run, std::atomic<std::uint64_t>& progress) {
  harley::DomainOptions dopt;
  dopt.criterion = run.criterion;
  harley::Domain domain = harley::triangulateDomain(s.curves, s.ccw, {}, dopt);
  CellCounter counter(progress);
  harley::RefinementOptions ropt;
  ropt.criterion = run.criterion;
  ropt.measure = run.measure;
  ropt.target = run.target;
  ropt.maxCells = run.maxCells;
  ropt.observer = &counter;
  ropt.straightBoundary = straightBoundary;
  Outcome o;
  o.initialCells = domain.mesh.cellCount();
  const double cpuStart = cpuNow();
  const auto start = Clock::now();
  const harley::RefinementReport report = harley::refineDomain(domain, ropt);
  o.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  o.cpuSeconds = cpuNow() - cpuStart;
  o.worst = report.worst;
  o.targetReached = report.targetReached;
  o.cellsLeftBad = report.cellsLeftBad;
  o.stoppedByItself = report.stopReason != "maximum number of cells reached";
  setText(o.stop, sizeof o.stop, report.stopReason);
  const std::vector<double> angles = harley::cellMeasure(domain.mesh, harley::CellMeasure::MinAngle);
  o.cells = angles.size();
  o.minAngle = angles.empty() ? 0.0 : *std::min_element(angles.begin(), angles.end());
  for (double a : angles)
    if (a < kAngle - kAngleSlack) ++o.under;
  std::string why;
  o.valid = domain.mesh.isValid(&why);
  if (!o.valid) setText(o.message, sizeof o.message, why);
  return o;
}

// ---- CGAL ----

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    Kernel, CGAL::Triangulation_data_structure_2<CGAL::Delaunay_mesh_vertex_base_2<Kernel>,
                                                 CGAL::Delaunay_mesh_face_base_2<Kernel>>>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Mesher = CGAL::Delaunay_mesher_2<Cdt, Criteria>;

Outcome runCgal(const Shape& s, std::atomic<std::uint64_t>& progress) {
  Cdt cdt;
  for (const Curve& c : s.curves) {
    std::vector<Cdt::Vertex_handle> vs;
    vs.reserve(c.size());
    for (const harley::Point2& p : c) vs.push_back(cdt.insert(Kernel::Point_2(p.x, p.y)));
    for (std::size_t i = 0; i < vs.size(); ++i) cdt.insert_constraint(vs[i], vs[(i + 1) % vs.size()]);
  }
  std::vector<Kernel::Point_2> seeds;
  for (const harley::Point2& p : s.holeSeeds) seeds.emplace_back(p.x, p.y);
  Outcome o;
  const double cpuStart = cpuNow();
  const auto start = Clock::now();
  Mesher mesher(cdt, Criteria(0.125, 0.0));
  mesher.set_seeds(seeds.begin(), seeds.end(), false);  // the components holding a seed are not meshed
  mesher.init();  // marks the domain from the seeds, as refine_mesh does first
  std::uint64_t steps = 0;
  // The same steps refine_mesh takes, one at a time, so the vertex count can be published as it goes.
  while (mesher.try_one_step_refine_mesh())
    if ((++steps & 1023u) == 0) progress.store(cdt.number_of_vertices(), std::memory_order_relaxed);
  o.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  o.cpuSeconds = cpuNow() - cpuStart;
  o.stoppedByItself = true;
  double minAngle = 180.0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    ++o.cells;
    const Kernel::Point_2& a = f->vertex(0)->point();
    const Kernel::Point_2& b = f->vertex(1)->point();
    const Kernel::Point_2& c = f->vertex(2)->point();
    const double m = harley::minAngleDegrees({a.x(), a.y()}, {b.x(), b.y()}, {c.x(), c.y()});
    minAngle = std::min(minAngle, m);
    if (m < kAngle - kAngleSlack) ++o.under;
  }
  o.minAngle = minAngle;
  return o;
}

// ---- repetitions ----

// Best of K by wall time; a run shorter than kShortRun is repeated up to kMaxReps times (a few milliseconds
// on a shared machine are mostly noise); a run longer than its long-run bound is not repeated.
constexpr double kShortRun = 0.05;
constexpr int kMaxReps = 15;

/// Folds run `k` (from 0) into `top`; returns whether to stop repeating.
bool fold(Outcome& top, const Outcome& o, int k, int reps, double longRun) {
  if (!good(o)) {
    top = o;
    return true;
  }
  if (top.kind == Outcome::NotRun || o.seconds < top.seconds) top = o;
  if (o.seconds > longRun) return true;
  return k + 1 >= std::max(reps, kMaxReps) || (k + 1 >= reps && top.seconds >= kShortRun);
}

template <class Run>
Outcome best(int reps, double longRun, Run run) {
  Outcome top;
  for (int k = 0;; ++k)
    if (fold(top, run(), k, reps, longRun)) return top;
}

// ---- printing ----

std::string failure(const Outcome& o, const char* unitSoFar) {
  char b[512];
  switch (o.kind) {
    case Outcome::TimedOut:
      std::snprintf(b, sizeof b, "did not finish in %.0f s (%llu %s so far)", o.seconds,
                    static_cast<unsigned long long>(o.progress), unitSoFar);
      return b;
    case Outcome::Crashed:
      std::snprintf(b, sizeof b, "CRASHED: signal %d (%s) after %llu %s", o.signal, strsignal(o.signal),
                    static_cast<unsigned long long>(o.progress), unitSoFar);
      return b;
    case Outcome::Threw:
      std::snprintf(b, sizeof b, "THREW: %s", o.message);
      return b;
    case Outcome::NotRun:
      return "not run";
    default:
      break;
  }
  if (!o.valid) {
    std::snprintf(b, sizeof b, "INVALID MESH: %s", o.message);
    return b;
  }
  return "";
}

/// "target", "cell limit", or "gave up, N bad left", and the worst cell's measure at the end.
std::string stopWord(const Outcome& o) {
  char worst[48];
  std::snprintf(worst, sizeof worst, " (worst %.3g)", o.worst);
  if (o.targetReached) return std::string("target") + worst;
  if (!o.stoppedByItself) return std::string("cell limit") + worst;
  return "gave up, " + std::to_string(o.cellsLeftBad) + " bad left" + worst;
}

double cellsPerSecond(const Outcome& o) { return o.seconds > 0 ? double(o.cells) / o.seconds : 0.0; }

double cpuSecondsOfChildren() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_stime.tv_usec);
}

void usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s [--quick] [--reps K] [--only SUBSTRING] [--input FILE] [--timeout S]\n"
               "          [--cgal-timeout S] [--mem-gb G] [--part 1|2]\n"
               "          [--straight-boundary]\n",
               argv0);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int reps = 3;
  double timeout = 60.0;      // one run of ours (with its triangulation and checks)
  double cgalTimeout = 30.0;  // one run of CGAL
  int part = 0;               // 0: both
  std::string only;
  std::string airfoilPath = std::string(HARLEY_EXAMPLES_DIR) + "/case3.input";
  std::optional<int> repsGiven;
  std::optional<double> timeoutGiven, cgalTimeoutGiven;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const bool more = k + 1 < argc;
    if (a == "--quick") {
      quick = true;
    } else if (a == "--reps" && more) {
      repsGiven = std::max(1, std::atoi(argv[++k]));
    } else if (a == "--timeout" && more) {
      timeoutGiven = std::atof(argv[++k]);
    } else if (a == "--cgal-timeout" && more) {
      cgalTimeoutGiven = std::atof(argv[++k]);
    } else if (a == "--mem-gb" && more) {
      memoryLimitGb = std::atof(argv[++k]);
    } else if (a == "--only" && more) {
      only = argv[++k];
    } else if (a == "--input" && more) {
      airfoilPath = argv[++k];
    } else if (a == "--straight-boundary") {
      straightBoundary = true;
    } else if (a == "--part" && more) {
      part = std::atoi(argv[++k]);
    } else {
      usage(argv[0]);
      return 2;
    }
  }
  if (quick) {
    reps = 1;
    timeout = 20.0;
    cgalTimeout = 10.0;
  }
  reps = repsGiven.value_or(reps);
  timeout = timeoutGiven.value_or(timeout);
  cgalTimeout = cgalTimeoutGiven.value_or(cgalTimeout);

#ifndef NDEBUG
  std::printf("WARNING: built without NDEBUG (not a Release build): the timings mean little.\n");
#endif
  std::vector<Shape> shapes;
  try {
    shapes = makeShapes(quick, airfoilPath, only);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "building the shapes: %s\n", e.what());
    return 1;
  }
  const auto benchStart = Clock::now();
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    std::printf("load average at start: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  std::printf(
      "best of %d; every run in a forked child (ours cut off at %.0f s, CGAL at %.0f s, %.1f GB each)\n\n",
      reps, timeout, cgalTimeout, memoryLimitGb);
  if (straightBoundary)
    std::printf("ours with --straight-boundary (every curve kept straight), not the default\n\n");
  std::printf(
      "| shape | curves | points | smallest domain corner (degrees) | corners < 20.7 "
      "|\n|---|---:|---:|---:|---:|\n");
  for (const Shape& s : shapes)
    std::printf("| %s | %zu | %zu | %.3g | %zu |\n", s.name.c_str(), s.curves.size(), s.points,
                s.smallestCorner, s.sharpCorners);

  std::vector<std::string> problems, notes;

  // ---- part 1: MinMax against MaxMin ----
  if (part == 0 || part == 1) {
    std::printf("\n### MinMax against MaxMin refinement (maxCells %zu, %s boundary; refineDomain only)\n\n",
                kPart1Cells, straightBoundary ? "straight" : "default");
    std::printf(
        "| shape | target | MaxMin cells | MaxMin s (CPU s) | MaxMin cells/s | MaxMin stop | MinMax cells | "
        "MinMax s (CPU s) | MinMax cells/s | MinMax stop | MinMax/MaxMin time (CPU) | per cell |\n");
    std::printf("|---|---|---:|---:|---:|---|---:|---:|---:|---|---:|---:|\n");
    double worstRatio = 0.0, worstTinyRatio = 0.0;
    std::string worstWhere, worstTinyWhere;
    for (const Shape& s : shapes) {
      for (const auto measure : {harley::ShapeMeasure::AspectRatio, harley::ShapeMeasure::MinAngle}) {
        const bool ar = measure == harley::ShapeMeasure::AspectRatio;
        const std::string targetName = ar ? "aspect 1.5" : "angle 20.7";
        OursRun maxmin{harley::SwapCriterion::MaxMin, measure, ar ? kAspect : kAngle, kPart1Cells};
        OursRun minmax = maxmin;
        minmax.criterion = harley::SwapCriterion::MinMax;
        // Interleaved: run k of MaxMin, then run k of MinMax, so a change of load hits both.
        Outcome bestMax, bestMin;
        bool maxDone = false, minDone = false;
        for (int k = 0; !(maxDone && minDone); ++k) {
          for (int which = 0; which < 2; ++which) {
            bool& done = which == 0 ? maxDone : minDone;
            if (done) continue;
            const OursRun& run = which == 0 ? maxmin : minmax;
            done = fold(which == 0 ? bestMax : bestMin,
                        inChild(timeout, [&](std::atomic<std::uint64_t>& p) { return runOurs(s, run, p); }),
                        k, reps, 10.0);
          }
        }
        std::string cols[2];
        for (int which = 0; which < 2; ++which) {
          const Outcome& o = which == 0 ? bestMax : bestMin;
          char b[400];
          if (good(o)) {
            std::snprintf(b, sizeof b, "%zu | %.4f (%.4f) | %.3g | %s", o.cells, o.seconds, o.cpuSeconds,
                          cellsPerSecond(o), stopWord(o).c_str());
            if (o.stoppedByItself && !o.targetReached && o.cellsLeftBad == 0)
              problems.push_back(s.name + ", " + (which == 0 ? "MaxMin" : "MinMax") + ", " + targetName +
                                 ", maxCells 200000: stopped short of the target (worst " +
                                 std::to_string(o.worst) + ") with no cell left bad: \"" + o.stop + "\"");
          } else {
            std::snprintf(b, sizeof b, "%s | | | ", failure(o, "cells").c_str());
            problems.push_back(s.name + ", " + (which == 0 ? "MaxMin" : "MinMax") + ", " + targetName +
                               ", maxCells 200000: " + failure(o, "cells"));
          }
          cols[which] = b;
        }
        char ratio[64] = "";
        char perCell[64] = "";
        double r = 0.0;
        if (good(bestMax) && good(bestMin)) {
          r = bestMin.seconds / bestMax.seconds;
          const double rc = bestMax.cpuSeconds > 0 ? bestMin.cpuSeconds / bestMax.cpuSeconds : 0.0;
          std::snprintf(ratio, sizeof ratio, "%.2f (%.2f)%s", r, rc, r > 3.0 ? " (OVER 3)" : "");
          std::snprintf(perCell, sizeof perCell, "%.2f", cellsPerSecond(bestMax) / cellsPerSecond(bestMin));
        } else if (good(bestMax) && bestMin.kind == Outcome::TimedOut) {
          r = bestMin.seconds / bestMax.seconds;
          std::snprintf(ratio, sizeof ratio, "> %.0f (OVER 3)", r);
        }
        // Runs of a few milliseconds (no refinement to speak of) are judged apart: their ratio is noise.
        const bool tiny = good(bestMin) && bestMin.seconds < kTinyRun;
        double& worst = tiny ? worstTinyRatio : worstRatio;
        std::string& where = tiny ? worstTinyWhere : worstWhere;
        if (r > worst) {
          worst = r;
          where = s.name + ", " + targetName;
        }
        if (r > 3.0)
          (tiny ? notes : problems)
              .push_back(s.name + ", " + targetName + ", maxCells 200000: MinMax/MaxMin time " + ratio +
                         (tiny ? ", in a run of under 20 ms" : ""));
        std::printf("| %s | %s | %s | %s | %s | %s |\n", s.name.c_str(), targetName.c_str(), cols[0].c_str(),
                    cols[1].c_str(), ratio, perCell);
        std::fflush(stdout);
      }
    }
    std::printf(
        "\nMinMax no slower than 3x MaxMin on every input: %s (largest ratio %.2f: %s; in runs of MinMax "
        "under "
        "20 ms, %.2f: %s)\n",
        worstRatio <= 3.0 ? "MET" : "NOT MET", worstRatio, worstWhere.c_str(), worstTinyRatio,
        worstTinyWhere.c_str());
  }

  // ---- part 2: termination and economy against CGAL ----
  if (part == 0 || part == 2) {
    std::printf(
        "\n### Termination and cells for a 20.7-degree minimum angle: ours (MaxMin, maxCells 5e6, %s "
        "boundary) against CGAL (B = 0.125, no size bound)\n\n",
        straightBoundary ? "straight" : "default");
    std::printf(
        "| shape | ours cells | ours s (CPU s) | ours stopped by itself | ours < 20.7 | ours min angle | "
        "CGAL cells | CGAL s (CPU s) | CGAL finished | CGAL < 20.7 | CGAL min angle | ours/CGAL cells |\n");
    std::printf("|---|---:|---:|---|---:|---:|---:|---:|---|---:|---:|---:|\n");
    for (const Shape& s : shapes) {
      const OursRun run{harley::SwapCriterion::MaxMin, harley::ShapeMeasure::MinAngle, kAngle, kPart2Cells};
      const Outcome ours = best(reps, 10.0, [&] {
        return inChild(timeout, [&](std::atomic<std::uint64_t>& p) { return runOurs(s, run, p); });
      });
      const Outcome cgal = best(reps, 5.0, [&] {
        return inChild(cgalTimeout, [&](std::atomic<std::uint64_t>& p) { return runCgal(s, p); });
      });
      auto percent = [](const Outcome& o) {
        return o.cells ? 100.0 * double(o.under) / double(o.cells) : 0.0;
      };
      std::string left, right;
      char b[600];
      if (good(ours)) {
        std::snprintf(
            b, sizeof b, "%zu | %.3f (%.3f) | %s | %.2f%% | %.3g", ours.cells, ours.seconds, ours.cpuSeconds,
            ours.stoppedByItself ? (ours.targetReached ? "yes (target)" : "yes (gave up)") : "NO (limit)",
            percent(ours), ours.minAngle);
        if (!ours.stoppedByItself)
          problems.push_back(s.name + ", ours MaxMin angle 20.7: ran to the 5e6 limit");
      } else {
        std::snprintf(b, sizeof b, "%s | | | | ", failure(ours, "cells").c_str());
        problems.push_back(s.name + ", ours MaxMin angle 20.7 maxCells 5e6: " + failure(ours, "cells"));
      }
      left = b;
      if (good(cgal)) {
        std::snprintf(b, sizeof b, "%zu | %.3f (%.3f) | yes | %.2f%% | %.3g", cgal.cells, cgal.seconds,
                      cgal.cpuSeconds, percent(cgal), cgal.minAngle);
      } else {
        std::snprintf(b, sizeof b, "| | %s | | ", failure(cgal, "vertices").c_str());
      }
      right = b;
      char ratio[32] = "";
      if (good(ours) && good(cgal))
        std::snprintf(ratio, sizeof ratio, "%.3f", double(ours.cells) / double(cgal.cells));
      std::printf("| %s | %s | %s | %s |\n", s.name.c_str(), left.c_str(), right.c_str(), ratio);
      std::fflush(stdout);
    }
  }

  if (getloadavg(load, 3) == 3)
    std::printf("\nload average at the end: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  std::printf("wall time %.0f s, CPU time of the runs %.0f s\n",
              std::chrono::duration<double>(Clock::now() - benchStart).count(), cpuSecondsOfChildren());
  if (!notes.empty()) {
    std::printf("\nNOTES (%zu):\n", notes.size());
    for (const std::string& n : notes) std::printf("- %s\n", n.c_str());
  }
  if (problems.empty()) {
    std::printf("no problems: every run of ours finished with a valid mesh, by itself where asked\n");
    return 0;
  }
  std::printf("\nPROBLEMS (%zu):\n", problems.size());
  for (const std::string& p : problems) std::printf("- %s\n", p.c_str());
  return 1;
}
