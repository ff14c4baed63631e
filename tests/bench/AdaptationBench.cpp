// Solution-adaptive refinement speed and memory (issue 7): a 10^5-cell grid adapted to 10^6 cells by the
// density divided difference (Case 4), against Case 3 refinement of the same grid to the same cell count by
// the aspect ratio, in the same build and the same run. Not a CTest test; run by hand, results go to
// docs/performance.md ("Solution-adaptive refinement (issue 7)").
//
//   harley_bench_adaptation [--start N] [--cells N] [--reps K] [--field front|smooth|shock] [--only 3|4]
//
// Each run happens in a forked child that builds its domain from the grid (kept in the parent) and reports
// its time and memory through a pipe: the time is that of the refinement alone (Case 3: refineDomain;
// Case 4: building the input solution and adaptDomain, which includes interpolating every new vertex), best
// of K, as wall-clock time and as the child's CPU time (user + system: on a machine shared with other work
// the CPU time is the steadier figure, though other processes still share the caches); the memory is the
// child's peak resident set (VmHWM) less its resident set when the timed work began, so the grid both share
// is not counted. Both meshes are checked with Mesh::isValid after each run.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>

#include "domain/DomainFromGrid.h"
#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "solution/Adaptation.h"

namespace {

using namespace harley;
using Clock = std::chrono::steady_clock;

struct Result {
  bool ok = false;
  double seconds = 0.0;
  double cpuSeconds = 0.0;  // user + system time of the timed work
  std::size_t cellsBefore = 0, cellsAfter = 0;
  double peakMegabytes = 0.0;  // VmHWM less VmRSS at the start of the timed work
  bool valid = false;
  std::size_t walks = 0, walkSteps = 0, splits = 0;
  char stop[96] = {};
};

double statusMegabytes(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::atof(line.c_str() + std::strlen(key)) / 1024.0;
  return 0.0;
}

// User + system CPU time of this process so far.
double cpuSecondsNow() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Resets VmHWM to the current resident set (Linux: writing 5 to clear_refs).
void resetPeak() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

Result inChild(const std::function<Result()>& run) {
  int fds[2];
  Result r;
  if (pipe(fds) != 0) return r;
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    Result out;
    try {
      out = run();
    } catch (const std::exception& e) {
      std::snprintf(out.stop, sizeof out.stop, "threw: %s", e.what());
    }
    if (write(fds[1], &out, sizeof out) != sizeof out) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  if (read(fds[0], &r, sizeof r) != sizeof r) r.ok = false;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return r;
}

Conserved field(const std::string& kind, const Point2& p) {
  if (kind == "smooth") {
    const double rho = 1.0 + 0.3 * std::sin(3.0 * p.x) * std::cos(4.0 * p.y);
    return conservedFromPrimitive(rho, 1.0, 0.2, 1.0 + 0.2 * rho, kDefaultGamma);
  }
  if (kind == "shock") {  // two oblique fronts a few cells wide, as the reflected-shock channel has
    const double a = std::tanh((p.y - 1.0 + 0.55 * p.x) / 0.01),
                 b = std::tanh((p.y - 0.4 * (p.x - 1.8)) / 0.01);
    const double rho = 1.0 + 0.35 * (1.0 + a) + 0.3 * (1.0 + b);
    return conservedFromPrimitive(rho, 2.9 - 0.2 * (1.0 + a), -0.25 * (1.0 + a), rho * rho, kDefaultGamma);
  }
  const double s = std::tanh((p.x - 1.0 - 0.5 * p.y) / 0.02);
  return conservedFromPrimitive(1.35 + 0.35 * s, 2.0 - 0.3 * s, 0.1 * s, 1.0 + 0.5 * s, kDefaultGamma);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t start = 100000, cells = 1000000;
  int reps = 2;
  std::string kind = "shock";
  int only = 0;  // --only 3 or 4: one case, in this process (for perf)
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--start" && k + 1 < argc) start = std::strtoull(argv[++k], nullptr, 10);
    if (a == "--cells" && k + 1 < argc) cells = std::strtoull(argv[++k], nullptr, 10);
    if (a == "--reps" && k + 1 < argc) reps = std::atoi(argv[++k]);
    if (a == "--field" && k + 1 < argc) kind = argv[++k];
    if (a == "--only" && k + 1 < argc) only = std::atoi(argv[++k]);
  }

  // The start grid: the channel [0,4] x [0,1] refined by Case 3 to `start` cells, as a grid file holds it.
  const std::vector<Point2> outer{{0, 0}, {4, 0}, {4, 1}, {0, 1}};
  Domain made = triangulateDomain({outer}, {true}, {}, {});
  RefinementOptions r0;
  r0.maxCells = start;
  refineDomain(made, r0);
  const Grid grid = gridFromDomain(made.mesh, {made.curves[0].vertices});
  Solution solution;
  for (const Point2& p : grid.points) solution.values.push_back(field(kind, p));
  std::printf("start grid: %u cells, %zu points; target %zu cells; field %s; best of %d\n", grid.cellCount,
              grid.points.size(), cells, kind.c_str(), reps);

