// Boundary layers (issue 19: core/layers, pipeline/BoundaryLayers.h), checked apart from the mechanism: the
// first height from y+ against a hand computation; every layer's height, measured here as the distance
// between consecutive layer points, equal to y0 r^j to 1e-9; no folded cell by rational orientation; the
// layer's diagonals MinMax-optimal by the rational oracle; isValid() after every step; the fronts of two
// close elements stopping before they cross (rational segment intersection); the outer mesh meeting the
// minimum angle asked everywhere outside the layer (law of cosines in long double); bad requests refused
// naming the option and the curve.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <set>

#include "domain/DomainTriangulation.h"
#include "layers/FirstHeight.h"
#include "mesh/Connectivity.h"
#include "pipeline/BoundaryLayers.h"
#include "pipeline/Refine.h"
#include "size/SizeField.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/Shapes.h"
#include "util/Errors.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;

// NACA 0012 with the closed trailing edge (last coefficient -0.1036), 200 cosine-spaced segments a side:
// 400 straight segments, the way a HARLEY file gives the airfoil.
Curve naca0012() {
  const auto thickness = [](double x) {
    return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                  0.1036 * x * x * x * x);
  };
  const int n = 200;
  Curve c;
  for (int i = n; i >= 0; --i) {
    const double x = (1 - std::cos(std::numbers::pi * i / n)) / 2;
    c.push_back({x, thickness(x)});
  }
  for (int i = 1; i < n; ++i) {
    const double x = (1 - std::cos(std::numbers::pi * i / n)) / 2;
    c.push_back({x, -thickness(x)});
  }
  return c;
}

Domain makeDomain(const std::vector<Curve>& curves) {
  std::vector<bool> ccw;
  for (const Curve& c : curves) ccw.push_back(test::signedArea(c) > 0);
  return triangulateDomain(curves, ccw, {}, DomainOptions{});
}

int rationalOrientation(const Point2& a, const Point2& b, const Point2& c) {
  const mpq_class d =
      (mpq_class(b.x) - a.x) * (mpq_class(c.y) - a.y) - (mpq_class(b.y) - a.y) * (mpq_class(c.x) - a.x);
  return sgn(d);
}

// Closed segments p-q and r-s share a point (rational orientation and bounding boxes).
bool segmentsIntersect(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  if (std::max(p.x, q.x) < std::min(r.x, s.x) || std::max(r.x, s.x) < std::min(p.x, q.x) ||
      std::max(p.y, q.y) < std::min(r.y, s.y) || std::max(r.y, s.y) < std::min(p.y, q.y))
    return false;  // bounding boxes apart (exact comparisons)
  const int o1 = rationalOrientation(p, q, r), o2 = rationalOrientation(p, q, s);
  const int o3 = rationalOrientation(r, s, p), o4 = rationalOrientation(r, s, q);
  const auto inBox = [](const Point2& a, const Point2& b, const Point2& c) {
    return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
           c.y <= std::max(a.y, b.y);
  };
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && inBox(p, q, r)) || (o2 == 0 && inBox(p, q, s)) || (o3 == 0 && inBox(r, s, p)) ||
         (o4 == 0 && inBox(r, s, q));
}

