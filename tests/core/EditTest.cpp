// The edits of core/edit one by one: what each does, what it refuses (the domain unchanged bit for bit),
// what it keeps of the swap criterion, and that undo and redo give back exactly the meshes there were.
#include <gtest/gtest.h>

#include "EditTestSupport.h"
#include "solution/FlowState.h"
#include "support/MeshChecks.h"

namespace harley::test::edit {
namespace {

// The domain after an edit: a valid mesh, valid curves, a grid that reads back, the field exact.
void expectSound(const Domain& d, const std::vector<double>& values) {
  EXPECT_EQ(validity(d.mesh), "");
  EXPECT_EQ(curveProblem(d), "");
  EXPECT_EQ(gridProblem(d), "");
  EXPECT_EQ(fieldProblem(d.mesh, values), "");
}

struct Fixture {
  explicit Fixture(Domain domain, SwapCriterion criterion = SwapCriterion::MaxMin)
      : d(std::move(domain)), values(fieldValues(d.mesh)), attribute(values), editor(d, criterion) {
    editor.attach(attribute);
  }
  DomainImage snap() const { return image(d, &values); }
  // Undo then redo the step: the images before and after must come back exactly.
  void roundTrip(const EditResult& r, const DomainImage& before) {
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_TRUE(r.step);
    const DomainImage after = snap();
    editor.undo(*r.step);
    EXPECT_TRUE(snap() == before) << "undo of " << editKindName(r.kind) << " did not restore the mesh";
    EXPECT_EQ(validity(d.mesh), "");
    editor.redo(*r.step);
    EXPECT_TRUE(snap() == after) << "redo of " << editKindName(r.kind) << " did not give the same mesh";
  }
  Domain d;
  std::vector<double> values;
  VectorAttribute<double> attribute;
  DomainEditor editor;
};

TEST(EditInsert, InsideACellKeepsTheConstrainedDelaunayPropertyAndUndoes) {
  Fixture f(squareDomain(SwapCriterion::MaxMin));
  ASSERT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
  const DomainImage before = f.snap();
  const std::size_t cells = f.d.mesh.cellCount();
  const EditResult r = f.editor.insertVertex({0.3141, 0.2718});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.vertex, before.points.size());
  EXPECT_EQ(f.d.mesh.point(r.vertex), (Point2{0.3141, 0.2718}));
  EXPECT_EQ(f.d.mesh.cellCount(), cells + 2);
  EXPECT_EQ(r.changes.verticesAdded, std::vector<VertexId>{r.vertex});
  EXPECT_EQ(r.curve, kNoId);
  expectSound(f.d, f.values);
  EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
  // Every triangle slot whose content differs is listed as changed.
  for (TriangleId t = 0; t < f.d.mesh.triangleSlotCount(); ++t) {
    const bool differs = t >= before.triangles.size() || f.d.mesh.triangle(t).v != before.triangles[t].v ||
                         f.d.mesh.triangle(t).n != before.triangles[t].n;
    if (differs) {
      EXPECT_TRUE(std::binary_search(r.changes.trianglesChanged.begin(), r.changes.trianglesChanged.end(), t))
          << "slot " << t;
    }
  }
  f.roundTrip(r, before);
}

TEST(EditInsert, OnABoundarySegmentBecomesACurvePointInOrder) {
  Fixture f(holeyDomain(SwapCriterion::MaxMin));
  // The midpoint of a segment of the first hole.
  const std::vector<VertexId> hole = f.d.curves[0].vertices;
  const VertexId a = hole[2], b = hole[3];
  const Point2 pa = f.d.mesh.point(a), pb = f.d.mesh.point(b);
  const Point2 m{0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y)};
  const DomainImage before = f.snap();
  const EditResult r = f.editor.insertVertex(m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.curve, 0u);
  const std::vector<VertexId>& c = f.d.curves[0].vertices;
  ASSERT_EQ(c.size(), hole.size() + 1);
  EXPECT_EQ(c[2], a);
  EXPECT_EQ(c[3], r.vertex);
  EXPECT_EQ(c[4], b);
  expectSound(f.d, f.values);
  EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
  f.roundTrip(r, before);
}

TEST(EditInsert, RefusalsLeaveTheDomainUnchanged) {
  Fixture f(holeyDomain(SwapCriterion::MaxMin));
  const DomainImage before = f.snap();
  const Point2 existing = f.d.mesh.point(f.d.curves[0].vertices[0]);
  const struct {
    Point2 p;
    EditRefusal why;
  } cases[] = {
      {{5.0, 5.0}, EditRefusal::OutsideDomain},          // beyond the outer curve, inside the box
      {{-0.05, 0.0}, EditRefusal::OutsideDomain},        // inside the first hole
      {existing, EditRefusal::OnExistingVertex},         // a curve point
      {{std::nan(""), 0.0}, EditRefusal::InvalidPoint},  // not a number
      {{1e300, 0.0}, EditRefusal::OutsideDomain},        // beyond the box
  };
  for (const auto& c : cases) {
    const EditResult r = f.editor.insertVertex(c.p);
    EXPECT_EQ(r.refusal, c.why) << r.message;
    EXPECT_FALSE(r.step);
    EXPECT_FALSE(r.message.empty());
    EXPECT_TRUE(f.snap() == before) << "refused insertion at " << c.p.x << ", " << c.p.y
                                    << " changed the mesh";
  }
}

TEST(EditDelete, AnInteriorVertexCompactsAndKeepsTheCriterion) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    Fixture f(squareDomain(criterion), criterion);
    const VertexId v = interiorVertexNear(f.d, {0.4, 0.6});
    ASSERT_NE(v, kNoId);
    const Point2 gone = f.d.mesh.point(v);
    const VertexId last = static_cast<VertexId>(f.d.mesh.vertexCount() - 1);
    const Point2 lastPoint = f.d.mesh.point(last);
    const std::size_t cells = f.d.mesh.cellCount();
    const DomainImage before = f.snap();
    const EditResult r = f.editor.deleteVertex(v);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(f.d.mesh.vertexCount(), before.points.size() - 1);
    EXPECT_EQ(f.d.mesh.cellCount(), cells - 2);
    EXPECT_EQ(r.changes.verticesRemoved, std::vector<VertexId>{v});
    if (v != last) {
      ASSERT_EQ(r.changes.verticesRenumbered.size(), 1u);
      EXPECT_EQ(r.changes.verticesRenumbered[0].from, last);
      EXPECT_EQ(r.changes.verticesRenumbered[0].to, v);
      EXPECT_EQ(f.d.mesh.point(v), lastPoint);
    }
    for (const Point2& p : f.d.mesh.points()) EXPECT_FALSE(p == gone);
    expectSound(f.d, f.values);
    if (criterion == SwapCriterion::MaxMin) {
      EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
    } else {
      EXPECT_EQ(countMinMaxViolationsExact(f.d.mesh), 0u);
    }
    f.roundTrip(r, before);
  }
}

