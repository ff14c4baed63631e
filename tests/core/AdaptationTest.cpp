// Solution-adaptive refinement (Case 4) with oracles written apart from the engine: after every adaptation
// the mesh is valid, every vertex's U is the input grid's piecewise-linear field at the vertex's position
// (found by a brute-force locator over the input grid's cells, not by the engine's walk), a linear field is
// reproduced exactly, the measures are the manual's formulas, the limits stop the loop where they say, MinMax
// swapping leaves a locally MinMax-optimal mesh (rational oracle), cancellation leaves a valid mesh and a
// solution consistent with it, and smoothing interpolates the moved vertices again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "domain/DomainTriangulation.h"
#include "geometry/Predicates.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "solution/Adaptation.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "util/Errors.h"

namespace harley {
namespace {

using Field = std::function<Conserved(const Point2&)>;

// A grid of the rectangle [0,4] x [0,1] with a square hole, refined by aspect ratio to about `cells` cells.
Grid channelGrid(std::size_t cells, SwapCriterion criterion = SwapCriterion::MaxMin) {
  const std::vector<Point2> outer{{0, 0}, {4, 0}, {4, 1}, {0, 1}};
  const std::vector<Point2> hole{{1.5, 0.4}, {1.5, 0.6}, {1.7, 0.6}, {1.7, 0.4}};  // clockwise
  DomainOptions d;
  d.criterion = criterion;
  Domain domain = triangulateDomain({hole, outer}, {false, true}, {}, d);
  RefinementOptions r;
  r.maxCells = cells;
  r.criterion = criterion;
  refineDomain(domain, r);
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : domain.curves) curves.push_back(c.vertices);
  return gridFromDomain(domain.mesh, curves);
}

Conserved linearField(const Point2& p) {
  return {2.0 + 0.3 * p.x - 0.2 * p.y, 1.0 + 0.1 * p.x + 0.4 * p.y, -0.5 + 0.2 * p.x, 10.0 + p.x + p.y};
}

// A smooth front across the channel: density and energy jump by tanh over a width of 0.05.
Conserved frontField(const Point2& p) {
  const double s = std::tanh((p.x - 1.0 - 0.5 * p.y) / 0.05);
  const double rho = 1.35 + 0.35 * s;
  return conservedFromPrimitive(rho, 2.0 - 0.3 * s, 0.1 * s, 1.0 + 0.5 * s, kDefaultGamma);
}

Solution sample(const Grid& grid, const Field& f) {
  Solution s;
  s.fsmach = 2.9;
  for (const Point2& p : grid.points) s.values.push_back(f(p));
  return s;
}

// The brute-force oracle: the piecewise-linear field of the input grid at p, from the first input cell that
// holds p (barycentric coordinates >= -1e-12, so points on edges and rounding off them are found).
std::optional<Conserved> oracleValue(const Grid& grid, const std::vector<std::array<VertexId, 3>>& cells,
                                     const std::vector<Conserved>& values, const Point2& p) {
  for (const auto& c : cells) {
    const Point2 &a = grid.points[c[0]], &b = grid.points[c[1]], &d = grid.points[c[2]];
    const double area = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
    const double la = ((b.x - p.x) * (d.y - p.y) - (b.y - p.y) * (d.x - p.x)) / area;
    const double lb = ((d.x - p.x) * (a.y - p.y) - (d.y - p.y) * (a.x - p.x)) / area;
    const double lc = 1.0 - la - lb;
    if (la < -1e-12 || lb < -1e-12 || lc < -1e-12) continue;
    const Conserved &u = values[c[0]], &v = values[c[1]], &w = values[c[2]];
    return Conserved{la * u.rho + lb * v.rho + lc * w.rho, la * u.rhoU + lb * v.rhoU + lc * w.rhoU,
                     la * u.rhoV + lb * v.rhoV + lc * w.rhoV, la * u.E + lb * v.E + lc * w.E};
  }
  return std::nullopt;
}

double difference(const Conserved& a, const Conserved& b) {
  return std::max(
      {std::abs(a.rho - b.rho), std::abs(a.rhoU - b.rhoU), std::abs(a.rhoV - b.rhoV), std::abs(a.E - b.E)});
}

std::vector<VertexId> cellVertices(const Mesh& mesh) {
  std::vector<char> used(mesh.vertexCount(), 0);
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t))
      for (VertexId v : mesh.triangle(t).v) used[v] = 1;
  std::vector<VertexId> out;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (used[v]) out.push_back(v);
  return out;
}