long double distance(const Point2& a, const Point2& b) {
  const long double dx = (long double)b.x - a.x, dy = (long double)b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

// The angles of a cell in degrees by the law of cosines in long double.
std::array<long double, 3> angles(const Point2& a, const Point2& b, const Point2& c) {
  const long double la = distance(b, c), lb = distance(c, a), lc = distance(a, b);
  const auto angle = [](long double opp, long double s1, long double s2) {
    return std::acos(std::clamp((s1 * s1 + s2 * s2 - opp * opp) / (2 * s1 * s2), -1.0L, 1.0L)) * 180.0L /
           std::numbers::pi_v<long double>;
  };
  return {angle(la, lb, lc), angle(lb, lc, la), angle(lc, la, lb)};
}

pipeline::BoundaryLayerRequest nacaRequest() {
  pipeline::BoundaryLayerRequest r;
  r.walls = {1};
  r.yplus = pipeline::YPlusRequest{1.0, 6e6, 1.0};
  r.growth = 1.15;
  r.maxLayers = 30;
  r.maxLayersGiven = true;
  return r;
}

bool isLayerCell(const LayerCells& cells, const Mesh& m, TriangleId t) {
  const Triangle& T = m.triangle(t);
  return cells.contains(T.v[0], T.v[1], T.v[2]);
}

TEST(FirstLayerHeight, YPlusOneAtReynoldsSixMillionIsTheHandComputedHeight) {
  // By hand: log10(6e6) = 6.77815125, so 2 log10 Re - 0.65 = 12.9063025; its power -2.3 is
  // exp(-2.3 ln 12.9063025) = exp(-2.3 * 2.5577) = 2.78712e-3 = Cf; sqrt(Cf / 2) = 0.0373304; and
  // y0 = 1 * 1 / (6e6 * 0.0373304) = 4.46464e-6 chords.
  EXPECT_NEAR(flatPlateSkinFriction(6e6), 2.78712e-3, 1e-8);
  const double y0 = firstHeightForYPlus(1.0, 6e6, 1.0);
  EXPECT_NEAR(y0, 4.46464e-6, 1e-11);
  EXPECT_EQ(std::lround(y0 * 1e8), 446) << "4.46e-6 chords to three digits";
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", y0);
  EXPECT_STREQ(text, "4.465e-06");
  // Linear in y+ and in the reference length.
  EXPECT_DOUBLE_EQ(firstHeightForYPlus(2.0, 6e6, 3.0), 6.0 * y0);
}

TEST(BoundaryLayer, EveryLayerOnThePolylineAirfoilIsExactlyY0TimesRToTheJ) {
  Domain d = makeDomain({naca0012(), test::circleCurve(0.5, 0.0, 20.0, 64)});
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, nacaRequest(), nullptr);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  const long double y0 = 1.0L / (6e6L * std::sqrt(0.5L * std::pow(2.0L * std::log10(6e6L) - 0.65L, -2.3L)));
  EXPECT_NEAR(out.firstHeight / y0, 1.0L, 1e-12);
  ASSERT_EQ(out.vertexOf.size(), 1u);
  std::size_t full = 0, checked = 0;
  for (const std::vector<VertexId>& column : out.vertexOf[0]) {
    const Point2 wall = d.mesh.point(column[0]);
    long double sum = 0;
    for (std::size_t j = 1; j < column.size(); ++j) {
      const long double expected = y0 * std::pow(1.15L, (long double)(j - 1));
      const long double height = distance(d.mesh.point(column[j - 1]), d.mesh.point(column[j]));
      ASSERT_NEAR(height / expected, 1.0L, 1e-9)
          << "layer " << j - 1 << " at (" << wall.x << ", " << wall.y << ")";
      sum += expected;
      // On one straight normal: the distance from the wall is the sum of the heights below.
      ASSERT_NEAR(distance(wall, d.mesh.point(column[j])) / sum, 1.0L, 1e-9);
      ++checked;
    }
    if (column.size() == 31) ++full;
  }
  EXPECT_GE(full, out.vertexOf[0].size() * 9 / 10) << "most of the airfoil grows all 30 layers";
  EXPECT_GT(checked, 10000u);
}

// A size field of one size everywhere: every front stops below the first layer as high as it (or at 30).
class UniformSize final : public SizeField {
 public:
  explicit UniformSize(double h) : h_(h) {}
  double sizeAt(const Point2&) const override { return h_; }

 private:
  double h_;
};

TEST(BoundaryLayer, FrontsStopWhereTheirCellsReachTheOuterSize) {
  Domain d = makeDomain({naca0012(), test::circleCurve(0.5, 0.0, 20.0, 64)});
  const UniformSize size(1e-4);
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, nacaRequest(), &size);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  // Layer j is y0 1.15^j high: the first at least 1e-4 high is j = ceil(log(1e-4 / y0) / log 1.15) = 23.
  const double y0 = out.firstHeight;
  std::size_t first = 0;
  while (y0 * std::pow(1.15, (double)first) < 1e-4) ++first;
  EXPECT_EQ(first, 23u);
  std::size_t atSize = 0;
  for (const std::vector<VertexId>& column : out.vertexOf[0]) {
    EXPECT_LE(column.size() - 1, first);
    atSize += column.size() - 1 == first ? 1 : 0;
  }
  EXPECT_GE(atSize, out.vertexOf[0].size() * 9 / 10);
  EXPECT_EQ(out.walls[0].mostLayers, first);
  EXPECT_GE(out.walls[0].stopped[static_cast<std::size_t>(LayerStop::OuterSize)], atSize);
}