// The centre of a 400-gon is joined to every corner: its cavity is the whole polygon, every corner on one
// circle (the ear clipping takes O(n^2) work, and the Delaunay test ties everywhere).
TEST(EditDelete, AVertexOfVeryHighDegree) {
  std::vector<Point2> circle;
  for (int i = 0; i < 400; ++i)
    circle.push_back({std::cos(2 * std::numbers::pi * i / 400), std::sin(2 * std::numbers::pi * i / 400)});
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    DomainOptions options;
    options.criterion = criterion;
    Fixture f(triangulateDomain({circle}, {true}, std::vector<Point2>{{0.0, 0.0}}, options), criterion);
    const VertexId centre = f.editor.nearestVertex({0, 0});
    std::size_t degree = 0;
    forEachTriangleAround(f.d.mesh, centre, [&](TriangleId, int) { ++degree; });
    const DomainImage before = f.snap();
    const EditResult r = f.editor.deleteVertex(centre);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(f.d.mesh.cellCount(), 398u);
    expectSound(f.d, f.values);
    if (criterion == SwapCriterion::MaxMin) {
      EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
    } else {
      EXPECT_EQ(countMinMaxViolationsExact(f.d.mesh), 0u);
    }
    f.roundTrip(r, before);
    EXPECT_GT(degree, 20u);
  }
}

TEST(EditDelete, FixedVerticesAndMissingOnesAreRefused) {
  Fixture f(squareDomain(SwapCriterion::MaxMin));
  const DomainImage before = f.snap();
  // The box corners: the vertices of the ghosts.
  const TriangleId g = f.d.mesh.vertexTriangle(kInfiniteVertex);
  const Triangle& G = f.d.mesh.triangle(g);
  const VertexId corner = G.v[0] == kInfiniteVertex ? G.v[1] : G.v[0];
  EXPECT_EQ(f.editor.deleteVertex(corner).refusal, EditRefusal::FixedVertex);
  EXPECT_EQ(f.editor.moveVertex(corner, {0.5, 0.5}).refusal, EditRefusal::FixedVertex);
  EXPECT_EQ(f.editor.deleteVertex(static_cast<VertexId>(before.points.size())).refusal,
            EditRefusal::NoSuchVertex);
  EXPECT_TRUE(f.snap() == before);
}

// A square whose corner (1, 1) can go only while no vertex is in the half of it beyond the diagonal.
TEST(EditDelete, CurvePointsOnlyWhereTheCurveStaysValidAndNeverTheLastThree) {
  Domain d = triangulateDomain({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {true},
                               std::vector<Point2>{{0.2, 0.3}, {0.9, 0.8}}, {});
  Fixture f(std::move(d));
  const VertexId corner = f.d.curves[0].vertices[2];
  ASSERT_EQ(f.d.mesh.point(corner), (Point2{1, 1}));
  DomainImage before = f.snap();
  EditResult r = f.editor.deleteVertex(corner);
  EXPECT_EQ(r.refusal, EditRefusal::CurveWouldBreak) << r.message;  // (0.9, 0.8) would be cut off
  EXPECT_TRUE(f.snap() == before);

  // Without that point the corner goes; the curve is then a triangle, whose points all stay.
  const VertexId inner = f.editor.nearestVertex({0.9, 0.8});
  ASSERT_EQ(f.d.mesh.point(inner), (Point2{0.9, 0.8}));
  ASSERT_TRUE(f.editor.deleteVertex(inner).ok());
  const VertexId corner2 = f.editor.nearestVertex({1, 1});
  ASSERT_EQ(f.d.mesh.point(corner2), (Point2{1, 1}));
  before = f.snap();
  // A corner: refused as changing the domain unless forced (EditShapeTest checks that rule).
  r = f.editor.deleteVertex(corner2);
  EXPECT_EQ(r.refusal, EditRefusal::ChangesDomain) << r.message;
  EXPECT_TRUE(f.snap() == before);
  r = f.editor.deleteVertex(corner2, DeleteOptions{true});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.curve, 0u);
  ASSERT_EQ(f.d.curves[0].vertices.size(), 3u);
  expectSound(f.d, f.values);
  EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
  f.roundTrip(r, before);
  const DomainImage triangle = f.snap();
  for (VertexId v : f.d.curves[0].vertices) {
    const EditResult t = f.editor.deleteVertex(v);
    EXPECT_EQ(t.refusal, EditRefusal::CurveTooShort) << t.message;
  }
  EXPECT_TRUE(f.snap() == triangle);
}

TEST(EditDelete, ASplitPointOfAStraightSegmentGivesBackTheSegment) {
  Fixture f(holeyDomain(SwapCriterion::MaxMin));
  const auto segmentsBefore = triangleSet(f.d.mesh).second;
  const std::vector<VertexId> curve = f.d.curves.back().vertices;
  // Split a segment, then delete the split point: the curve and its segments are the old ones again.
  const Point2 a = f.d.mesh.point(curve[0]), b = f.d.mesh.point(curve[1]);
  EditResult r = f.editor.insertVertex({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
  ASSERT_TRUE(r.ok()) << r.message;
  const DomainImage before = f.snap();
  r = f.editor.deleteVertex(r.vertex);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.curve, f.d.curves.size() - 1);
  EXPECT_EQ(triangleSet(f.d.mesh).second, segmentsBefore);
  expectSound(f.d, f.values);
  EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
  f.roundTrip(r, before);
}

TEST(EditMove, AnInteriorVertexKeepsTheCriterionWhenReoptimised) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    Fixture f(squareDomain(criterion), criterion);
    const VertexId v = interiorVertexNear(f.d, {0.5, 0.5});
    // Towards a neighbour, a third of the way.
    const VertexId w = f.d.mesh.triangle(f.d.mesh.vertexTriangle(v)).v[0] == v
                           ? f.d.mesh.triangle(f.d.mesh.vertexTriangle(v)).v[1]
                           : f.d.mesh.triangle(f.d.mesh.vertexTriangle(v)).v[0];
    const Point2 p = f.d.mesh.point(v), q = f.d.mesh.point(w);
    const Point2 to{p.x + (q.x - p.x) / 3.0, p.y + (q.y - p.y) / 3.0};
    const DomainImage before = f.snap();
    const EditResult r = f.editor.moveVertex(v, to);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(f.d.mesh.point(v), to);
    EXPECT_EQ(r.changes.verticesMoved, std::vector<VertexId>{v});
    expectSound(f.d, f.values);
    if (criterion == SwapCriterion::MaxMin) {
      EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
    } else {
      EXPECT_EQ(countMinMaxViolationsExact(f.d.mesh), 0u);
    }
    f.roundTrip(r, before);
  }
}

