// Fuzz target: the whole run of `harley -i FILE -o GRID` on a fuzzed point/curve file, as
// app/harley/DomainCase.cpp and CaseRunner.cpp do it. A point cloud (Case 1) is triangulated; curves
// (Cases 2 and 3) are validated, triangulated with their interior points, refined to a target with at
// most 2000 cells, smoothed, and turned into a grid. Every mesh must be valid, and the grid written must
// read back. Rejections with a typed error (InputError, GeometryError) are fine; anything else (a crash, an
// assertion, another exception, a sanitizer report, a hang past libFuzzer's -timeout) is a bug.
//
// The options come from a hash of the input so that the fuzzer explores them all: criterion (MaxMin or
// MinMax), measure (aspect ratio 1.5 or minimum angle 25 degrees), spline or straight boundary, smoothing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "domain/CurveValidation.h"
#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "refine/Smoothing.h"
#include "solution/Adaptation.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace {

constexpr std::size_t kMaxBytes = 4096;
constexpr std::size_t kMaxPoints = 400;
constexpr std::size_t kMaxCells = 2000;

[[noreturn]] void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "PipelineFuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

void checkMesh(const harley::Mesh& mesh, const char* after) {
  std::string why;
  if (!mesh.isValid(&why)) fail(after, why);
}

void checkGridReadsBack(const harley::Grid& grid) {
  try {
    harley::parseGridText(harley::formatGrid(grid), "written.grid");
  } catch (const harley::InputError& e) {
    fail("the grid written is rejected by the grid reader:", e.what());
  }
}

std::uint32_t hashOf(const std::uint8_t* data, std::size_t size) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (std::size_t k = 0; k < size; ++k) h = (h ^ data[k]) * 16777619u;
  return h;
}

void runCloud(const harley::PointInput& input, harley::SwapCriterion criterion) {
  harley::TriangulationOptions options;
  options.criterion = criterion;
  const harley::PointCloudTriangulation result = harley::triangulatePointCloud(input.interior, options);
  checkMesh(result.mesh, "triangulatePointCloud made an invalid mesh:");
  checkGridReadsBack(harley::gridFromMesh(result.mesh));
}

// Case 4 on the grid made: a front across the domain's bounding box as the solution, adapted by one of the
// ten measures. Every new vertex's U is a convex combination of the input's (interpolation in an input
// cell or along an input segment), so each component stays within the input's range.
void runAdaptation(const harley::Grid& grid, std::uint32_t choice) {
  double minX = grid.points[0].x, maxX = minX;
  for (const harley::Point2& p : grid.points) minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
  const double mid = 0.5 * (minX + maxX), width = 0.05 * (maxX - minX) + 1e-300;
  harley::Solution solution;
  for (const harley::Point2& p : grid.points) {
    const double s = std::tanh((p.x - mid) / width);
    solution.values.push_back(
        harley::conservedFromPrimitive(1.5 + 0.5 * s, 1.0 - 0.2 * s, 0.3 * s, 2.0 + s, 1.4));
  }
  harley::AdaptiveDomain adaptive = harley::adaptiveDomainFromGrid(grid, solution);
  const harley::InputSolution input(adaptive.domain.mesh, adaptive.values);
  harley::AdaptationOptions options;
  options.measure.ival = 1 + static_cast<int>((choice >> 8) % 10);
  options.measure.power = ((choice >> 12) % 5) / 4.0;
  options.criterion = (choice & 1) ? harley::SwapCriterion::MinMax : harley::SwapCriterion::MaxMin;
  options.maxCells = grid.cellCount + 1 + (choice >> 16) % 600;
  harley::adaptDomain(adaptive.domain, adaptive.values, input, options);
  checkMesh(adaptive.domain.mesh, "adaptDomain made an invalid mesh:");
  if (adaptive.values.size() != adaptive.domain.mesh.vertexCount())
    fail("adaptDomain lost track of the solution");
  if (adaptive.domain.mesh.cellCount() > options.maxCells) fail("adaptDomain passed its cell limit");
  const auto outside = [&](double value, auto component) {
    double lo = component(solution.values[0]), hi = lo;
    for (const harley::Conserved& u : solution.values)
      lo = std::min(lo, component(u)), hi = std::max(hi, component(u));
    const double slack = 1e-12 * std::max(std::abs(lo), std::abs(hi));
    return value < lo - slack || value > hi + slack;
  };
  for (std::size_t v = grid.points.size() + 4; v < adaptive.values.size(); ++v) {
    const harley::Conserved& u = adaptive.values[v];
    if (outside(u.rho, [](const harley::Conserved& w) { return w.rho; }) ||
        outside(u.E, [](const harley::Conserved& w) { return w.E; }))
      fail("an interpolated value lies outside the input's range at vertex", std::to_string(v));
  }
  std::vector<std::vector<harley::VertexId>> boundary;
  for (const harley::DomainCurve& c : adaptive.domain.curves) boundary.push_back(c.vertices);
  std::vector<harley::VertexId> meshVertex;
  const harley::Grid adapted = harley::gridFromDomain(adaptive.domain.mesh, boundary, &meshVertex);
  checkGridReadsBack(adapted);
  if (harley::solutionForGrid(solution, adaptive.values, meshVertex).values.size() != adapted.points.size())
    fail("the adapted solution does not match its grid");
}