TEST(BoundaryLayer, TheSharpTrailingEdgeGetsAFan) {
  Domain d = makeDomain({naca0012(), test::circleCurve(0.5, 0.0, 20.0, 64)});
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, nacaRequest(), nullptr);
  VertexId tail = kNoId;
  for (VertexId v = 0; v < d.mesh.vertexCount(); ++v)  // the trailing edge: the airfoil's point at x = 1
    if (d.mesh.point(v).x == 1.0) tail = v;
  ASSERT_NE(tail, kNoId);
  std::size_t fan = 0, grown = 0;
  for (const std::vector<VertexId>& column : out.vertexOf[0])
    if (column[0] == tail) {
      ++fan;
      grown += column.size() > 1 ? 1 : 0;
    }
  // The trailing edge's wedge between its two segments is about 16.6 degrees, so the wall turns by about
  // 163.4 there; 12 fan cells per pi (the default) make ceil(163.4 / 15) = 11 cells, 12 columns.
  const Curve airfoil = naca0012();
  const Point2 up = airfoil[1], down = airfoil.back(), te = airfoil[0];
  const long double wedge = std::acos(((up.x - te.x) * (long double)(down.x - te.x) +
                                       (up.y - te.y) * (long double)(down.y - te.y)) /
                                      (distance(te, up) * distance(te, down))) *
                            180 / std::numbers::pi_v<long double>;
  EXPECT_NEAR(wedge, 16.6, 0.2);
  EXPECT_EQ(fan, static_cast<std::size_t>(std::ceil((180 - wedge) / 15)) + 1);
  EXPECT_EQ(grown, fan) << "every fan column grows layers";
}

TEST(BoundaryLayer, NoCellFoldsTheDiagonalsAreMinMaxAndTheOuterMeshMeetsTheMinimumAngle) {
  Domain d = makeDomain({naca0012(), test::circleCurve(0.5, 0.0, 20.0, 64)});
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, nacaRequest(), nullptr);
  pipeline::RefineRequest refine;
  refine.options.measure = ShapeMeasure::MinAngle;
  refine.options.target = 25.0;
  refine.layerCells = out.cells;
  const RefinementReport report = pipeline::refine(d, nullptr, refine).report;
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  EXPECT_TRUE(report.targetReached) << report.stopReason;

  const Mesh& m = d.mesh;
  std::size_t layerCells = 0, outerCells = 0, folded = 0, minMaxViolations = 0;
  long double smallestOuter = 180, largestLayer = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    const Point2 a = m.point(T.v[0]), b = m.point(T.v[1]), c = m.point(T.v[2]);
    if (rationalOrientation(a, b, c) <= 0) ++folded;
    const std::array<long double, 3> angle = angles(a, b, c);
    if (isLayerCell(*out.cells, m, t)) {
      ++layerCells;
      largestLayer = std::max({largestLayer, angle[0], angle[1], angle[2]});
      for (int i = 0; i < 3; ++i) {  // a free edge between two layer cells is a diagonal: MinMax-optimal
        const TriangleId u = T.n[i];
        if (m.isConstrained(t, i) || !m.isCell(u) || !isLayerCell(*out.cells, m, u)) continue;
        const Triangle& U = m.triangle(u);
        const Point2 far = m.point(U.v[U.neighbourIndex(t)]);
        if (test::minMaxSwapImprovesExact(m.point(T.v[i]), m.point(T.v[(i + 1) % 3]),
                                          m.point(T.v[(i + 2) % 3]), far))
          ++minMaxViolations;
      }
    } else {
      ++outerCells;
      smallestOuter = std::min({smallestOuter, angle[0], angle[1], angle[2]});
    }
  }
  EXPECT_EQ(folded, 0u);
  EXPECT_EQ(minMaxViolations, 0u);
  EXPECT_EQ(layerCells, out.cells->cells.size()) << "refinement left every layer cell as it was";
  EXPECT_GT(layerCells, 20000u);
  EXPECT_GT(outerCells, 1000u);
  EXPECT_GE(smallestOuter, 25.0L - 1e-9L) << "outside the layer every cell meets the minimum angle";
  EXPECT_LT(largestLayer, 99.0L) << "no near-180-degree angle in the stretched cells (Gmsh's field: 99.0)";
  // The outcome's statistics (layers/LayerStatistics.h) say what this test measured.
  const LayerStatistics& st = out.statistics;
  EXPECT_EQ(st.cells, layerCells);
  EXPECT_NEAR(st.largestAngle, (double)largestLayer, 1e-6);
  EXPECT_NEAR(st.firstHeightMin / out.firstHeight, 1.0, 1e-9);
  EXPECT_NEAR(st.firstHeightMax / out.firstHeight, 1.0, 1e-9);
  EXPECT_NEAR(st.growthMin, 1.15, 1e-6);
  EXPECT_NEAR(st.growthMax, 1.15, 1e-6);
  EXPECT_LE(st.largestAngle99, st.largestAngle);
  std::printf("layer cells %zu, largest angle %.2Lf; outer cells %zu, smallest angle %.2Lf\n", layerCells,
              largestLayer, outerCells, smallestOuter);
}