TEST(EditMove, WithoutReoptimisingOnlyEdgesRoundTheVertexMayBreakDelaunay) {
  Fixture f(squareDomain(SwapCriterion::MaxMin));
  const VertexId v = interiorVertexNear(f.d, {0.5, 0.5});
  MoveOptions keep;
  keep.reoptimise = false;
  // Several moves of growing length; take those the editor accepts.
  const Point2 p = f.d.mesh.point(v);
  for (double step : {0.005, 0.01, 0.02, 0.04}) {
    const DomainImage before = f.snap();
    const std::vector<Triangle> triangles = f.d.mesh.triangles();
    const EditResult r = f.editor.moveVertex(v, {p.x + step, p.y - step / 2}, keep);
    if (!r.ok()) {
      EXPECT_TRUE(f.snap() == before);
      continue;
    }
    EXPECT_EQ(f.d.mesh.triangles().size(), triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) EXPECT_EQ(f.d.mesh.triangles()[t].v, triangles[t].v);
    expectSound(f.d, f.values);
    // Every non-Delaunay edge has v in its quadrilateral: one end, or the apex of a triangle beside it.
    for (const auto& [a, b] : nonDelaunayEdges(f.d.mesh)) {
      const EdgeRef e = findEdge(f.d.mesh, a, b);
      const Triangle& T = f.d.mesh.triangle(e.triangle);
      const Triangle& U = f.d.mesh.triangle(T.n[e.index]);
      EXPECT_TRUE(a == v || b == v || T.v[e.index] == v || U.v[U.neighbourIndex(e.triangle)] == v)
          << "edge " << a << "-" << b;
    }
    f.roundTrip(r, before);
  }
}

TEST(EditMove, FoldsAreRefusedAndTheMeshIsUnchanged) {
  Fixture f(squareDomain(SwapCriterion::MaxMin));
  const VertexId v = interiorVertexNear(f.d, {0.5, 0.5});
  const DomainImage before = f.snap();
  EditResult r = f.editor.moveVertex(v, {0.02, 0.97});  // far across the mesh
  EXPECT_EQ(r.refusal, EditRefusal::WouldFoldCell) << r.message;
  EXPECT_TRUE(f.snap() == before);
  r = f.editor.moveVertex(v, {std::nan(""), 0.5});
  EXPECT_EQ(r.refusal, EditRefusal::InvalidPoint);
  // Onto a neighbour: a flat cell.
  const Triangle& T = f.d.mesh.triangle(f.d.mesh.vertexTriangle(v));
  const VertexId w = T.v[(T.indexOf(v) + 1) % 3];
  r = f.editor.moveVertex(v, f.d.mesh.point(w));
  EXPECT_EQ(r.refusal, EditRefusal::WouldFoldCell) << r.message;
  EXPECT_TRUE(f.snap() == before);
  // Where it is: nothing to undo.
  r = f.editor.moveVertex(v, f.d.mesh.point(v));
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.step);
  EXPECT_TRUE(f.snap() == before);
}

