// Stress over real shapes (issue 10): the manual's Cases 1-3 run through the library the way the CLI runs
// them (app/harley/DomainCase.cpp) on every curve and cloud the project has (examples/*.input, the
// Delaunator fixtures, the NLR 7301 two-element airfoil) and on generated hard shapes (spiky star polygons,
// a slit, rings of holes, fractal coastlines, capital letters), with both criteria, both refinement
// measures, and both the default and the straight boundary. Each combination is its own test. Checked:
//  - mesh.isValid() after triangulation, at every refinement pass, after refinement and after smoothing;
//  - termination: every operation ends within a CPU-time budget (a cancel through the progress observer, so a
//    refinement that crawls or never ends fails with its cell count instead of hanging CTest);
//  - the cell limit is never passed;
//  - a target reached is met by the mesh; a target not reached comes with a stop reason saying why, and a
//    refinement that stops short of its target by itself has left bad cells it can name (cellsLeftBad);
//  - for a minimum angle of 20.7 degrees (within the reach of Delaunay refinement with off-centres) the
//    refinement stops by itself, at most at half the cell limit (0.6 for the 10^4-corner polygon, see
//    there), on every valid input.
// The 10^4-corner spiky polygon (issue 10's own size) runs only the 20.7-degree refinements, to keep the
// time, and only in optimised builds without sanitizers, where the 1000-corner one runs every combination;
// everything else runs every combination in every build.
// A failing case writes its input as a point/curve file (stress-<name>.input) into $HARLEY_STRESS_REPRO_DIR,
// or the test's scratch directory, and prints the path.
#include <gtest/gtest.h>
#include <time.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "domain/CurveValidation.h"
#include "domain/DomainTriangulation.h"
#include "io/PointFile.h"
#include "quality/CellQuality.h"
#include "refine/Refinement.h"
#include "refine/Smoothing.h"
#include "support/Generators.h"
#include "support/Shapes.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;

// Sanitizer and unoptimised builds run several times slower: the time budgets grow with them.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSlowdown = 6.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double kSlowdown = 6.0;
#else
constexpr double kSlowdown = 1.0;
#endif
#else
constexpr double kSlowdown = 1.0;
#endif
#ifdef NDEBUG
constexpr double kBuildFactor = 1.0;
#else
constexpr double kBuildFactor = 4.0;
#endif
constexpr bool kSlowBuild = kSlowdown * kBuildFactor > 1.0;
/// Seconds after which an operation counts as hung (a 20000-cell refinement takes under 0.1 s in an
/// optimised build): a guard that turns a refinement that never ends into a failure with its cell count,
/// not a timing check (none of the assertions is about speed).
constexpr double kBudgetSeconds = 30.0;
/// The budget of one operation, grown for refinements allowed more than 200,000 cells.
double budget(std::size_t cellLimit = 0) {
  return kBudgetSeconds * kSlowdown * kBuildFactor * std::max(1.0, static_cast<double>(cellLimit) / 200000.0);
}

/// One input of the stress: a point cloud (no curves) or a domain (curves, the outer last, and interior
/// points), with the cell limit its refinements get: `cellLimit`, but at least ten times the cells of the
/// domain's triangulation.
struct StressInput {
  std::vector<Curve> curves;
  std::vector<Point2> interior;
  std::size_t cellLimit = 20000;
  /// At 20.7 degrees refinement must stop by itself at no more than this fraction of the cell limit.
  double selfStopFraction = 0.5;
};
constexpr std::size_t kLimitPerInitialCell = 10;

StressInput fromShape(const test::Shape& s, std::size_t cellLimit = 20000) {
  return {s.curves, s.interior, cellLimit};
}

StressInput fromFile(const std::string& path, std::size_t cellLimit = 20000) {
  const PointInput in = readPointFile(path);
  StressInput s;
  for (const InputCurve& c : in.curves) s.curves.push_back(c.points);
  s.interior = in.interior;
  s.cellLimit = cellLimit;
  return s;
}

/// A cloud as the interior points of a domain: its bounding box grown by 10% on every side.
StressInput boxedCloud(const std::vector<Point2>& cloud) {
  double x0 = cloud[0].x, x1 = x0, y0 = cloud[0].y, y1 = y0;
  for (const Point2& p : cloud) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double m = 0.1 * std::max(x1 - x0, y1 - y0);
  StressInput s;
  s.curves.push_back({{x0 - m, y0 - m}, {x1 + m, y0 - m}, {x1 + m, y1 + m}, {x0 - m, y1 + m}});
  s.interior = cloud;
  return s;
}