struct Adapted {
  AdaptiveDomain domain;
  RefinementReport report;
};

Adapted adapt(const Grid& grid, const Solution& solution, const AdaptationOptions& options) {
  Adapted a{adaptiveDomainFromGrid(grid, solution), {}};
  const InputSolution input(a.domain.domain.mesh, a.domain.values);
  a.report = adaptDomain(a.domain.domain, a.domain.values, input, options);
  return a;
}

void expectValid(const Mesh& mesh) {
  std::string why;
  ASSERT_TRUE(mesh.isValid(&why)) << why;
}

TEST(SolutionMeasures, SobolevIsTheSquaredGradientTimesTheArea) {
  // f = 3x - 2y on the triangle (0,0), (2,0), (0,1): |grad f|^2 = 13, area 1.
  SolutionMeasureChoice sobolev;
  sobolev.ival = 5;
  EXPECT_NEAR(solutionMeasure(sobolev, {0, 0}, {2, 0}, {0, 1}, 0.0, 6.0, -2.0), 13.0, 1e-14);
  // Divided difference: the largest jump along an edge (8) times sqrt(area)^power.
  SolutionMeasureChoice dd;
  dd.ival = 6;
  dd.power = 0.0;
  EXPECT_DOUBLE_EQ(solutionMeasure(dd, {0, 0}, {2, 0}, {0, 1}, 0.0, 6.0, -2.0), 8.0);
  dd.power = 1.0;
  EXPECT_NEAR(solutionMeasure(dd, {0, 0}, {4, 0}, {0, 2}, 0.0, 6.0, -2.0), 8.0 * 2.0, 1e-14);
  dd.power = 0.5;
  EXPECT_NEAR(solutionMeasure(dd, {0, 0}, {4, 0}, {0, 2}, 0.0, 6.0, -2.0), 8.0 * std::sqrt(2.0), 1e-14);
}

TEST(SolutionMeasures, TheTenMeasuresAreTheManualsNumbering) {
  EXPECT_EQ(solutionMeasureTitle(1), "Velocity Sobolev measure");
  EXPECT_EQ(solutionMeasureTitle(6), "Density Divided Difference");
  EXPECT_EQ(solutionMeasureTitle(10), "Stag Enthalpy Divided Difference");
  const FlowScalar expected[5] = {FlowScalar::Velocity, FlowScalar::Pressure, FlowScalar::Density,
                                  FlowScalar::Entropy, FlowScalar::StagnationEnthalpy};
  for (int ival = 1; ival <= 10; ++ival) {
    SolutionMeasureChoice c;
    c.ival = ival;
    EXPECT_EQ(c.scalar(), expected[(ival - 1) / 2]) << ival;
    EXPECT_EQ(c.sobolev(), ival % 2 == 1) << ival;
    EXPECT_NO_THROW(c.validate());
  }
  SolutionMeasureChoice bad;
  bad.ival = 11;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad.ival = 2;
  bad.power = 1.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Adaptation, ALinearFieldIsReproducedExactlyAtEveryVertex) {
  for (const SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    const Grid grid = channelGrid(400, criterion);
    AdaptationOptions o;
    o.maxCells = 3000;
    o.criterion = criterion;
    o.measure.ival = 6;
    o.measure.power = 0.5;
    const Adapted a = adapt(grid, sample(grid, linearField), o);
    const Mesh& mesh = a.domain.domain.mesh;
    expectValid(mesh);
    EXPECT_GE(mesh.cellCount(), 2999u);
    EXPECT_LE(mesh.cellCount(), 3000u);
    ASSERT_EQ(a.domain.values.size(), mesh.vertexCount());
    for (VertexId v : cellVertices(mesh)) {
      const Conserved exact = linearField(mesh.point(v));
      ASSERT_LT(difference(a.domain.values[v], exact), 1e-12 * 12.0) << "vertex " << v;
    }
  }
}