// With a size field outside the layer, refinement is followed by the size smoothing (refine/SizeSmoothing.h):
// it moves no layer vertex (all are ends of the layer's constrained sides) and swaps no diagonal, so every
// layer cell is there as grown, its diagonal still MinMax-optimal, and no cell folds.
TEST(BoundaryLayer, TheSizeSmoothingLeavesTheLayerAsItWas) {
  Domain d = makeDomain({naca0012(), test::circleCurve(0.5, 0.0, 20.0, 64)});
  const auto size = std::make_shared<UniformSize>(0.5);
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, nacaRequest(), size.get());
  std::vector<Point2> grown;
  for (const auto& column : out.vertexOf[0])
    for (VertexId v : column) grown.push_back(d.mesh.point(v));
  pipeline::RefineRequest refine;
  refine.sizeField = size;
  refine.layerCells = out.cells;
  ASSERT_GT(refine.sizeSmoothingSweeps, 0);
  pipeline::refine(d, nullptr, refine);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  const Mesh& m = d.mesh;
  std::size_t k = 0;
  for (const auto& column : out.vertexOf[0])
    for (VertexId v : column) ASSERT_EQ(m.point(v), grown[k++]) << "layer vertex " << v;
  std::size_t layerCells = 0, folded = 0, minMaxViolations = 0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    if (rationalOrientation(m.point(T.v[0]), m.point(T.v[1]), m.point(T.v[2])) <= 0) ++folded;
    if (!isLayerCell(*out.cells, m, t)) continue;
    ++layerCells;
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = T.n[i];
      if (m.isConstrained(t, i) || !m.isCell(u) || !isLayerCell(*out.cells, m, u)) continue;
      const Triangle& U = m.triangle(u);
      if (test::minMaxSwapImprovesExact(m.point(T.v[i]), m.point(T.v[(i + 1) % 3]), m.point(T.v[(i + 2) % 3]),
                                        m.point(U.v[U.neighbourIndex(t)])))
        ++minMaxViolations;
    }
  }
  EXPECT_EQ(folded, 0u);
  EXPECT_EQ(minMaxViolations, 0u);
  EXPECT_EQ(layerCells, out.cells->cells.size());
}

