#include "BenchSupport.h"

#include <malloc.h>
#include <time.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/GridFile.h"
#include "mesh/GridConversion.h"

namespace harley::bench {

Domain randomSquareDomain(std::size_t cells, std::mt19937_64& rng, const DomainOptions& options,
                          double* seconds) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point2> interior(cells / 2);
  for (Point2& p : interior) p = {unit(rng), unit(rng)};
  const auto t0 = std::chrono::steady_clock::now();
  Domain domain = triangulateDomain({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true}, interior, options);
  std::vector<Point2>().swap(interior);  // within the time, as the benchmarks have always timed it
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return domain;
}

std::string writeTemporaryGrid(const Domain& domain, const std::string& fileName) {
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : domain.curves) curves.push_back(c.vertices);
  const std::string path = (std::filesystem::temp_directory_path() / fileName).string();
  writeGridFile(path, gridFromDomain(domain.mesh, curves));
  return path;
}

namespace {

// A "Vm...:" line of /proc/self/status in MB (its figures are kB).
double statusMegabytes(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024.0;
  return 0.0;
}

}  // namespace

double residentMegabytes() {
  malloc_trim(0);
  return statusMegabytes("VmRSS:");
}

bool PeakResident::start() {
  base_ = residentMegabytes();
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear) && statusMegabytes("VmHWM:") <= base_ + 1.0;
}

double PeakResident::growthMegabytes() const { return statusMegabytes("VmHWM:") - base_; }

double PeakResident::heldMegabytes() const { return statusMegabytes("VmRSS:") - base_; }

double bytesPer(double megabytes, std::size_t count) {
  return count == 0 ? 0.0 : megabytes * 1024.0 * 1024.0 / static_cast<double>(count);
}

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

bool samePointsAndSlots(const Mesh& a, const Mesh& b) {
  if (a.vertexCount() != b.vertexCount() || a.triangleSlotCount() != b.triangleSlotCount()) return false;
  if (std::memcmp(a.points().data(), b.points().data(), a.vertexCount() * sizeof(Point2)) != 0) return false;
  for (TriangleId t = 0; t < a.triangleSlotCount(); ++t)
    if (a.triangle(t).v != b.triangle(t).v || a.triangle(t).n != b.triangle(t).n || a.flags(t) != b.flags(t))
      return false;
  return true;
}

}  // namespace harley::bench