TEST(Adaptation, EveryNewVertexIsTheInputGridsInterpolantThere) {
  const Grid grid = channelGrid(600);
  const Solution solution = sample(grid, frontField);
  const std::vector<std::array<VertexId, 3>> cells = gridCellCorners(grid);
  for (const int ival : {2, 5, 6, 9}) {
    AdaptationOptions o;
    o.maxCells = 4000;
    o.measure.ival = ival;
    o.measure.power = 0.2;
    const Adapted a = adapt(grid, solution, o);
    const Mesh& mesh = a.domain.domain.mesh;
    expectValid(mesh);
    std::size_t checked = 0;
    for (VertexId v : cellVertices(mesh)) {
      if (v < grid.points.size()) {
        ASSERT_EQ(a.domain.values[v], solution.values[v]);  // input vertices keep their values
        continue;
      }
      const std::optional<Conserved> expected = oracleValue(grid, cells, solution.values, mesh.point(v));
      ASSERT_TRUE(expected) << "vertex " << v << " lies in no input cell";
      ASSERT_LT(difference(a.domain.values[v], *expected), 1e-11) << "ival " << ival << ", vertex " << v;
      ++checked;
    }
    EXPECT_GT(checked, 1000u) << ival;
  }
}

// Inside the polygon (ray casting; points on it count as inside).
bool insidePolygon(const std::vector<Point2>& poly, const Point2& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if (test::segmentDistance(p, poly[i], poly[j]) < 1e-13) return true;
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  }
  return in;
}

TEST(Adaptation, OnACurvedBoundaryTheSplinePointsTakeTheirInputSegmentsValues) {
  // A coarse circle: its new boundary points go on the spline, beyond the input polygon.
  const std::vector<Point2> circle = test::circleCurve(2.0, 0.5, 0.45, 24);
  Domain domain = triangulateDomain({circle}, {test::signedArea(circle) > 0}, {}, {});
  RefinementOptions r;
  r.maxCells = 300;
  refineDomain(domain, r);
  const Grid grid = gridFromDomain(domain.mesh, {domain.curves[0].vertices});
  const std::vector<Point2> polygon(grid.points.begin(), grid.points.begin() + grid.curveStart[1]);
  AdaptationOptions o;
  o.maxCells = 3000;
  o.measure.ival = 6;
  const Adapted a = adapt(grid, sample(grid, linearField), o);
  const Mesh& mesh = a.domain.domain.mesh;
  expectValid(mesh);
  std::size_t outside = 0, onCurve = 0;
  std::vector<char> boundary(mesh.vertexCount(), 0);
  for (VertexId v : a.domain.domain.curves[0].vertices) boundary[v] = 1;
  for (VertexId v : cellVertices(mesh)) {
    const Point2& p = mesh.point(v);
    const Conserved& u = a.domain.values[v];
    if (boundary[v] && v >= grid.points.size()) {
      // On the input segment nearest to it, by projection: the linear field there.
      std::size_t best = 0;
      for (std::size_t k = 0; k < polygon.size(); ++k)
        if (test::segmentDistance(p, polygon[k], polygon[(k + 1) % polygon.size()]) <
            test::segmentDistance(p, polygon[best], polygon[(best + 1) % polygon.size()]))
          best = k;
      const Point2 &pa = polygon[best], &pb = polygon[(best + 1) % polygon.size()];
      const double t = ((p.x - pa.x) * (pb.x - pa.x) + (p.y - pa.y) * (pb.y - pa.y)) /
                       ((pb.x - pa.x) * (pb.x - pa.x) + (pb.y - pa.y) * (pb.y - pa.y));
      ASSERT_LT(difference(u, linearField({pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y)})), 1e-12) << v;
      ++onCurve;
    } else if (insidePolygon(polygon, p)) {
      ASSERT_LT(difference(u, linearField(p)), 1e-12) << v;
    } else {
      ++outside;  // in the bulge beyond the input polygon: the nearest input cell's value, near the field's
      ASSERT_LT(difference(u, linearField(p)), 0.05) << v;
    }
  }
  EXPECT_GT(onCurve, 20u);
}