std::string identifier(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

/// The inputs by name. Names are listed without reading anything (test registration must not fail, see
/// TestData.h); each loader runs in the test body.
struct InputSource {
  std::string name;
  bool cloud = false;  ///< a point cloud: Case 1 on it, and Cases 2-3 on it boxed
  std::function<StressInput()> load;
  /// Only the 20.7-degree refinements with the default boundary (and MaxMin with the straight one): the
  /// issue's own case at its own scale, too big for every combination within the time.
  bool issueCaseOnly = false;
};

std::vector<InputSource> inputSources() {
  std::vector<InputSource> s;
  // Every example (the directory is part of the source tree; read here only for the file names).
  std::vector<std::string> examples;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("examples")))
    if (e.path().extension() == ".input") examples.push_back(e.path().filename().string());
  std::sort(examples.begin(), examples.end());
  for (const std::string& f : examples) {
    const std::string path = test::sourcePath("examples/" + f);
    const bool cloud = f == "case1.input";  // the only example without curves (checked in the test)
    s.push_back({"example_" + identifier(std::filesystem::path(f).stem().string()), cloud,
                 [path] { return fromFile(path); }});
  }
  for (const std::string& f : test::delaunatorFixtures()) {
    s.push_back({"fixture_" + identifier(std::filesystem::path(f).stem().string()), true, [f] {
                   StressInput in;
                   in.interior = test::readJsonPoints(test::testDataPath("delaunator-fixtures/" + f));
                   return in;
                 }});
  }
  s.push_back({"nlr7301", false, [] {
                 StressInput in;
                 in.curves = {test::readAirfoil("NLR7301-main.dat"), test::readAirfoil("NLR7301-flap.dat"),
                              test::circleCurve(0.5, 0, 20, 60)};
                 return in;
               }});
  for (std::uint64_t seed : {1u, 2u}) {
    s.push_back({"spiky100s" + std::to_string(seed), false,
                 [seed] { return fromShape(test::spikyPolygon(100, seed)); }});
  }
  // About 70 cells per corner for 20.7 degrees (69,000 for the 1000-gon), so the limits leave a factor 2.
  s.push_back({"spiky300s3", false, [] { return fromShape(test::spikyPolygon(300, 3), 60000); }});
  // A sanitizer or unoptimised build takes 10-30 s for each of these 10^5-cell refinements: there the
  // 1000-gon runs only the 20.7-degree cases and the 10^4-gon not at all (the optimised build in CI runs
  // them).
  s.push_back(
      {"spiky1000s1", false, [] { return fromShape(test::spikyPolygon(1000, 1), 200000); }, kSlowBuild});
  // Issue 10's polygon size (10^4 corners) and cell limit (5 * 10^6). Its spikes and the gaps between them
  // are hundredths of a degree wide, so Delaunay refinement grades the mesh down to them and fills the
  // spikes with ladders: it stops by itself at about 2.7 * 10^6 cells (measured on 2026-12-16, all four
  // criterion and boundary cases), 43% of them rungs left under the target.
  if (!kSlowBuild)
    s.push_back({"spiky10000s1", false,
                 [] {
                   StressInput in = fromShape(test::spikyPolygon(10000, 1), 5'000'000);
                   in.selfStopFraction = 0.6;
                   return in;
                 },
                 true});
  s.push_back({"slit", false, [] { return fromShape(test::slitDomain()); }});
  s.push_back({"holes3", false, [] { return fromShape(test::nestedHoles(3)); }});
  s.push_back({"coast7s1", false, [] { return fromShape(test::coastline(7, 1)); }});
  for (char c : {'A', 'E', 'O'}) {
    s.push_back({std::string("glyph") + c, false, [c] { return fromShape(test::glyph(c)); }});
  }
  return s;
}

const InputSource& source(const std::string& name) {
  static const std::vector<InputSource> all = inputSources();
  for (const InputSource& s : all)
    if (s.name == name) return s;
  throw std::logic_error("no stress input " + name);
}