TEST(EditMove, AForcedMoveOfACurvePointSlidesAlongItsTwoSegments) {
  Fixture f(airfoilDomain(SwapCriterion::MaxMin));
  const std::vector<VertexId>& wing = f.d.curves[0].vertices;
  const std::size_t n = wing.size();
  int slid = 0;
  for (std::size_t p = 0; p < n; p += 3) {
    const VertexId v = wing[p], prev = wing[(p + n - 1) % n], next = wing[(p + 1) % n];
    const Point2 pv = f.d.mesh.point(v), pp = f.d.mesh.point(prev), pn = f.d.mesh.point(next);
    // Aim off the curve, past a third of the way to the next point.
    const double dx = pn.x - pv.x, dy = pn.y - pv.y;
    const Point2 aim{pv.x + 0.3 * dx - 0.2 * dy, pv.y + 0.3 * dy + 0.2 * dx};
    const DomainImage before = f.snap();
    // The wing's points are corners (not on their neighbours' segment): refused unless forced, then slid.
    const EditResult unforced = f.editor.moveVertex(v, aim);
    EXPECT_EQ(unforced.refusal, EditRefusal::ChangesDomain) << unforced.message;
    EXPECT_TRUE(f.snap() == before);
    MoveOptions force;
    force.force = true;
    const EditResult r = f.editor.moveVertex(v, aim, force);
    if (!r.ok()) {
      EXPECT_TRUE(r.refusal == EditRefusal::WouldFoldCell || r.refusal == EditRefusal::WouldCrossCurve)
          << r.message;
      EXPECT_TRUE(f.snap() == before);
      continue;
    }
    ASSERT_TRUE(r.step) << r.message;
    ++slid;
    const Point2 q = f.d.mesh.point(v);
    EXPECT_EQ(q, r.position);
    // On one of the two old segments (to rounding), and no farther from the aim than either's nearest point.
    const auto nearest = [&](const Point2& a, const Point2& b) {
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double t = std::clamp(((aim.x - a.x) * dx + (aim.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      return Point2{a.x + t * dx, a.y + t * dy};
    };
    const auto dist = [](const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); };
    const auto lineDistance = [&](const Point2& a, const Point2& b) {
      return std::abs((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) / dist(a, b);
    };
    EXPECT_LT(std::min(lineDistance(pv, pn), lineDistance(pv, pp)), 1e-12);
    EXPECT_LE(dist(q, aim), std::min(dist(nearest(pv, pn), aim), dist(nearest(pv, pp), aim)) + 1e-12);
    EXPECT_EQ(f.d.curves[0].vertices[p], v);  // still in its place on the curve
    expectSound(f.d, f.values);
    EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
    f.roundTrip(r, before);
    f.editor.undo(*r.step);
  }
  EXPECT_GT(slid, 3);
}

TEST(EditMove, NoCurveMayCrossAnother) {
  // A square with a small triangular hole near its corner (1, 1), and a vertex left of the hole.
  const std::vector<std::vector<Point2>> curves{{{0.93, 0.85}, {0.97, 0.85}, {0.95, 0.9}},
                                                {{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  Domain d = triangulateDomain(curves, {true, true}, std::vector<Point2>{{0.5, 0.5}, {0.2, 0.8}}, {});
  Fixture f(std::move(d));
  const DomainImage before = f.snap();
  // Sliding the corner (1, 1) far along the top side would cut the hole off.
  const VertexId corner = f.editor.nearestVertex({1, 1});
  ASSERT_EQ(f.d.mesh.point(corner), (Point2{1, 1}));
  MoveOptions force;  // moving a corner changes the domain: only forced
  force.force = true;
  EditResult r = f.editor.moveVertex(corner, {0.3, 1.2}, force);
  EXPECT_EQ(r.refusal, EditRefusal::WouldFoldCell) << r.message;  // the hole would be cut off whole
  EXPECT_NEAR(r.position.x, 0.3, 1e-15);
  EXPECT_TRUE(f.snap() == before);
  // Sliding it to (0.94, 1): the new side (1, 0) - (0.94, 1) would run through the hole.
  r = f.editor.moveVertex(corner, {0.94, 1.05}, force);
  EXPECT_EQ(r.refusal, EditRefusal::WouldCrossCurve) << r.message;
  EXPECT_EQ(r.position.y, 1.0);
  EXPECT_TRUE(f.snap() == before);
  // A short slide is fine, when forced.
  EXPECT_EQ(f.editor.moveVertex(corner, {0.99, 1.05}).refusal, EditRefusal::ChangesDomain);
  r = f.editor.moveVertex(corner, {0.99, 1.05}, force);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(f.d.mesh.point(corner).x, 0.99, 1e-15);
  EXPECT_EQ(f.d.mesh.point(corner).y, 1.0);
  expectSound(f.d, f.values);
  f.roundTrip(r, before);
  f.editor.undo(*r.step);
  // The interior vertex pushed through the hole would cross its boundary.
  const VertexId v = f.editor.nearestVertex({0.5, 0.5});
  r = f.editor.moveVertex(v, {0.99, 0.87});
  EXPECT_EQ(r.refusal, EditRefusal::WouldCrossCurve) << r.message;
  EXPECT_TRUE(f.snap() == before);
}

TEST(EditSwap, SwapsConvexFreeEdgesOnly) {
  Fixture f(holeyDomain(SwapCriterion::MaxMin));
  const Mesh& mesh = f.d.mesh;
  const DomainImage before = f.snap();
  int constrained = 0, nonConvex = 0, swapped = 0, notCells = 0, overridden = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount() && swapped < 20; t += 7) {
    for (int i = 0; i < 3; ++i) {
      const Triangle T = mesh.triangle(t);
      const VertexId a = T.v[next3(i)], b = T.v[prev3(i)];
      if (a == kInfiniteVertex || b == kInfiniteVertex) continue;
      const bool wasConstrained = mesh.isConstrained(t, i);
      const bool cells = mesh.isCell(t) && mesh.isCell(T.n[i]);
      const Triangle& N = mesh.triangle(T.n[i]);
      const VertexId x = T.v[i], y = N.v[N.neighbourIndex(t)];
      const DomainImage pre = f.snap();
      const EditResult r = f.editor.swapEdge(a, b);
      if (wasConstrained) {
        EXPECT_EQ(r.refusal, EditRefusal::ConstrainedEdge);
        ++constrained;
      } else if (!cells) {
        EXPECT_EQ(r.refusal, EditRefusal::NotBetweenCells);
        ++notCells;
      }
      if (!r.ok()) {
        if (r.refusal == EditRefusal::NonConvexQuadrilateral) ++nonConvex;
        EXPECT_TRUE(f.snap() == pre) << r.message;
        continue;
      }
      ++swapped;
      EXPECT_FALSE(findEdge(mesh, a, b).found());
      EXPECT_TRUE(findEdge(mesh, x, y).found());
      EXPECT_EQ(validity(mesh), "");
      // Only the new diagonal x-y and the four sides of the quadrilateral x, a, y, b may be non-Delaunay.
      const std::set<std::pair<VertexId, VertexId>> quad = {
          std::minmax(x, y), std::minmax(x, a), std::minmax(a, y), std::minmax(y, b), std::minmax(b, x)};
      const auto bad = nonDelaunayEdges(mesh);
      for (const auto& e : bad) EXPECT_TRUE(quad.count(e)) << e.first << "-" << e.second;
      overridden += !bad.empty();
      f.roundTrip(r, pre);
      f.editor.undo(*r.step);
      EXPECT_TRUE(f.snap() == pre);
    }
  }
  EXPECT_GT(swapped, 0);
  EXPECT_GT(overridden, 0);  // swaps that broke Delaunay where the user asked
  EXPECT_GT(constrained, 0);
  EXPECT_TRUE(f.snap() == before);
  EXPECT_EQ(f.editor.swapEdge(0, 0).refusal, EditRefusal::NoSuchEdge);
}

TEST(EditSwap, NonConvexQuadrilateralsAreRefused) {
  // A vertex of degree 3: each of its edges has a non-convex quadrilateral (the vertex is inside the
  // triangle of its three neighbours).
  Domain d = triangulateDomain({{{0, 0}, {1, 0}, {0.5, 1}}}, {true}, std::vector<Point2>{{0.5, 0.3}}, {});
  Fixture f(std::move(d));
  const VertexId v = f.editor.nearestVertex({0.5, 0.3});
  const DomainImage before = f.snap();
  for (VertexId w : f.d.curves[0].vertices) {
    const EditResult r = f.editor.swapEdge(v, w);
    EXPECT_EQ(r.refusal, EditRefusal::NonConvexQuadrilateral) << r.message;
  }
  EXPECT_TRUE(f.snap() == before);
}

TEST(EditRegion, RefiningABoxMeetsTheTargetInsideIt) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    Fixture f(squareDomain(criterion, 200), criterion);
    const Region box = Region::box({0.2, 0.2}, {0.5, 0.6});
    RegionRefinementOptions o;
    o.refinement.measure = ShapeMeasure::MinAngle;
    o.refinement.target = 32.0;
    o.refinement.straightBoundary = true;
    o.maxNewCells = 5000;
    const DomainImage before = f.snap();
    const Domain old = f.d;
    const std::size_t cells = f.d.mesh.cellCount();
    const EditResult r = f.editor.refineRegion(box, o);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_TRUE(r.refinement);
    EXPECT_GT(r.refinement->circumcentres, 0u) << r.message;
    EXPECT_GT(f.d.mesh.cellCount(), cells);
    // Every cell whose centroid is in the box has all angles at least 32 degrees (own formula).
    for (TriangleId t = 0; t < f.d.mesh.triangleSlotCount(); ++t) {
      if (!f.d.mesh.isCell(t) || !box.containsCell(f.d.mesh, t)) continue;
      const Triangle& T = f.d.mesh.triangle(t);
      for (int k = 0; k < 3; ++k) {
        const Point2 &p = f.d.mesh.point(T.v[k]), &q = f.d.mesh.point(T.v[next3(k)]),
                     &s = f.d.mesh.point(T.v[prev3(k)]);
        const double angle = std::acos(((q.x - p.x) * (s.x - p.x) + (q.y - p.y) * (s.y - p.y)) /
                                       (std::hypot(q.x - p.x, q.y - p.y) * std::hypot(s.x - p.x, s.y - p.y)));
        EXPECT_GE(angle * 180.0 / std::numbers::pi, 32.0 - 1e-9) << "cell " << t;
      }
    }
    // Far from the box the cells are the old ones.
    const auto far = [&](const std::array<Coord, 3>& c) {
      for (const Coord& p : c)
        if (p.first > 0.0 && p.first < 0.7 && p.second > 0.0 && p.second < 0.8) return false;
      return true;
    };
    const auto now = triangleSet(f.d.mesh).first, then = triangleSet(old.mesh).first;
    for (const auto& c : then) {
      if (far(c)) {
        EXPECT_TRUE(now.count(c)) << "a cell far from the region changed";
      }
    }
    expectSound(f.d, f.values);
    if (criterion == SwapCriterion::MaxMin) {
      EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
    } else {
      EXPECT_EQ(countMinMaxViolationsExact(f.d.mesh), 0u);
    }
    f.roundTrip(r, before);
  }
}

// The studio makes a region edit off the GUI thread on a copy of the domain, undoes it there and redoes the
// step on the original (model/EditController.h): that must give, bit for bit, what the edit made directly
// on the original gives, and undo there must restore the original.
TEST(EditRegion, AStepMadeOnACopyRedoesOnTheOriginalAsTheEditItself) {
  for (const bool refine : {true, false}) {
    for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
      Fixture direct(squareDomain(criterion, 300), criterion);
      Fixture original(squareDomain(criterion, 300), criterion);
      Fixture copy(Domain(original.d), criterion);
      ASSERT_TRUE(copy.snap() == original.snap());
      const DomainImage before = original.snap();
      const Region box = Region::box({0.15, 0.2}, {0.55, 0.7});
      RegionRefinementOptions r;
      r.refinement.measure = ShapeMeasure::MinAngle;
      r.refinement.target = 31.0;
      r.refinement.straightBoundary = true;
      r.maxNewCells = 3000;
      RegionSmoothingOptions s;
      s.iterations = 3;
      const auto edit = [&](DomainEditor& e) {
        return refine ? e.refineRegion(box, r) : e.smoothRegion(box, s);
      };
      const EditResult made = edit(direct.editor);
      ASSERT_TRUE(made.ok()) << made.message;
      const EditResult onCopy = edit(copy.editor);
      ASSERT_TRUE(onCopy.ok() && onCopy.step) << onCopy.message;
      copy.editor.undo(*onCopy.step);
      ASSERT_TRUE(copy.snap() == before);
      original.editor.redo(*onCopy.step);
      EXPECT_TRUE(original.snap() == direct.snap()) << (refine ? "refine" : "smooth");
      EXPECT_EQ(validity(original.d.mesh), "");
      original.editor.undo(*onCopy.step);
      EXPECT_TRUE(original.snap() == before);
    }
  }
}

struct CancelAfter final : ProgressObserver {
  void progress(std::string_view, std::size_t, std::size_t) override { ++calls; }
  bool cancelRequested() const override { return calls >= 1; }
  int calls = 0;
};

TEST(EditRegion, RefusalsAndCancelsLeaveTheDomainUnchanged) {
  Fixture f(squareDomain(SwapCriterion::MaxMin, 200));
  const DomainImage before = f.snap();
  RegionRefinementOptions o;
  o.refinement.target = 1.2;
  EXPECT_EQ(f.editor.refineRegion(Region::box({3, 3}, {4, 4}), o).refusal, EditRefusal::EmptyRegion);
  EXPECT_EQ(f.editor.refineRegion(Region::box({0.5, 0.5}, {0.2, 0.2}), o).refusal,
            EditRefusal::InvalidRegion);
  EXPECT_EQ(f.editor.refineRegion(Region::polygon({{0, 0}, {1, 1}}), o).refusal, EditRefusal::InvalidRegion);
  RegionRefinementOptions none;
  EXPECT_EQ(f.editor.refineRegion(Region::box({0, 0}, {1, 1}), none).refusal, EditRefusal::InvalidOptions);
  RegionRefinementOptions bad;
  bad.refinement.target = 0.5;  // an aspect ratio below 1
  EXPECT_EQ(f.editor.refineRegion(Region::box({0, 0}, {1, 1}), bad).refusal, EditRefusal::InvalidOptions);
  // A cancel in the middle of a long refinement rolls it back.
  CancelAfter cancel;
  RegionRefinementOptions lots;
  lots.maxNewCells = 100000;
  lots.refinement.observer = &cancel;
  const EditResult r = f.editor.refineRegion(Region::box({0, 0}, {1, 1}), lots);
  EXPECT_EQ(r.refusal, EditRefusal::Cancelled) << r.message;
  EXPECT_GT(cancel.calls, 0);
  EXPECT_TRUE(f.snap() == before);
  RegionSmoothingOptions s;
  s.coefficient = 1.5;
  EXPECT_EQ(f.editor.smoothRegion(Region::box({0, 0}, {1, 1}), s).refusal, EditRefusal::InvalidOptions);
  s.coefficient = 0.5;
  EXPECT_EQ(f.editor.smoothRegion(Region::box({2, 2}, {3, 3}), s).refusal, EditRefusal::EmptyRegion);
  EXPECT_TRUE(f.snap() == before);
}

TEST(EditRegion, SmoothingALassoMovesOnlyFreeVerticesInsideIt) {
  Fixture f(airfoilDomain(SwapCriterion::MaxMin));
  const Region lasso = Region::polygon({{-0.2, -0.3}, {0.6, -0.4}, {0.8, 0.3}, {0.1, 0.5}});
  const DomainImage before = f.snap();
  RegionSmoothingOptions o;
  o.coefficient = 0.6;
  o.iterations = 3;
  const EditResult r = f.editor.smoothRegion(lasso, o);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(r.smoothing);
  EXPECT_GT(r.smoothing->moved, 0u);
  std::set<VertexId> onCurve;
  for (const DomainCurve& c : f.d.curves) onCurve.insert(c.vertices.begin(), c.vertices.end());
  std::size_t moved = 0;
  for (VertexId v = 0; v < f.d.mesh.vertexCount(); ++v) {
    if (f.d.mesh.point(v) == before.points[v]) continue;
    ++moved;
    EXPECT_TRUE(lasso.contains(before.points[v])) << "vertex " << v << " outside the lasso moved";
    EXPECT_FALSE(onCurve.count(v)) << "curve point " << v << " moved";
  }
  EXPECT_EQ(moved, r.changes.verticesMoved.size());
  expectSound(f.d, f.values);
  f.roundTrip(r, before);

  // With reoptimisation the mesh is constrained Delaunay again.
  f.editor.undo(*r.step);
  o.reoptimise = true;
  const EditResult r2 = f.editor.smoothRegion(lasso, o);
  ASSERT_TRUE(r2.ok());
  EXPECT_TRUE(nonDelaunayEdges(f.d.mesh).empty());
  expectSound(f.d, f.values);
  f.roundTrip(r2, before);
}

// One smoothing loop (refine/Smoothing.h): a region holding the whole domain smooths exactly as smoothMesh,
// bit for bit, with the same counts, for any coefficient (1 included: the vertex goes to the average itself).
TEST(EditRegion, SmoothingARegionOfTheWholeDomainIsSmoothMeshBitForBit) {
  for (const SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax})
    for (const double c : {0.3, 0.5, 1.0}) {
      Fixture f(airfoilDomain(criterion), criterion);
      Mesh alone = f.d.mesh;
      SmoothingOptions so;
      so.coefficient = c;
      so.iterations = 3;
      const SmoothingReport expected = smoothMesh(alone, so);
      RegionSmoothingOptions o;
      o.coefficient = c;
      o.iterations = 3;
      const EditResult r = f.editor.smoothRegion(Region::box({-10, -10}, {10, 10}), o);
      ASSERT_TRUE(r.ok()) << r.message;
      ASSERT_TRUE(r.smoothing);
      EXPECT_EQ(r.smoothing->moved, expected.moved);
      EXPECT_EQ(r.smoothing->refused, expected.refused);
      EXPECT_GT(expected.moved, 0u);
      ASSERT_EQ(alone.vertexCount(), f.d.mesh.vertexCount());
      for (VertexId v = 0; v < alone.vertexCount(); ++v)
        ASSERT_EQ(alone.point(v), f.d.mesh.point(v)) << "vertex " << v << ", coefficient " << c;
      expectSound(f.d, f.values);
    }
}

TEST(EditHistory, TheLimitDropsTheOldestSteps) {
  Fixture f(squareDomain(SwapCriterion::MaxMin, 200));
  EditHistory history(5);
  std::vector<DomainImage> states{f.snap()};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  while (states.size() < 9) {
    const EditResult r = history.record(f.editor.insertVertex({u(rng), u(rng)}));
    if (r.ok()) states.push_back(f.snap());
  }
  EXPECT_EQ(history.undoCount(), 5u);
  EXPECT_GT(history.memoryBytes(), 0u);
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_TRUE(history.canUndo());
    const EditResult r = history.undo(f.editor);
    EXPECT_TRUE(r.undo);
    EXPECT_EQ(r.changes.verticesRemoved.size(), 1u);
    EXPECT_TRUE(f.snap() == states[states.size() - 2 - k]);
  }
  EXPECT_FALSE(history.canUndo());
  EXPECT_TRUE(f.snap() == states[3]);  // the three oldest steps were dropped
  while (history.canRedo()) history.redo(f.editor);
  EXPECT_TRUE(f.snap() == states.back());
  history.setLimit(2);
  EXPECT_EQ(history.undoCount(), 2u);
  history.undo(f.editor);
  history.undo(f.editor);
  EXPECT_TRUE(f.snap() == states[states.size() - 3]);
  // A new edit drops what could be redone.
  ASSERT_TRUE(history.record(f.editor.insertVertex({0.5, 0.51})).ok());
  EXPECT_FALSE(history.canRedo());
  EXPECT_THROW(f.editor.undo(*std::make_shared<EditStep>()), std::logic_error);
}