TEST(Adaptation, TheWorstCellsAreRefinedFirstSoPointsGatherAtTheFront) {
  const Grid grid = channelGrid(800);
  AdaptationOptions o;
  o.maxCells = 5000;
  o.measure.ival = 6;
  o.measure.power = 0.5;
  const Adapted a = adapt(grid, sample(grid, frontField), o);
  const Mesh& mesh = a.domain.domain.mesh;
  // Within 0.15 of the front x = 1 + y/2 lies under a tenth of the channel's area; most new points do.
  std::size_t near = 0, added = 0;
  for (VertexId v = static_cast<VertexId>(grid.points.size()); v < mesh.vertexCount(); ++v) {
    if (v < grid.points.size() + 4) continue;  // the box corners
    const Point2& p = mesh.point(v);
    ++added;
    near += std::abs(p.x - 1.0 - 0.5 * p.y) / std::hypot(1.0, 0.5) < 0.15;
  }
  EXPECT_GT(added, 1500u);
  EXPECT_GT(double(near) / double(added), 0.8) << near << " of " << added;
}

TEST(Adaptation, MaxErrorStopsWhenTheLargestMeasureMeetsIt) {
  const Grid grid = channelGrid(600);
  const Solution solution = sample(grid, frontField);
  AdaptationOptions o;
  o.measure.ival = 6;
  o.measure.power = 1.0;
  const AdaptiveDomain before = adaptiveDomainFromGrid(grid, solution);
  const double initial = maximumSolutionMeasure(before.domain.mesh, before.values, o.measure);
  o.maxError = initial / 8.0;
  const Adapted a = adapt(grid, solution, o);
  expectValid(a.domain.domain.mesh);
  EXPECT_EQ(a.report.stop, RefinementStop::TargetReached);
  EXPECT_TRUE(a.report.targetReached);
  const double after = maximumSolutionMeasure(a.domain.domain.mesh, a.domain.values, o.measure);
  EXPECT_LE(after, o.maxError);
  EXPECT_DOUBLE_EQ(a.report.worst, after);
  EXPECT_GT(a.domain.domain.mesh.cellCount(), before.domain.mesh.cellCount());
  // Both limits: the cell limit first.
  o.maxCells = before.domain.mesh.cellCount() + 100;
  const Adapted b = adapt(grid, solution, o);
  EXPECT_EQ(b.report.stop, RefinementStop::CellLimit);
  EXPECT_GE(b.domain.domain.mesh.cellCount(), o.maxCells - 1);
  EXPECT_LE(b.domain.domain.mesh.cellCount(), o.maxCells);
}

TEST(Adaptation, MinMaxSwappingLeavesALocallyMinMaxOptimalMesh) {
  const Grid grid = channelGrid(500, SwapCriterion::MinMax);
  AdaptationOptions o;
  o.maxCells = 2500;
  o.criterion = SwapCriterion::MinMax;
  o.measure.ival = 4;
  const Adapted a = adapt(grid, sample(grid, frontField), o);
  expectValid(a.domain.domain.mesh);
  std::string first;
  EXPECT_EQ(test::countMinMaxViolationsExact(a.domain.domain.mesh, &first), 0u) << first;
}

TEST(Adaptation, ATinyMeasureEverywhereNeedsNoRefinement) {
  // An isentropic field: the entropy measures are at rounding level, so nothing is refined, with a maximum
  // error or with a cell limit alone.
  const Grid grid = channelGrid(400);
  const Field isentropic = [](const Point2& p) {
    const double rho = 1.0 + 0.3 * std::sin(p.x) * std::cos(2.0 * p.y);
    return conservedFromPrimitive(rho, 1.0 + p.y, 0.5 - 0.1 * p.x, std::pow(rho, kDefaultGamma),
                                  kDefaultGamma);
  };
  for (const int ival : {7, 8}) {
    for (const bool byCells : {false, true}) {
      AdaptationOptions o;
      o.measure.ival = ival;
      o.maxError = byCells ? 0.0 : 1e-9;
      o.maxCells = byCells ? 5000 : 0;
      const Adapted a = adapt(grid, sample(grid, isentropic), o);
      EXPECT_EQ(a.report.stop, RefinementStop::AtRoundingLevel) << ival;
      EXPECT_EQ(a.report.circumcentres + a.report.segmentSplits, 0u);
      EXPECT_EQ(a.domain.domain.mesh.cellCount(), grid.cellCount);
      EXPECT_LT(a.report.worst, 1e-12);
    }
  }
  // The density of the same field is not constant: it is refined.
  AdaptationOptions o;
  o.measure.ival = 6;
  o.maxCells = 1000;
  EXPECT_EQ(adapt(grid, sample(grid, isentropic), o).report.stop, RefinementStop::CellLimit);
}

