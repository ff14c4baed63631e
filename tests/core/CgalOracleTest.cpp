// CGAL as an independent oracle for point-cloud triangulation (MaxMin = Delaunay). For inputs in general
// position the Delaunay triangulation is unique, so our edge set must be exactly CGAL's
// (Delaunay_triangulation_2 over Exact_predicates_inexact_constructions_kernel: exact predicates, like ours).
// For cocircular inputs the triangulation is not unique: there we compare what is unique (vertex, cell and
// edge counts, the hull), check our mesh with CGAL-independent exact oracles, and require every edge on
// which the two programs differ to be a genuine tie (its two triangles cocircular, exactly), on both sides.
//
// CGAL is only a test dependency here; it is never linked into harley_core.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "geometry/Predicates.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"

namespace harley {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel>;
using Coord = std::pair<double, double>;
using Edge = std::pair<Coord, Coord>;
using EdgeSet = std::set<Edge>;

Edge makeEdge(Coord a, Coord b) {
  if (b < a) std::swap(a, b);
  return {a, b};
}

Coord coord(const Delaunay::Point& p) { return {p.x(), p.y()}; }

/// What CGAL says about a point set, reduced to plain coordinates.
struct CgalResult {
  std::size_t vertices = 0;
  std::size_t cells = 0;
  EdgeSet edges;
  std::set<Coord> hull;
  /// Finite edges with a finite triangle on both sides whose four corners are exactly cocircular.
  EdgeSet ties;
};

CgalResult cgalTriangulate(const std::vector<Point2>& points) {
  std::vector<Delaunay::Point> pts;
  pts.reserve(points.size());
  for (const Point2& p : points) pts.emplace_back(p.x, p.y);
  Delaunay dt;
  dt.insert(pts.begin(), pts.end());

  CgalResult r;
  r.vertices = dt.number_of_vertices();
  r.cells = dt.number_of_faces();
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const Delaunay::Face_handle f = e->first;
    const int i = e->second;
    const Edge edge = makeEdge(coord(f->vertex(f->cw(i))->point()), coord(f->vertex(f->ccw(i))->point()));
    r.edges.insert(edge);
    const Delaunay::Face_handle g = f->neighbor(i);
    if (dt.is_infinite(f) || dt.is_infinite(g)) continue;
    const Delaunay::Point& d = dt.mirror_vertex(f, i)->point();
    // CGAL's own exact predicate, so this side of the tie check does not rely on our engine.
    if (CGAL::side_of_oriented_circle(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point(),
                                      d) == CGAL::ON_ORIENTED_BOUNDARY)
      r.ties.insert(edge);
  }
  auto c = dt.incident_vertices(dt.infinite_vertex()), done = c;
  if (c != nullptr) {
    do {
      r.hull.insert(coord(c->point()));
    } while (++c != done);
  }
  return r;
}

/// Our real edges with a real triangle on both sides whose four corners are exactly cocircular (our exact
/// incircle predicate).
EdgeSet ourTies(const Mesh& mesh) {
  EdgeSet ties;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& T = mesh.triangle(t);
    if (T.hasInfinite()) continue;
    for (int i = 0; i < 3; ++i) {
      const Triangle& U = mesh.triangle(T.n[i]);
      if (U.hasInfinite()) continue;
      const Point2& d = mesh.point(U.v[U.neighbourIndex(t)]);
      if (incircle(mesh.point(T.v[0]), mesh.point(T.v[1]), mesh.point(T.v[2]), d) == 0) {
        const Point2& a = mesh.point(T.v[next3(i)]);
        const Point2& b = mesh.point(T.v[prev3(i)]);
        ties.insert(makeEdge({a.x, a.y}, {b.x, b.y}));
      }
    }
  }
  return ties;
}

EdgeSet minus(const EdgeSet& a, const EdgeSet& b) {
  EdgeSet d;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::inserter(d, d.end()));
  return d;
}

std::string describe(const EdgeSet& edges, std::size_t limit = 5) {
  std::ostringstream s;
  s.precision(17);
  std::size_t k = 0;
  for (const Edge& e : edges) {
    if (k++ == limit) {
      s << " ...";
      break;
    }
    s << " (" << e.first.first << ", " << e.first.second << ")-(" << e.second.first << ", " << e.second.second
      << ")";
  }
  return s.str();
}

const char* orderName(InsertionOrder o) { return o == InsertionOrder::Spatial ? "Spatial" : "File"; }

enum class Uniqueness {
  General,     ///< general position: the Delaunay triangulation is unique, edge sets must be equal
  Cocircular,  ///< ties exist: compare only what is unique, and require the differences to be ties
};

