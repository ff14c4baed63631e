// The whole `harley -i FILE -o OUT` run on a point cloud (Case 1: reading, triangulating, the grid's
// numbering, writing) with 1 and with 2 threads, against two references on one core, measured in the same
// run (issue 20 item 5): CGAL 5.5's Delaunay_triangulation_2 range insert of the same points alone, and the
// same whole job done with CGAL as its users write it (the file read by std::ifstream >>, dt.insert of the
// range with each point's index as its vertex's info, the vertices and triangles written as text by
// std::ofstream <<, 17 digits, 1-based indices). Both ratios are printed.
//
//   harley_bench_cloud_pipeline [--n N = 1000000] [--reps K = 3] [--no-cgal] [--dir DIR = /tmp] [--phases]
//                               [--pause S = 0] [--replace]
//
// Every run writes a new file: the last run's output is removed first, outside the timing. --replace
// keeps it, so each run replaces the file the same run made in the repetition before (on this machine's
// root file system, ext4 without a journal mounted with online discard, freeing the old file's blocks
// waits for their TRIM in the rename: 20-40 ms for the 126 MB grid; docs/performance.md).
//
// --pause S: the machine left idle S seconds before every run (harley's and CGAL's alike). On the virtual
// machines this runs on, memory a process takes right after another freed some is cheap, and after a few
// seconds idle the host must back it again (docs/performance.md, "Two regimes of this machine"): the
// default measures the first regime, --pause 3 the second, for every side.
//
// --phases: the four steps of the run in this process instead (pipeline calls, as harley makes them),
// each with its wall and CPU time (getrusage of the process: every thread's) and the CPU time of the
// calling thread (CLOCK_THREAD_CPUTIME_ID), with 1 and 2 threads.
//
// The input is the file harley_bench_cli_input writes (uniform in the unit square, seed 12345, 17 digits).
// Each repetition runs harley --threads 1, harley --threads 2 and CGAL in that order, so all three meet the
// same spells of load on a shared machine; the best of K of each is printed. Every run is a child process:
// wall time by steady_clock round fork and wait, CPU time (user + system) and peak resident set from
// wait4's rusage. CGAL's child generates the points, builds its own copies, and only then starts its clock
// (wall and CPU from getrusage round dt.insert alone); its peak includes the points, harley's the file's
// text. The CGAL whole job is a forked child too (no exec: it pays no program start, harley does), timed like
// harley from fork to wait. It writes less than harley (the points and the triangles, about half the
// bytes of the grid file's points, edges and boundary). The grids written with 1 and 2 threads are
// compared: same sizes, and whether the bytes are equal.

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "io/GridFile.h"
#include "io/PointFile.h"
#include "pipeline/GridOutput.h"
#include "pipeline/Triangulate.h"
#include "support/Generators.h"
#include "util/Parallel.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel>;
using IndexedVertex = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using IndexedDelaunay = CGAL::Delaunay_triangulation_2<
    Kernel, CGAL::Triangulation_data_structure_2<IndexedVertex, CGAL::Triangulation_face_base_2<Kernel>>>;
using Clock = std::chrono::steady_clock;

struct Measure {
  double wall = 1e30, cpu = 1e30;  // seconds
  double peakMiB = 0.0;
  bool ok = true;
  void keepBest(const Measure& m) {
    wall = std::min(wall, m.wall);
    cpu = std::min(cpu, m.cpu);
    peakMiB = std::max(peakMiB, m.peakMiB);
    ok = ok && m.ok;
  }
};

double seconds(const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); }

// Waits for a child forked at `start`: wall time from the fork to its end, CPU time (user + system) and
// peak resident set from wait4's rusage, and whether it exited with 0.
Measure waitForChild(pid_t pid, Clock::time_point start) {
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  Measure m;
  m.wall = std::chrono::duration<double>(Clock::now() - start).count();
  m.cpu = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  m.peakMiB = double(usage.ru_maxrss) / 1024.0;
  m.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return m;
}

// harley as a child process, its standard output to /dev/null.
Measure runHarley(const std::string& input, const std::string& output, unsigned threads) {
  const std::string threadArg = std::to_string(threads);
  std::fflush(stdout);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout)) _exit(126);
    execl(HARLEY_PROGRAM, HARLEY_PROGRAM, "-i", input.c_str(), "-o", output.c_str(), "--threads",
          threadArg.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return waitForChild(pid, start);
}