class CancelAfter : public ProgressObserver {
 public:
  explicit CancelAfter(int calls) : left_(calls) {}
  void progress(std::string_view, std::size_t, std::size_t) override { --left_; }
  bool cancelRequested() const override { return left_ <= 0; }

 private:
  int left_;
};

TEST(Adaptation, ACancelledAdaptationKeepsAValidMeshAndItsSolution) {
  const Grid grid = channelGrid(500);
  const Solution solution = sample(grid, linearField);
  AdaptiveDomain d = adaptiveDomainFromGrid(grid, solution);
  const InputSolution input(d.domain.mesh, d.values);
  CancelAfter cancel(2);
  AdaptationOptions o;
  o.maxCells = 200000;
  o.observer = &cancel;
  EXPECT_THROW(adaptDomain(d.domain, d.values, input, o), OperationCancelled);
  expectValid(d.domain.mesh);
  ASSERT_EQ(d.values.size(), d.domain.mesh.vertexCount());
  EXPECT_GT(d.domain.mesh.cellCount(), 1000u);
  EXPECT_LT(d.domain.mesh.cellCount(), 200000u);
  for (VertexId v : cellVertices(d.domain.mesh))
    ASSERT_LT(difference(d.values[v], linearField(d.domain.mesh.point(v))), 1e-11) << v;
  // The grid of what was kept writes out with its solution.
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : d.domain.curves) curves.push_back(c.vertices);
  std::vector<VertexId> meshVertex;
  const Grid out = gridFromDomain(d.domain.mesh, curves, &meshVertex);
  const Solution written = solutionForGrid(solution, d.values, meshVertex);
  ASSERT_EQ(written.values.size(), out.points.size());
  for (std::size_t i = 0; i < out.points.size(); ++i)
    ASSERT_LT(difference(written.values[i], linearField(out.points[i])), 1e-11) << i;
}

TEST(Adaptation, SmoothingInterpolatesTheMovedVerticesAgain) {
  const Grid grid = channelGrid(500);
  const Solution solution = sample(grid, frontField);
  AdaptiveDomain d = adaptiveDomainFromGrid(grid, solution);
  const InputSolution input(d.domain.mesh, d.values);
  AdaptationOptions o;
  o.maxCells = 3000;
  adaptDomain(d.domain, d.values, input, o);
  const std::vector<Point2> before = d.domain.mesh.points();
  SmoothingOptions s;
  s.coefficient = 0.9;
  s.iterations = 3;
  smoothAdapted(d.domain.mesh, d.values, input, s);
  expectValid(d.domain.mesh);
  const std::vector<std::array<VertexId, 3>> cells = gridCellCorners(grid);
  std::size_t moved = 0;
  for (VertexId v : cellVertices(d.domain.mesh)) {
    const Point2& p = d.domain.mesh.point(v);
    if (p.x == before[v].x && p.y == before[v].y) continue;
    ++moved;
    const std::optional<Conserved> expected = oracleValue(grid, cells, solution.values, p);
    ASSERT_TRUE(expected);
    ASSERT_LT(difference(d.values[v], *expected), 1e-11) << v;
  }
  EXPECT_GT(moved, 500u);
}

TEST(Adaptation, ImpossibleRequestsAreRefused) {
  const Grid grid = channelGrid(200);
  const Solution solution = sample(grid, linearField);
  AdaptationOptions o;  // neither a maximum error nor a cell limit
  EXPECT_THROW(adapt(grid, solution, o), std::invalid_argument);
  o.maxCells = 1000;
  o.measure.power = -0.5;
  EXPECT_THROW(adapt(grid, solution, o), std::invalid_argument);
  Solution shorter = solution;
  shorter.values.pop_back();
  EXPECT_THROW(adaptiveDomainFromGrid(grid, shorter), std::invalid_argument);
}

}  // namespace
}  // namespace harley