TEST(EditHistory, AStepUndoneOnAnotherStateIsRefusedLoudly) {
  Fixture f(squareDomain(SwapCriterion::MaxMin, 200));
  const EditResult a = f.editor.insertVertex({0.3, 0.3});
  const EditResult b = f.editor.insertVertex({0.6, 0.6});
  ASSERT_TRUE(a.ok() && b.ok());
  // a is not the newest step: its undo must not silently corrupt the mesh.
  EXPECT_THROW(f.editor.undo(*a.step), std::logic_error);
  f.editor.undo(*b.step);
  f.editor.undo(*a.step);
  EXPECT_EQ(validity(f.d.mesh), "");
  EXPECT_THROW(f.editor.undo(*a.step), std::logic_error);
  // Two moves of one vertex leave the array lengths alone; undoing the first before the second is still
  // refused, and changes nothing.
  const VertexId v = interiorVertexNear(f.d, {0.5, 0.5});
  const Point2 p = f.d.mesh.point(v);
  MoveOptions keep;
  keep.reoptimise = false;
  const EditResult m1 = f.editor.moveVertex(v, {p.x + 1e-3, p.y}, keep);
  const EditResult m2 = f.editor.moveVertex(v, {p.x + 2e-3, p.y}, keep);
  ASSERT_TRUE(m1.ok() && m2.ok() && m1.step && m2.step);
  const DomainImage now = f.snap();
  EXPECT_THROW(f.editor.undo(*m1.step), std::logic_error);
  EXPECT_TRUE(f.snap() == now);
  f.editor.undo(*m2.step);
  f.editor.undo(*m1.step);
  EXPECT_EQ(f.d.mesh.point(v), p);
}