  const auto case3 = [&] {
    Result r;
    Domain d = domainFromGrid(grid);
    resetPeak();
    const double base = statusMegabytes("VmRSS:");
    r.cellsBefore = d.mesh.cellCount();
    RefinementOptions o;
    o.maxCells = cells;
    const auto t0 = Clock::now();
    const double c0 = cpuSecondsNow();
    const RefinementReport rep = refineDomain(d, o);
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    r.cpuSeconds = cpuSecondsNow() - c0;
    r.peakMegabytes = statusMegabytes("VmHWM:") - base;
    r.cellsAfter = d.mesh.cellCount();
    r.walks = rep.walks, r.walkSteps = rep.walkSteps, r.splits = rep.segmentSplits;
    r.valid = d.mesh.isValid();
    std::snprintf(r.stop, sizeof r.stop, "%s", rep.stopReason.c_str());
    r.ok = true;
    return r;
  };
  const auto case4 = [&] {
    Result r;
    AdaptiveDomain a = adaptiveDomainFromGrid(grid, solution);
    resetPeak();
    const double base = statusMegabytes("VmRSS:");
    r.cellsBefore = a.domain.mesh.cellCount();
    AdaptationOptions o;
    o.maxCells = cells;
    o.measure.ival = 6;
    o.measure.power = 0.5;
    const auto t0 = Clock::now();
    const double c0 = cpuSecondsNow();
    const InputSolution input(a.domain.mesh, a.values);
    const RefinementReport rep = adaptDomain(a.domain, a.values, input, o);
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    r.cpuSeconds = cpuSecondsNow() - c0;
    r.peakMegabytes = statusMegabytes("VmHWM:") - base;
    r.cellsAfter = a.domain.mesh.cellCount();
    r.walks = rep.walks, r.walkSteps = rep.walkSteps, r.splits = rep.segmentSplits;
    r.valid = a.domain.mesh.isValid() && a.values.size() == a.domain.mesh.vertexCount();
    std::snprintf(r.stop, sizeof r.stop, "%s", rep.stopReason.c_str());
    r.ok = true;
    return r;
  };

  if (only == 3 || only == 4) {
    const Result r = only == 3 ? case3() : case4();
    std::printf("case %d: %.3f s (CPU %.3f s), %zu cells, %zu walks of %.1f steps, %zu segment splits\n",
                only, r.seconds, r.cpuSeconds, r.cellsAfter, r.walks, double(r.walkSteps) / double(r.walks),
                r.splits);
    return 0;
  }
  Result best3, best4;
  double cpu3 = 0.0, cpu4 = 0.0;    // the best CPU times, each of its own run
  for (int k = 0; k < reps; ++k) {  // alternating, so both see the same load
    const Result a = inChild(case3), b = inChild(case4);
    if (a.ok && (!best3.ok || a.seconds < best3.seconds)) best3 = a;
    if (b.ok && (!best4.ok || b.seconds < best4.seconds)) best4 = b;
    if (a.ok && (cpu3 == 0.0 || a.cpuSeconds < cpu3)) cpu3 = a.cpuSeconds;
    if (b.ok && (cpu4 == 0.0 || b.cpuSeconds < cpu4)) cpu4 = b.cpuSeconds;
    if (!a.ok || !b.ok) std::printf("run %d failed: case 3 %s, case 4 %s\n", k, a.stop, b.stop);
  }
  const auto line = [](const char* name, const Result& r) {
    const double rate = double(r.cellsAfter - r.cellsBefore) / r.seconds;
    std::printf("%-28s %8zu -> %8zu cells  %7.3f s  %9.0f cells/s  peak +%7.1f MB  %s  (%s)\n", name,
                r.cellsBefore, r.cellsAfter, r.seconds, rate, r.peakMegabytes, r.valid ? "valid" : "INVALID",
                r.stop);
    return rate;
  };
  const double rate3 = line("Case 3 (aspect ratio)", best3);
  const double rate4 = line("Case 4 (density div. diff.)", best4);
  std::printf("throughput ratio Case 4 / Case 3: %.2f wall clock (target >= 0.8)\n", rate4 / rate3);
  std::printf("throughput ratio Case 4 / Case 3: %.2f CPU time (best %.3f s and %.3f s)\n",
              (double(best4.cellsAfter - best4.cellsBefore) / cpu4) /
                  (double(best3.cellsAfter - best3.cellsBefore) / cpu3),
              cpu3, cpu4);
  std::printf("peak memory ratio Case 4 / Case 3: %.2f (target < 2)\n",
              best4.peakMegabytes / best3.peakMegabytes);
  return best3.valid && best4.valid ? 0 : 1;
}