/// One input. The points are made by `points()` in the test body, not when the case is registered: the
/// cases are registered during static initialisation, which CTest's test discovery runs too, so a missing
/// data file there would abort discovery instead of failing one test with a message.
struct Case {
  std::string name;
  std::function<std::vector<Point2>()> points;
  Uniqueness uniqueness;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"uniform_10", [] { return test::uniformPoints(10, 101); }, Uniqueness::General});
  c.push_back({"uniform_100", [] { return test::uniformPoints(100, 202); }, Uniqueness::General});
  c.push_back({"uniform_10000", [] { return test::uniformPoints(10000, 303); }, Uniqueness::General});
  c.push_back({"uniform_100000", [] { return test::uniformPoints(100000, 404); }, Uniqueness::General});
  c.push_back(
      {"uniform_wide_10000", [] { return test::uniformPoints(10000, 505, -1e6, 1e6); }, Uniqueness::General});
  c.push_back(
      {"clusters_20000", [] { return test::gaussianClusters(20000, 50, 0.01, 606); }, Uniqueness::General});
  c.push_back({"clusters_tight_5000", [] { return test::gaussianClusters(5000, 5, 1e-6, 707); },
               Uniqueness::General});
  c.push_back({"offset_1e9_3000", [] { return test::offsetPoints(3000, 1e9, 808); }, Uniqueness::General});
  // Integer coordinates: the fixture has exactly cocircular quadruples, so it is compared tie-aware.
  c.push_back({"fixture_ukraine",
               [] { return test::readJsonPoints(test::testDataPath("delaunator-fixtures/ukraine.json")); },
               Uniqueness::Cocircular});
  c.push_back({"lattice_100", [] { return test::squareLattice(100); }, Uniqueness::Cocircular});
  c.push_back({"lattice_7", [] { return test::squareLattice(7); }, Uniqueness::Cocircular});
  c.push_back({"circle_500", [] { return test::circlePoints(500, 1.0); }, Uniqueness::Cocircular});
  c.push_back({"circle_64_r3", [] { return test::circlePoints(64, 3.0); }, Uniqueness::Cocircular});
  c.push_back({"exact_cocircular", [] { return test::exactCocircularPoints(); }, Uniqueness::Cocircular});
  // The same without its centre: 20 points exactly on one circle, every interior edge a tie.
  c.push_back({"exact_ring",
               [] {
                 std::vector<Point2> ring = test::exactCocircularPoints();
                 ring.pop_back();
                 return ring;
               },
               Uniqueness::Cocircular});
  return c;
}

class CgalOracle : public ::testing::TestWithParam<Case> {};

TEST_P(CgalOracle, MaxMinMatchesCgalDelaunay) {
  const Case& c = GetParam();
  const std::vector<Point2> points = c.points();
  RecordProperty("points", static_cast<int>(points.size()));
  const CgalResult cgal = cgalTriangulate(points);
  if (c.uniqueness == Uniqueness::General) {
    ASSERT_TRUE(cgal.ties.empty()) << "the input is not in general position; CGAL ties:"
                                   << describe(cgal.ties);
  }

  for (InsertionOrder order : {InsertionOrder::Spatial, InsertionOrder::File}) {
    SCOPED_TRACE(orderName(order));
    const PointCloudTriangulation r = triangulatePointCloud(points, {SwapCriterion::MaxMin, order, nullptr});
    const Mesh& mesh = r.mesh;
    std::string why;
    ASSERT_TRUE(mesh.isValid(&why)) << why;
    EXPECT_EQ(mesh.vertexCount(), cgal.vertices);
    EXPECT_EQ(mesh.cellCount(), cgal.cells);
    EXPECT_EQ(test::meshHull(mesh), cgal.hull);

    const EdgeSet ours = test::meshEdges(mesh);
    const EdgeSet onlyOurs = minus(ours, cgal.edges);
    const EdgeSet onlyCgal = minus(cgal.edges, ours);
    RecordProperty(std::string(orderName(order)) + "_edges", static_cast<int>(ours.size()));
    RecordProperty(std::string(orderName(order)) + "_cgal_ties", static_cast<int>(cgal.ties.size()));
    RecordProperty(std::string(orderName(order)) + "_edges_differing", static_cast<int>(onlyOurs.size()));
    if (c.uniqueness == Uniqueness::General) {
      EXPECT_TRUE(onlyOurs.empty() && onlyCgal.empty())
          << onlyOurs.size() << " edges only in ours:" << describe(onlyOurs) << "\n"
          << onlyCgal.size() << " edges only in CGAL's:" << describe(onlyCgal);
      EXPECT_EQ(ours.size(), cgal.edges.size());
    } else {
      EXPECT_EQ(test::delaunayViolation(mesh), "");
      EXPECT_EQ(ours.size(), cgal.edges.size());
      // Where the two differ, both must have chosen one diagonal of an exactly cocircular quadrilateral.
      const EdgeSet ties = ourTies(mesh);
      const EdgeSet unexplainedOurs = minus(onlyOurs, ties);
      const EdgeSet unexplainedCgal = minus(onlyCgal, cgal.ties);
      EXPECT_TRUE(unexplainedOurs.empty())
          << unexplainedOurs.size()
          << " of our edges are not CGAL's and not ties:" << describe(unexplainedOurs);
      EXPECT_TRUE(unexplainedCgal.empty())
          << unexplainedCgal.size()
          << " of CGAL's edges are not ours and not ties:" << describe(unexplainedCgal);
      // Every edge that is not a tie in either triangulation is forced, so both must have it.
      EXPECT_EQ(minus(ours, ties), minus(cgal.edges, cgal.ties));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Inputs, CgalOracle, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace harley