void runDomain(const harley::PointInput& input, std::uint32_t choice) {
  const harley::SwapCriterion criterion =
      (choice & 1) ? harley::SwapCriterion::MinMax : harley::SwapCriterion::MaxMin;
  const std::vector<harley::CurveSummary> curves = harley::validateCurves(input);
  std::vector<std::vector<harley::Point2>> polygons;
  std::vector<bool> ccw;
  for (const harley::CurveSummary& c : curves) {
    polygons.push_back(c.points);
    ccw.push_back(c.counterClockwise);
  }
  harley::DomainOptions domainOptions;
  domainOptions.criterion = criterion;
  harley::Domain domain = harley::triangulateDomain(polygons, ccw, input.interior, domainOptions);
  checkMesh(domain.mesh, "triangulateDomain made an invalid mesh:");

  harley::RefinementOptions refine;
  refine.criterion = criterion;
  refine.maxCells = kMaxCells;
  if (choice & 2) {
    refine.measure = harley::ShapeMeasure::MinAngle;
    refine.target = 25.0;
  } else {
    refine.target = 1.5;
  }
  refine.straightBoundary = (choice & 4) != 0;
  harley::refineDomain(domain, refine);
  checkMesh(domain.mesh, "refineDomain made an invalid mesh:");
  if (domain.mesh.cellCount() > kMaxCells) fail("refineDomain passed its cell limit");

  if (choice & 8) {
    harley::SmoothingOptions smooth;
    smooth.coefficient = 0.5;
    smooth.iterations = 2;
    harley::smoothMesh(domain.mesh, smooth);
    checkMesh(domain.mesh, "smoothMesh made an invalid mesh:");
  }
  std::vector<std::vector<harley::VertexId>> boundary;
  for (const harley::DomainCurve& c : domain.curves) boundary.push_back(c.vertices);
  const harley::Grid grid = harley::gridFromDomain(domain.mesh, boundary);
  checkGridReadsBack(grid);
  if (choice & 16) runAdaptation(grid, choice);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxBytes) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::uint32_t choice = hashOf(data, size);
  try {
    const harley::PointInput input = harley::parsePointText(text, "fuzz.input");
    std::size_t points = input.interior.size();
    for (const harley::InputCurve& c : input.curves) points += c.points.size();
    if (points > kMaxPoints) return -1;
    if (input.curves.empty())
      runCloud(input, (choice & 1) ? harley::SwapCriterion::MinMax : harley::SwapCriterion::MaxMin);
    else
      runDomain(input, choice);
  } catch (const harley::InputError&) {
    // a malformed file or invalid curves, with a message: fine
  } catch (const harley::GeometryError&) {
    // a point set the engine refuses (collinear, too few points), with a message: fine
  }
  return 0;
}