TEST(BoundaryLayer, FrontsOfTwoCloseElementsStopBeforeCrossing) {
  // Two discs of radius 0.5, 0.02 apart; layers 0.18 thick would cross the gap nine times over.
  Domain d = makeDomain({test::circleCurve(0.0, 0.0, 0.5, 96), test::circleCurve(1.02, 0.0, 0.5, 96),
                         test::circleCurve(0.5, 0.0, 6.0, 64)});
  pipeline::BoundaryLayerRequest r;
  r.walls = {1, 2};
  r.firstHeight = 1e-3;
  r.growth = 1.2;
  r.maxLayers = 20;
  r.maxLayersGiven = true;
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, r, nullptr);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  ASSERT_EQ(out.vertexOf.size(), 2u);
  // Every edge of one element's layer (along its normals and across them) against every edge of the
  // other's, and every layer point outside the other disc's polygon by its own distance.
  const auto edges = [&](std::size_t w) {
    std::vector<std::pair<Point2, Point2>> e;
    const auto& columns = out.vertexOf[w];
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto& next = columns[(c + 1) % columns.size()];
      for (std::size_t j = 0; j < columns[c].size(); ++j) {
        if (j + 1 < columns[c].size())
          e.push_back({d.mesh.point(columns[c][j]), d.mesh.point(columns[c][j + 1])});
        if (j < next.size()) e.push_back({d.mesh.point(columns[c][j]), d.mesh.point(next[j])});
      }
    }
    return e;
  };
  const auto a = edges(0), b = edges(1);
  std::size_t crossings = 0;
  for (const auto& [p, q] : a)
    for (const auto& [s, t] : b)
      if (segmentsIntersect(p, q, s, t)) ++crossings;
  EXPECT_EQ(crossings, 0u);
  // The fronts facing the gap stopped short; those facing away grew all 20 layers.
  std::size_t facingShort = 0, awayFull = 0, away = 0;
  for (const auto& column : out.vertexOf[0]) {
    const Point2 p = d.mesh.point(column[0]);
    if (p.x > 0.49) facingShort += column.size() < 21 ? 1 : 0;
    if (p.x < -0.2) {
      ++away;
      awayFull += column.size() == 21 ? 1 : 0;
    }
  }
  EXPECT_GT(facingShort, 0u);
  EXPECT_EQ(awayFull, away);
  // And the gap between the two fronts' tops is open where they face each other.
  const auto top = [&](std::size_t w) {
    Point2 best = d.mesh.point(out.vertexOf[w][0].back());
    for (const auto& column : out.vertexOf[w]) {
      const Point2 p = d.mesh.point(column.back());
      if (std::abs(p.y) < 1e-9 || (w == 0 ? p.x > best.x : p.x < best.x)) best = p;
    }
    return best;
  };
  EXPECT_LT(top(0).x, top(1).x);
}

TEST(BoundaryLayer, FrontsStopBelowAnInteriorPointOfTheInput) {
  // A disc of radius 0.5 with an interior point of the input 0.02 off its wall; layers 0.18 thick.
  const std::vector<Curve> curves{test::circleCurve(0.0, 0.0, 0.5, 96), test::circleCurve(0.0, 0.0, 6.0, 64)};
  const std::vector<Point2> interior{{0.52, 0.001}};
  Domain d = triangulateDomain(curves, {true, true}, interior, DomainOptions{});
  ASSERT_EQ(d.interiorInserted, 1u);
  pipeline::BoundaryLayerRequest r;
  r.walls = {1};
  r.firstHeight = 1e-3;
  r.growth = 1.2;
  r.maxLayers = 20;
  r.maxLayersGiven = true;
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, r, nullptr);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  VertexId point = kNoId;
  for (VertexId v = 0; v < d.mesh.vertexCount(); ++v)
    if (d.mesh.point(v) == interior[0]) point = v;
  ASSERT_NE(point, kNoId);
  // The point is a corner of no layer cell and inside none (rational orientation against every cell).
  for (const std::array<VertexId, 3>& cell : out.cells->cells) {
    ASSERT_TRUE(cell[0] != point && cell[1] != point && cell[2] != point);
    Point2 p[3] = {d.mesh.point(cell[0]), d.mesh.point(cell[1]), d.mesh.point(cell[2])};
    if (rationalOrientation(p[0], p[1], p[2]) < 0) std::swap(p[1], p[2]);
    const bool inside = rationalOrientation(p[0], p[1], interior[0]) >= 0 &&
                        rationalOrientation(p[1], p[2], interior[0]) >= 0 &&
                        rationalOrientation(p[2], p[0], interior[0]) >= 0;
    ASSERT_FALSE(inside);
  }
  std::size_t full = 0;
  for (const auto& column : out.vertexOf[0]) full += column.size() == 21 ? 1 : 0;
  EXPECT_LT(full, out.vertexOf[0].size()) << "the fronts at the point stopped";
  EXPECT_GE(full, out.vertexOf[0].size() * 3 / 4) << "the others grew all 20 layers";
}