TEST(EditHistory, AWholeDomainReplacementSwapsBack) {
  Fixture f(squareDomain(SwapCriterion::MaxMin, 200));
  const DomainImage before = f.snap();
  Domain bigger = squareDomain(SwapCriterion::MaxMin, 800);
  const std::size_t n = bigger.mesh.vertexCount();
  EditResult r = f.editor.replaceDomain(std::move(bigger));
  ASSERT_TRUE(r.ok() && r.step);
  EXPECT_EQ(f.d.mesh.vertexCount(), n);
  EXPECT_EQ(f.values.size(), n);
  f.values = fieldValues(f.d.mesh);
  const DomainImage after = f.snap();
  EXPECT_GT(r.step->memoryBytes(), domainMemoryBytes(f.d) / 8);
  f.editor.undo(*r.step);
  EXPECT_TRUE(f.snap() == before);
  f.editor.redo(*r.step);
  EXPECT_TRUE(f.snap() == after);
}

// A marker change is a step of its own that holds the markers and nothing of the mesh: undo and redo swap
// them and leave the mesh, the curves and the attached values bit for bit as they were.
TEST(EditHistory, AMarkerChangeKeepsOnlyTheMarkersAndSwapsBack) {
  Fixture f(holeyDomain(SwapCriterion::MaxMin, 2000));
  f.d.markers = markersForCurves({}, f.d.curves.size());
  const std::vector<Marker> before = f.d.markers;
  const DomainImage mesh = f.snap();
  std::vector<Marker> named = before;
  named[1] = Marker{"airfoil", MarkerKind::Wall, ""};
  EditResult r = f.editor.setMarkers(named);
  ASSERT_TRUE(r.ok() && r.step);
  EXPECT_EQ(r.kind, EditKind::SetMarkers);
  EXPECT_TRUE(r.changes.wholeDomain);
  EXPECT_EQ(f.d.markers, named);
  EXPECT_TRUE(f.snap() == mesh);
  // A replacement step would hold the whole domain; this one holds a few markers.
  EXPECT_LT(r.step->memoryBytes(), sizeof(EditStep) + f.d.markers.size() * (sizeof(Marker) + 64));
  EXPECT_LT(r.step->memoryBytes() * 100, domainMemoryBytes(f.d));
  f.editor.undo(*r.step);
  EXPECT_EQ(f.d.markers, before);
  EXPECT_TRUE(f.snap() == mesh);
  EXPECT_THROW(f.editor.undo(*r.step), std::logic_error);
  f.editor.redo(*r.step);
  EXPECT_EQ(f.d.markers, named);
  EXPECT_TRUE(f.snap() == mesh);
  EXPECT_EQ(validity(f.d.mesh), "");
}