/// The input's point/curve file: curve count, each curve's count and points (the outer curve last), then
/// the interior points' count (0 included) and points, 17 significant digits.
std::string pointText(const StressInput& in) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << in.curves.size() << "\n";
  for (const Curve& c : in.curves) {
    out << c.size() << "\n";
    for (const Point2& p : c) out << p.x << " " << p.y << "\n";
  }
  out << in.interior.size() << "\n";
  for (const Point2& p : in.interior) out << p.x << " " << p.y << "\n";
  return out.str();
}

void writeReproducer(const std::string& caseName, const StressInput& in) {
  const char* env = std::getenv("HARLEY_STRESS_REPRO_DIR");
  const std::string dir = env && *env ? std::string(env) : test::scratchDirectory("StressTest");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/stress-" + caseName + ".input";
  test::writeFile(path, pointText(in));
  std::cout << "reproducer: " << path << "\n";
}

/// This process's CPU time in seconds: the budgets hold on a loaded machine (CTest -j2 beside a sanitizer
/// build) as they do on an idle one.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Cancels the operation it watches once its CPU-time budget is spent, and remembers that it did.
class Deadline : public ProgressObserver {
 public:
  explicit Deadline(double seconds) : end_(cpuSeconds() + seconds) {}
  void progress(std::string_view, std::size_t done, std::size_t) override { done_ = done; }
  bool cancelRequested() const override {
    if (cpuSeconds() > end_) expired_ = true;
    return expired_;
  }
  bool expired() const { return expired_; }
  std::size_t done() const { return done_; }

 private:
  double end_;
  std::size_t done_ = 0;
  mutable bool expired_ = false;
};

std::string criterionName(SwapCriterion c) { return c == SwapCriterion::MaxMin ? "MaxMin" : "MinMax"; }

// ----------------------------------------------------------------------------------------------------------
// Case 1: point clouds.

struct CloudCase {
  std::string input;
  SwapCriterion criterion;
  InsertionOrder order;
};

std::string cloudCaseName(const testing::TestParamInfo<CloudCase>& info) {
  return info.param.input + "_" + criterionName(info.param.criterion) + "_" +
         (info.param.order == InsertionOrder::Spatial ? "Spatial" : "File");
}

std::vector<CloudCase> cloudCases() {
  std::vector<CloudCase> cases;
  for (const InputSource& s : inputSources())
    if (s.cloud)
      for (SwapCriterion c : {SwapCriterion::MaxMin, SwapCriterion::MinMax})
        for (InsertionOrder o : {InsertionOrder::Spatial, InsertionOrder::File})
          cases.push_back({s.name, c, o});
  return cases;
}

void PrintTo(const CloudCase& p, std::ostream* os) { *os << cloudCaseName({p, 0}); }

class StressCloud : public testing::TestWithParam<CloudCase> {};

TEST_P(StressCloud, TriangulatesValidly) {
  const CloudCase& p = GetParam();
  const StressInput in = source(p.input).load();
  ASSERT_TRUE(in.curves.empty()) << p.input << " has curves: not a cloud";
  ASSERT_GE(in.interior.size(), 3u);
  Deadline deadline(budget());
  TriangulationOptions o;
  o.criterion = p.criterion;
  o.order = p.order;
  o.observer = &deadline;
  PointCloudTriangulation t;
  try {
    t = triangulatePointCloud(in.interior, o);
  } catch (const OperationCancelled&) {
    FAIL() << "triangulation did not finish within " << budget() << " s";
  }
  std::string why;
  EXPECT_TRUE(t.mesh.isValid(&why)) << why;
  EXPECT_EQ(t.mesh.vertexCount(), in.interior.size() - t.duplicateCount);
  EXPECT_EQ(t.vertexOfInput.size(), in.interior.size());
  EXPECT_GT(t.mesh.cellCount(), 0u);
  if (HasFailure()) writeReproducer(cloudCaseName({p, 0}), in);
}

INSTANTIATE_TEST_SUITE_P(Case1, StressCloud, testing::ValuesIn(cloudCases()), cloudCaseName);

// ----------------------------------------------------------------------------------------------------------
// Cases 2 and 3: domains (curves and interior points), refined and smoothed.

struct DomainCaseParam {
  std::string input;
  bool boxed = false;  ///< a cloud as interior points in its bounding box
  SwapCriterion criterion;
  ShapeMeasure measure;
  double target;
  bool straight;
};