// Layers on every curve of the hard shapes (spikes of a few degrees, a slit 1e-3 wide, rings of holes 1e-3
// apart, a coastline, glyphs), thick enough to meet each other: the mesh stays valid, no layer cell folds
// (rational orientation), refinement outside leaves every layer cell as it was, and the layer grows.
TEST(BoundaryLayer, HardShapesWithLayersOnEveryCurve) {
  std::vector<test::Shape> shapes{test::spikyPolygon(40, 7), test::slitDomain(), test::nestedHoles(2),
                                  test::coastline(5, 3),     test::glyph('A'),   test::glyph('E'),
                                  test::glyph('O')};
  for (const test::Shape& shape : shapes) {
    SCOPED_TRACE(shape.name);
    Domain d = triangulateDomain(shape.curves, test::orientations(shape), shape.interior, DomainOptions{});
    pipeline::BoundaryLayerRequest r;
    for (std::size_t k = 1; k <= shape.curves.size(); ++k) r.walls.push_back(k);
    r.firstHeight = 2e-3;
    r.growth = 1.2;
    r.maxLayers = 15;
    r.maxLayersGiven = true;
    const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, r, nullptr);
    std::string why;
    ASSERT_TRUE(d.mesh.isValid(&why)) << why;
    std::size_t points = 0;
    for (const pipeline::WallLayerSummary& w : out.walls) points += w.points;
    EXPECT_GT(points, 0u);
    pipeline::RefineRequest refine;
    refine.options.target = 2.0;
    refine.options.maxCells = 200000;
    refine.layerCells = out.cells;
    pipeline::refine(d, nullptr, refine);
    ASSERT_TRUE(d.mesh.isValid(&why)) << why;
    for (const std::array<VertexId, 3>& cell : out.cells->cells) {
      const EdgeRef e = findEdge(d.mesh, cell[0], cell[1]);
      ASSERT_TRUE(e.found());
    }
    std::size_t kept = 0;
    for (TriangleId t = 0; t < d.mesh.triangleSlotCount(); ++t)
      if (d.mesh.isCell(t) && isLayerCell(*out.cells, d.mesh, t)) {
        ++kept;
        const Triangle& T = d.mesh.triangle(t);
        ASSERT_GT(rationalOrientation(d.mesh.point(T.v[0]), d.mesh.point(T.v[1]), d.mesh.point(T.v[2])), 0);
      }
    EXPECT_EQ(kept, out.cells->cells.size());
  }
}

TEST(BoundaryLayer, BadRequestsNameTheOptionAndTheCurve) {
  const auto message = [](pipeline::BoundaryLayerRequest r) -> std::string {
    Domain d = makeDomain({test::circleCurve(0.0, 0.0, 0.5, 48), test::circleCurve(1.02, 0.0, 0.5, 48),
                           test::circleCurve(0.5, 0.0, 6.0, 64)});
    try {
      pipeline::growBoundaryLayers(d, r, nullptr);
    } catch (const ImpossibleRequest& e) {
      return e.what();
    }
    return "(accepted)";
  };
  pipeline::BoundaryLayerRequest ok;
  ok.walls = {1};
  ok.firstHeight = 1e-3;
  EXPECT_EQ(message(ok), "(accepted)");
  pipeline::BoundaryLayerRequest r = ok;
  r.firstHeight = 0.0;
  EXPECT_EQ(message(r), "--first-height 0: the height must be positive");
  r.firstHeight = -1e-3;
  EXPECT_EQ(message(r), "--first-height -0.001: the height must be positive");
  r = ok;
  r.growth = 0.9;
  EXPECT_EQ(message(r), "--growth 0.9: the growth ratio must be at least 1");
  r = ok;
  r.walls = {4};
  EXPECT_EQ(message(r), "--layers 4: there is no curve 4 (the input has 3 curves)");
  r = ok;
  r.firstHeight.reset();
  EXPECT_EQ(message(r),
            "--layers needs --first-height H, or --yplus Y with --reynolds RE and --ref-length L");
  r.yplus = pipeline::YPlusRequest{1.0, 6e6, 0.0};
  EXPECT_EQ(message(r), "--ref-length 0: the reference length must be positive");
  r = ok;
  r.walls = {2};
  r.thickness = 0.05;
  r.thicknessGiven = true;
  EXPECT_EQ(message(r).substr(0, 58), "--layer-thickness 0.05: the layer cannot fit on curve 2: a");
  r = ok;
  r.firstHeight = 0.5;
  EXPECT_EQ(message(r), "--first-height 0.5: the first layer (0.5 high) does not fit anywhere on curve 1");
}

}  // namespace
}  // namespace harley