TEST(EditAttributes, AFlowSolutionAndALabelFollowTheEdits) {
  Fixture f(squareDomain(SwapCriterion::MaxMin, 200));
  std::vector<Conserved> u(f.d.mesh.vertexCount());
  for (VertexId v = 0; v < u.size(); ++v) u[v] = {1.0 + f.d.mesh.point(v).x, f.d.mesh.point(v).y, 0.0, 2.5};
  VectorAttribute<Conserved> solution(u, [](std::span<const Conserved> in, std::span<const double> w) {
    Conserved c{0, 0, 0, 0};
    for (std::size_t k = 0; k < in.size(); ++k) {
      c.rho += w[k] * in[k].rho;
      c.rhoU += w[k] * in[k].rhoU;
      c.rhoV += w[k] * in[k].rhoV;
      c.E += w[k] * in[k].E;
    }
    return c;
  });
  std::vector<int> label(f.d.mesh.vertexCount());
  for (VertexId v = 0; v < label.size(); ++v) label[v] = f.d.mesh.point(v).x < 0.5 ? 1 : 2;
  VectorAttribute<int> part(label, [](std::span<const int> in, std::span<const double> w) {
    return in[static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin())];
  });
  f.editor.attach(solution);
  f.editor.attach(part);
  const std::vector<Conserved> u0 = u;
  const std::vector<int> label0 = label;
  const DomainImage before = f.snap();
  std::vector<std::shared_ptr<EditStep>> steps;
  const auto keep = [&](const EditResult& r) {
    ASSERT_TRUE(r.ok()) << r.message;
    steps.push_back(r.step);
  };
  keep(f.editor.insertVertex({0.41, 0.43}));
  keep(f.editor.deleteVertex(interiorVertexNear(f.d, {0.7, 0.2})));
  keep(f.editor.deleteVertex(interiorVertexNear(f.d, {0.2, 0.7})));
  ASSERT_EQ(u.size(), f.d.mesh.vertexCount());
  ASSERT_EQ(label.size(), f.d.mesh.vertexCount());
  for (VertexId v = 0; v < u.size(); ++v) {
    EXPECT_NEAR(u[v].rho, 1.0 + f.d.mesh.point(v).x, 1e-12);
    EXPECT_NEAR(u[v].rhoU, f.d.mesh.point(v).y, 1e-12);
    EXPECT_TRUE(label[v] == 1 || label[v] == 2);
  }
  EXPECT_EQ(fieldProblem(f.d.mesh, f.values), "");
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) f.editor.undo(**it);
  EXPECT_TRUE(f.snap() == before);
  EXPECT_TRUE(u == u0);
  EXPECT_TRUE(label == label0);
}