std::string domainCaseName(const DomainCaseParam& p) {
  std::ostringstream s;
  s << p.input << (p.boxed ? "_boxed" : "") << "_" << criterionName(p.criterion) << "_"
    << (p.measure == ShapeMeasure::AspectRatio ? "AR" : "Angle") << p.target << "_"
    << (p.straight ? "Straight" : "Default");
  return identifier(s.str());
}

void PrintTo(const DomainCaseParam& p, std::ostream* os) { *os << domainCaseName(p); }

std::string domainCaseParamName(const testing::TestParamInfo<DomainCaseParam>& info) {
  return domainCaseName(info.param);
}

std::vector<DomainCaseParam> domainCases() {
  std::vector<DomainCaseParam> cases;
  const std::pair<ShapeMeasure, double> targets[] = {
      {ShapeMeasure::AspectRatio, 1.5}, {ShapeMeasure::MinAngle, 20.7}, {ShapeMeasure::MinAngle, 30.0}};
  for (const InputSource& s : inputSources())
    for (SwapCriterion c : {SwapCriterion::MaxMin, SwapCriterion::MinMax})
      for (const auto& [measure, target] : targets)
        for (bool straight : {false, true})
          if (!s.issueCaseOnly || (target == 20.7 && (!straight || c == SwapCriterion::MaxMin)))
            cases.push_back({s.name, s.cloud, c, measure, target, straight});
  return cases;
}

/// The first invalid state seen at a pass line, if any.
struct PassWatch {
  const Mesh* mesh = nullptr;
  std::size_t passes = 0;
  std::string firstInvalid;
  std::size_t maxCellsSeen = 0;
};

class StressDomain : public testing::TestWithParam<DomainCaseParam> {};