// CGAL in a child: the points generated and copied first, then the clock round dt.insert only.
Measure runCgal(std::size_t n) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const std::vector<harley::Point2> points = harley::test::uniformPoints(n, 12345);
    std::vector<Kernel::Point_2> cgalPoints;
    cgalPoints.reserve(points.size());
    for (const harley::Point2& p : points) cgalPoints.emplace_back(p.x, p.y);
    struct rusage before {
    }, after{};
    getrusage(RUSAGE_SELF, &before);
    const auto start = Clock::now();
    Delaunay dt;
    dt.insert(cgalPoints.begin(), cgalPoints.end());
    Measure m;
    m.wall = std::chrono::duration<double>(Clock::now() - start).count();
    getrusage(RUSAGE_SELF, &after);
    m.cpu = seconds(after.ru_utime) - seconds(before.ru_utime) + seconds(after.ru_stime) -
            seconds(before.ru_stime);
    m.peakMiB = double(after.ru_maxrss) / 1024.0;
    m.ok = dt.number_of_faces() > 0;
    const ssize_t w = write(fds[1], &m, sizeof m);
    _exit(w == static_cast<ssize_t>(sizeof m) ? 0 : 1);
  }
  close(fds[1]);
  Measure m;
  m.ok = read(fds[0], &m, sizeof m) == static_cast<ssize_t>(sizeof m);
  close(fds[0]);
  waitpid(pid, nullptr, 0);
  return m;
}

// The whole job with CGAL on one core, as a CGAL user writes it: read the point file (formats.md section 1,
// a cloud: "0", the count, the pairs) with std::ifstream >>, insert the range with each point's index as
// its vertex's info, write "V T", the V points and the T triangles (1-based vertex numbers) as text.
// Returns false when the file is not a point cloud or a stream fails.
bool cgalWholeJob(const std::string& input, const std::string& output) {
  std::ifstream in(input);
  std::size_t curves = 1, count = 0;
  if (!(in >> curves >> count) || curves != 0) return false;
  std::vector<std::pair<Kernel::Point_2, std::uint32_t>> points;
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    double x = 0.0, y = 0.0;
    if (!(in >> x >> y)) return false;
    points.emplace_back(Kernel::Point_2(x, y), static_cast<std::uint32_t>(k));
  }
  IndexedDelaunay dt;
  dt.insert(points.begin(), points.end());
  std::ofstream out(output);
  out << std::setprecision(17);
  out << points.size() << ' ' << dt.number_of_faces() << '\n';
  for (const auto& [p, index] : points) out << p.x() << ' ' << p.y() << '\n';
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    out << f->vertex(0)->info() + 1 << ' ' << f->vertex(1)->info() + 1 << ' ' << f->vertex(2)->info() + 1
        << '\n';
  out.close();
  return static_cast<bool>(out) && dt.number_of_faces() > 0;
}

// The CGAL whole job in a forked child, timed as harley is: fork to wait, CPU and peak from wait4.
Measure runCgalWholeJob(const std::string& input, const std::string& output) {
  std::fflush(stdout);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) _exit(cgalWholeJob(input, output) ? 0 : 1);
  return waitForChild(pid, start);
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

double loadAverage() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

double processCpu() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

// CPU time of the calling thread alone: it runs every step's part 0 and everything between the parallel
// parts, so on an idle machine with a core per thread it is about the step's wall time (the other
// threads' parts run beside it; the column says nothing of an unbalanced part that outlasts part 0).
double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Times `step` (wall, CPU of the whole process, CPU of this thread) and prints one row.
template <class Step>
void timed(const char* name, unsigned threads, Step&& step) {
  const double cpu = processCpu(), own = threadCpu();
  const auto start = Clock::now();
  step();
  std::printf("%-22s %7u %9.3f %9.3f %11.3f\n", name, threads,
              std::chrono::duration<double>(Clock::now() - start).count(), processCpu() - cpu,
              threadCpu() - own);
}