TEST(EditPick, NearestVertexAndEdge) {
  Fixture f(squareDomain(SwapCriterion::MaxMin));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const Point2 p{u(rng), u(rng)};
    const VertexId v = f.editor.nearestVertex(p);
    double best = 1e300;
    for (VertexId w = 0; w < f.d.mesh.vertexCount(); ++w)
      best = std::min(best, std::hypot(f.d.mesh.point(w).x - p.x, f.d.mesh.point(w).y - p.y));
    EXPECT_EQ(std::hypot(f.d.mesh.point(v).x - p.x, f.d.mesh.point(v).y - p.y), best);
    const auto e = f.editor.nearestEdge(p);
    ASSERT_TRUE(e);
    EXPECT_TRUE(findEdge(f.d.mesh, e->first, e->second).found());
  }
}

// A step holds what its edit touched, whatever the mesh's size: the same edits on a mesh 40 times larger
// cost about the same journal.
TEST(EditJournal, MemoryFollowsTheEditNotTheMesh) {
  std::vector<std::size_t> perEdit;
  for (std::size_t cells : {500u, 20000u}) {
    Domain d = squareDomain(SwapCriterion::MaxMin, cells);
    DomainEditor editor(d);
    EditHistory history(0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.05, 0.95);
    int made = 0;
    while (made < 60) {
      const Point2 p{u(rng), u(rng)};
      const EditResult r = made % 3 == 0   ? editor.insertVertex(p)
                           : made % 3 == 1 ? editor.deleteVertex(interiorVertexNear(d, p))
                                           : editor.moveVertex(editor.nearestVertex(p), {p.x + 1e-4, p.y});
      if (r.ok() && r.step) {
        history.push(r.step);
        ++made;
      }
    }
    perEdit.push_back(history.memoryBytes() / 60);
    while (history.canUndo()) history.undo(editor);
    EXPECT_LT(history.memoryBytes(), 60 * 4096u) << cells << " cells";
  }
  EXPECT_LT(perEdit[1], 2 * perEdit[0] + 256);
  EXPECT_LT(perEdit[0], 4096u);
}

// The grid written to a file after edits is read back by the grid reader with the mesh's counts and
// coordinates.
TEST(EditJournal, TheGridFileWrittenAfterEditsReadsBack) {
  Fixture f(airfoilDomain(SwapCriterion::MinMax), SwapCriterion::MinMax);
  ASSERT_TRUE(f.editor.insertVertex({0.5, 0.3}).ok());
  ASSERT_TRUE(f.editor.deleteVertex(interiorVertexNear(f.d, {1.5, -0.5})).ok());
  const std::vector<VertexId>& wing = f.d.curves[0].vertices;
  // A click on a wing segment, snapped to it: the midpoint given as a point is a rounding error off the
  // curved wing's chord, inside the wing (outside the domain), so the studio names the edge instead.
  const Point2 a = f.d.mesh.point(wing[5]), b = f.d.mesh.point(wing[6]);
  const std::size_t wingSize = wing.size();
  const VertexId w5 = wing[5], w6 = wing[6];
  EXPECT_EQ(f.editor.insertVertex({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}).refusal,
            EditRefusal::OutsideDomain);
  const EditResult onWing = f.editor.insertVertexOnEdge(w5, w6, 0.5);
  ASSERT_TRUE(onWing.ok()) << onWing.message;
  EXPECT_EQ(onWing.curve, 0u);
  ASSERT_EQ(f.d.curves[0].vertices.size(), wingSize + 1);
  EXPECT_EQ(f.d.curves[0].vertices[6], onWing.vertex);
  EXPECT_EQ(f.d.curves[0].vertices[7], w6);
  ASSERT_TRUE(f.editor.deleteVertex(f.d.curves[0].vertices[9], DeleteOptions{true}).ok());
  EXPECT_EQ(countMinMaxViolationsExact(f.d.mesh), 0u);
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : f.d.curves) curves.push_back(c.vertices);
  std::vector<VertexId> meshVertex;
  const Grid g = gridFromDomain(f.d.mesh, curves, &meshVertex);
  const std::string path = ::testing::TempDir() + "edited.grid";
  writeGridFile(path, g);
  const Grid back = readGridFile(path);
  EXPECT_EQ(back.cellCount, f.d.mesh.cellCount());
  ASSERT_EQ(back.points.size(), meshVertex.size());
  for (std::size_t i = 0; i < back.points.size(); ++i)
    EXPECT_EQ(back.points[i], f.d.mesh.point(meshVertex[i]));
  EXPECT_EQ(back.curveCount(), f.d.curves.size());
  EXPECT_EQ(back.curveStart[1], f.d.curves[0].vertices.size());
}

// Refining a region at the airfoil's nose with spline points on its smooth runs: the new curve points are
// linked in order, and everything undoes exactly.
TEST(EditRegion, RefiningAtACurvedBoundaryLinksSplinePointsIntoTheCurve) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    Domain d = airfoilDomain(criterion);
    DomainEditor editor(d, criterion);
    const DomainImage before = image(d);
    const std::size_t wing = d.curves[0].vertices.size();
    RegionRefinementOptions o;  // no target: the region's worst cells first, 300 new cells
    o.maxNewCells = 300;
    const EditResult r =
        editor.refineRegion(Region::polygon({{-0.1, -0.1}, {0.15, -0.1}, {0.15, 0.1}, {-0.1, 0.1}}), o);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_GT(r.refinement->segmentSplits, 0u);
    EXPECT_GT(d.curves[0].vertices.size(), wing);
    EXPECT_EQ(validity(d.mesh), "");
    EXPECT_EQ(curveProblem(d), "");
    EXPECT_EQ(gridProblem(d), "");
    if (criterion == SwapCriterion::MaxMin) {
      EXPECT_TRUE(nonDelaunayEdges(d.mesh).empty());
    } else {
      EXPECT_EQ(countMinMaxViolationsExact(d.mesh), 0u);
    }
    const DomainImage after = image(d);
    editor.undo(*r.step);
    EXPECT_TRUE(image(d) == before);
    editor.redo(*r.step);
    EXPECT_TRUE(image(d) == after);
  }
}

}  // namespace
}  // namespace harley::test::edit