TEST_P(StressDomain, TriangulatesRefinesAndSmoothsValidly) {
  const DomainCaseParam& p = GetParam();
  StressInput in = source(p.input).load();
  if (p.boxed) {
    ASSERT_TRUE(in.curves.empty()) << p.input << " has curves: not a cloud";
    in = boxedCloud(in.interior);
  }
  ASSERT_FALSE(in.curves.empty());
  const std::string name = domainCaseName(p);
  const auto reproduceOnFailure = [&] {
    if (HasFailure()) writeReproducer(name, in);
  };

  // As DomainCase.cpp: validate, then triangulate the cleaned curves with their orientation.
  PointInput pointInput;
  pointInput.fileName = "stress-" + name + ".input";
  for (const Curve& c : in.curves) {
    InputCurve& ic = pointInput.curves.emplace_back();
    ic.points = c;
    ic.lines.assign(c.size(), 0);
  }
  std::vector<CurveSummary> summaries;
  ASSERT_NO_THROW(summaries = validateCurves(pointInput)) << "the input is not a valid domain";
  std::vector<Curve> polygons;
  std::vector<bool> ccw;
  for (const CurveSummary& c : summaries) {
    polygons.push_back(c.points);
    ccw.push_back(c.counterClockwise);
  }

  Deadline triangulationDeadline(budget());
  DomainOptions dopt;
  dopt.criterion = p.criterion;
  dopt.observer = &triangulationDeadline;
  Domain domain;
  try {
    domain = triangulateDomain(polygons, ccw, in.interior, dopt);
  } catch (const OperationCancelled&) {
    ADD_FAILURE() << "domain triangulation did not finish within " << budget() << " s";
    return reproduceOnFailure();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "domain triangulation threw: " << e.what();
    return reproduceOnFailure();
  }
  std::string why;
  EXPECT_TRUE(domain.mesh.isValid(&why)) << "after triangulation: " << why;
  const std::size_t initialCells = domain.mesh.cellCount();
  in.cellLimit = std::max(in.cellLimit, kLimitPerInitialCell * initialCells);

  // Refinement, watched at every pass line and cut off by the time budget.
  Deadline refinementDeadline(budget(in.cellLimit));
  PassWatch watch;
  watch.mesh = &domain.mesh;
  RefinementOptions ropt;
  ropt.measure = p.measure;
  ropt.target = p.target;
  ropt.maxCells = in.cellLimit;
  ropt.criterion = p.criterion;
  ropt.straightBoundary = p.straight;
  ropt.observer = &refinementDeadline;
  ropt.onPass = [&watch](const RefinementPass& pass) {
    ++watch.passes;
    watch.maxCellsSeen = std::max(watch.maxCellsSeen, pass.cells);
    std::string w;
    if (watch.firstInvalid.empty() && !watch.mesh->isValid(&w))
      watch.firstInvalid = "at the pass line with " + std::to_string(pass.cells) + " cells: " + w;
  };
  const double start = cpuSeconds();
  RefinementReport report;
  bool finished = false;
  try {
    report = refineDomain(domain, ropt);
    finished = true;
  } catch (const OperationCancelled&) {
    ADD_FAILURE() << "refinement did not finish within " << budget(in.cellLimit) << " s: cancelled at "
                  << domain.mesh.cellCount() << " cells of the limit " << in.cellLimit << " (from "
                  << initialCells << ")";
  } catch (const std::exception& e) {
    ADD_FAILURE() << "refinement threw: " << e.what();
  }
  const double seconds = cpuSeconds() - start;
  EXPECT_TRUE(watch.firstInvalid.empty()) << watch.firstInvalid;
  EXPECT_TRUE(domain.mesh.isValid(&why)) << "after refinement: " << why;
  const std::size_t cells = domain.mesh.cellCount();
  EXPECT_LE(cells, in.cellLimit) << "the cell limit was passed";
  EXPECT_LE(watch.maxCellsSeen, in.cellLimit) << "a pass line reported more cells than the limit";
  if (finished) {
    EXPECT_GE(watch.passes, 1u) << "no final pass line";
    const MeshQuality q = meshQuality(domain.mesh);
    const std::string summary = "stopped at " + std::to_string(cells) + " cells (limit " +
                                std::to_string(in.cellLimit) + ", from " + std::to_string(initialCells) +
                                ") after " + std::to_string(seconds) + " s (CPU), worst " +
                                std::to_string(report.worst) + ", min angle " + std::to_string(q.minAngle) +
                                ", reason: \"" + report.stopReason + "\"";
    if (report.targetReached) {
      if (p.measure == ShapeMeasure::AspectRatio) {
        EXPECT_LE(q.maxAspectRatio, p.target * (1 + 1e-9)) << summary;
      } else {
        EXPECT_GE(q.minAngle, p.target - 1e-9) << summary;
      }
    } else {
      EXPECT_FALSE(report.stopReason.empty()) << summary;
      EXPECT_NE(report.stop, RefinementStop::TargetReached) << summary;
      // Stopped by itself short of the target: the cells it gave up on must be there to say why.
      if (report.stop == RefinementStop::Unreachable) {
        EXPECT_GT(report.cellsLeftBad, 0u)
            << "the target is not reached, yet no cell was left bad: " << summary;
      }
    }
    if (p.measure == ShapeMeasure::MinAngle && p.target <= 20.7) {
      // Within reach of Delaunay refinement: it must stop by itself, long before the limit.
      EXPECT_NE(report.stop, RefinementStop::CellLimit) << summary;
      EXPECT_LE(double(cells), in.selfStopFraction * double(in.cellLimit))
          << "did not stop by itself well before the limit: " << summary;
    }
    RecordProperty("cells", static_cast<int>(cells));
    RecordProperty("stop", report.stopReason);
    std::cout << "[stress] " << summary << "\n";
  }

  // Smoothing, on whatever refinement left.
  Deadline smoothingDeadline(budget(in.cellLimit));
  SmoothingOptions sopt;
  sopt.coefficient = 0.5;
  sopt.iterations = 3;
  sopt.observer = &smoothingDeadline;
  try {
    smoothMesh(domain.mesh, sopt);
  } catch (const OperationCancelled&) {
    ADD_FAILURE() << "smoothing did not finish within " << budget(in.cellLimit) << " s";
  }
  EXPECT_TRUE(domain.mesh.isValid(&why)) << "after smoothing: " << why;
  EXPECT_EQ(domain.mesh.cellCount(), cells) << "smoothing changed the cell count";
  reproduceOnFailure();
}

INSTANTIATE_TEST_SUITE_P(Cases2And3, StressDomain, testing::ValuesIn(domainCases()), domainCaseParamName);

}  // namespace
}  // namespace harley