void runPhases(const std::string& input, const std::string& output) {
  std::printf("%-22s %7s %9s %9s %11s\n", "step", "threads", "wall s", "CPU s", "main thr s");
  for (unsigned threads : {1u, 2u, 1u, 2u}) {
    harley::setThreadCount(threads);
    harley::PointInput points;
    harley::pipeline::TriangulateOutcome mesh;
    harley::pipeline::GridOutcome grid;
    timed("read", threads, [&] { points = harley::readPointFile(input); });
    timed("triangulate", threads, [&] { mesh = harley::pipeline::triangulateInput(points, {}); });
    timed("grid numbering", threads, [&] { grid = harley::pipeline::gridOf(mesh.domain); });
    timed("write", threads, [&] { harley::writeGridFile(output, grid.grid); });
  }
  harley::setThreadCount(0);
  std::remove(output.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000000;
  int reps = 3;
  bool cgal = true, phases = false;
  double pause = 0.0;
  bool replace = false;
  std::string dir = "/tmp";
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--n" && k + 1 < argc) {
      n = std::strtoull(argv[++k], nullptr, 10);
    } else if (a == "--reps" && k + 1 < argc) {
      reps = std::atoi(argv[++k]);
    } else if (a == "--no-cgal") {
      cgal = false;
    } else if (a == "--phases") {
      phases = true;
    } else if (a == "--replace") {
      replace = true;
    } else if (a == "--pause" && k + 1 < argc) {
      pause = std::atof(argv[++k]);
    } else if (a == "--dir" && k + 1 < argc) {
      dir = argv[++k];
    } else {
      std::fprintf(
          stderr, "usage: %s [--n N] [--reps K] [--no-cgal] [--dir DIR] [--phases] [--pause S] [--replace]\n",
          argv[0]);
      return 2;
    }
  }
  const std::string input = dir + "/harley-bench-cloud-" + std::to_string(n) + ".pts";
  const std::string write =
      std::string(HARLEY_CLI_INPUT_PROGRAM) + " " + input + " " + std::to_string(n) + " 12345 > /dev/null";
  if (std::system(write.c_str()) != 0) {
    std::fprintf(stderr, "could not write %s\n", input.c_str());
    return 1;
  }
  const std::string out1 = dir + "/harley-bench-cloud-1.grid", out2 = dir + "/harley-bench-cloud-2.grid";
  if (phases) {
    std::printf("n = %zu, in this process; load average %.2f at the start\n", n, loadAverage());
    runPhases(input, out1);
    std::printf("load average %.2f at the end\n", loadAverage());
    return 0;
  }
  std::printf("n = %zu, best of %d, %.1f s idle before each run, %s; load average %.2f at the start\n", n,
              reps, pause, replace ? "each output replacing the last run's" : "each output a new file",
              loadAverage());
  // Before each run, outside its timing: the last output removed (unless --replace), then the idle spell.
  const auto prepare = [&](const std::string& output) {
    if (!replace) std::remove(output.c_str());
    if (pause > 0) std::this_thread::sleep_for(std::chrono::duration<double>(pause));
  };
  const std::string outCgal = dir + "/harley-bench-cloud-cgal.txt";
  Measure one, two, reference, wholeJob;
  for (int r = 0; r < reps; ++r) {
    prepare(out1);
    one.keepBest(runHarley(input, out1, 1));
    prepare(out2);
    two.keepBest(runHarley(input, out2, 2));
    if (cgal) {
      prepare(outCgal);
      reference.keepBest(runCgal(n));
      prepare(outCgal);
      wholeJob.keepBest(runCgalWholeJob(input, outCgal));
    }
  }
  std::printf("%-26s %9s %9s %9s\n", "run", "wall s", "CPU s", "peak MiB");
  std::printf("%-26s %9.3f %9.3f %9.1f\n", "harley --threads 1", one.wall, one.cpu, one.peakMiB);
  std::printf("%-26s %9.3f %9.3f %9.1f\n", "harley --threads 2", two.wall, two.cpu, two.peakMiB);
  if (cgal) {
    std::printf("%-26s %9.3f %9.3f %9.1f\n", "CGAL dt.insert, 1 core", reference.wall, reference.cpu,
                reference.peakMiB);
    std::printf("%-26s %9.3f %9.3f %9.1f\n", "CGAL whole job, 1 core", wholeJob.wall, wholeJob.cpu,
                wholeJob.peakMiB);
    std::printf(
        "harley 2 threads / CGAL dt.insert: wall %.2f, CPU %.2f;  harley 1 thread / CGAL dt.insert: wall "
        "%.2f, CPU %.2f\n",
        two.wall / reference.wall, two.cpu / reference.cpu, one.wall / reference.wall,
        one.cpu / reference.cpu);
    std::printf(
        "harley 2 threads / CGAL whole job: wall %.2f, CPU %.2f;  harley 1 thread / CGAL whole job: wall "
        "%.2f, CPU %.2f\n",
        two.wall / wholeJob.wall, two.cpu / wholeJob.cpu, one.wall / wholeJob.wall, one.cpu / wholeJob.cpu);
    std::remove(outCgal.c_str());
  }
  const std::string g1 = fileText(out1), g2 = fileText(out2);
  std::printf("grids: %zu and %zu bytes, %s; load average %.2f at the end\n", g1.size(), g2.size(),
              g1 == g2 ? "byte-identical" : "different bytes (same sizes expected: numbering differs)",
              loadAverage());
  std::remove(out1.c_str());
  std::remove(out2.c_str());
  return one.ok && two.ok && reference.ok && wholeJob.ok ? 0 : 1;
}
