// Edits that would change the domain's shape (issue 17, defect A): deleting or moving a curve corner, or
// moving a curve point off its straight segment, is refused with its reason (typed
// EditRefusal::ChangesDomain, the vertex and the curve) unless forced; a point on the straight segment
// joining its neighbours may go or slide along it. The oracle decides "corner" and "same domain" in GMP
// rationals (cross products, the domain's area), apart from the editor's orient2d.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include "EditTestSupport.h"
#include "edit/DomainShape.h"
#include "io/PointFile.h"
#include "support/Generators.h"
#include "support/TestData.h"

namespace harley::test::edit {
namespace {

// The sign of the cross product (p - a) x (b - a), exactly.
int crossSign(const Point2& a, const Point2& p, const Point2& b) {
  const mpq_class e =
      (mpq_class(p.x) - a.x) * (mpq_class(b.y) - a.y) - (mpq_class(p.y) - a.y) * (mpq_class(b.x) - a.x);
  return sgn(e);
}

// Twice the domain's area, exactly: the outer curve's polygon less the holes'.
mpq_class domainArea(const Domain& d) {
  mpq_class total = 0;
  for (const DomainCurve& c : d.curves) {
    mpq_class a = 0;
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
      const Point2 &p = d.mesh.point(c.vertices[i]),
                   &q = d.mesh.point(c.vertices[(i + 1) % c.vertices.size()]);
      a += mpq_class(p.x) * q.y - mpq_class(q.x) * p.y;
    }
    total += a;  // curves are oriented with the domain on their left: holes count negative
  }
  return total;
}

// The curve points of the domain with their neighbours.
struct CurvePoint {
  std::uint32_t curve;
  VertexId prev, v, next;
};
std::vector<CurvePoint> curvePoints(const Domain& d) {
  std::vector<CurvePoint> out;
  for (std::uint32_t k = 0; k < d.curves.size(); ++k) {
    const std::vector<VertexId>& c = d.curves[k].vertices;
    for (std::size_t i = 0; i < c.size(); ++i)
      out.push_back({k, c[(i + c.size() - 1) % c.size()], c[i], c[(i + 1) % c.size()]});
  }
  return out;
}

// The mesh's smallest angle in degrees (law of cosines), for the report of the reproduction.
double smallestAngle(const Mesh& m) {
  double smallest = 180.0;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    for (int k = 0; k < 3; ++k) {
      const Point2 &o = m.point(T.v[k]), &p = m.point(T.v[next3(k)]), &q = m.point(T.v[prev3(k)]);
      const double c = ((p.x - o.x) * (q.x - o.x) + (p.y - o.y) * (q.y - o.y)) /
                       (std::hypot(p.x - o.x, p.y - o.y) * std::hypot(q.x - o.x, q.y - o.y));
      smallest = std::min(smallest, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi);
    }
  }
  return smallest;
}

bool isCorner(const Domain& d, const CurvePoint& p) {
  return crossSign(d.mesh.point(p.prev), d.mesh.point(p.v), d.mesh.point(p.next)) != 0;
}

Domain case3(SwapCriterion criterion, double minAngle, std::size_t maxCells) {
  const PointInput input = readPointFile(test::sourcePath("examples/case3.input"));
  std::vector<std::vector<Point2>> curves;
  std::vector<bool> ccw;
  for (const InputCurve& c : input.curves) {
    curves.push_back(c.points);
    ccw.push_back(test::signedArea(c.points) > 0);
  }
  DomainOptions o;
  o.criterion = criterion;
  Domain d = triangulateDomain(curves, ccw, input.interior, o);
  RefinementOptions r;
  r.measure = ShapeMeasure::MinAngle;
  r.target = minAngle;
  r.maxCells = maxCells;
  r.criterion = criterion;
  refineDomain(d, r);
  return d;
}

// A domain whose outer curve has slanted and axis-aligned sides, refined on straight boundaries: its split
// points on the axis-aligned sides are exactly on them, those on the slanted ones mostly not.
Domain slantedDomain(SwapCriterion criterion) {
  return buildDomain({{{0, 0}, {3, 0}, {3.7, 1.3}, {1.1, 2.9}, {-0.6, 1.7}}}, {true}, criterion, 500);
}

// The reproduction: Case 3 refined to 30 degrees, then the main element's trailing-edge corner.
TEST(EditShape, DeletingCase3sTrailingEdgeCornerIsRefusedWithItsReasonUnlessForced) {
  Domain d = case3(SwapCriterion::MaxMin, 30.0, 50000);
  DomainEditor editor(d);
  const VertexId v = editor.nearestVertex({0.9436, 0.01454});
  ASSERT_NE(v, kNoId);
  const DomainImage before = image(d);
  const mpq_class area = domainArea(d);
  EditResult r = editor.deleteVertex(v);
  EXPECT_EQ(r.refusal, EditRefusal::ChangesDomain) << r.message;
  EXPECT_EQ(r.vertex, v);
  EXPECT_EQ(r.curve, 1u);  // curve 2, the main element
  EXPECT_NE(r.message.find("vertex " + std::to_string(v) + " is a corner of curve 2"), std::string::npos)
      << r.message;
  EXPECT_FALSE(r.step);
  EXPECT_TRUE(image(d) == before) << "a refused deletion changed the domain";
  EXPECT_EQ(validity(d.mesh), "");

  const double angleBefore = smallestAngle(d.mesh);
  DeleteOptions force;
  force.force = true;
  r = editor.deleteVertex(v, force);
  ASSERT_TRUE(r.ok()) << r.message;
  std::cout << "refused: " << before.points.size() << " vertices, smallest angle " << angleBefore
            << "; forced: smallest angle " << smallestAngle(d.mesh) << "\n";
  EXPECT_EQ(validity(d.mesh), "");
  EXPECT_EQ(curveProblem(d), "");
  EXPECT_NE(domainArea(d), area) << "a forced corner deletion must change the domain";
  editor.undo(*r.step);
  EXPECT_TRUE(image(d) == before);
}

// Every curve point of several domains, each on its own copy: deletion without force is refused as
// changing the domain exactly when the oracle calls the point a corner, and a deletion made leaves the
// domain's area exactly as it was; a forced corner deletion changes it.
TEST(EditShape, ACurvePointGoesWithoutForceExactlyWhenItIsOnItsNeighboursSegment) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    const Domain domains[] = {squareDomain(criterion), slantedDomain(criterion), airfoilDomain(criterion)};
    for (const Domain& original : domains) {
      const mpq_class area = domainArea(original);
      std::size_t corners = 0, collinear = 0, deleted = 0, forced = 0;
      for (const CurvePoint& p : curvePoints(original)) {
        Domain d = original;
        DomainEditor editor(d, criterion);
        const bool corner = isCorner(d, p);
        (corner ? corners : collinear) += 1;
        const EditResult r = editor.deleteVertex(p.v);
        EXPECT_EQ(validity(d.mesh), "");
        if (corner) {
          EXPECT_FALSE(r.ok()) << "corner " << p.v << " of curve " << p.curve << " was deleted";
          if (r.refusal != EditRefusal::ChangesDomain) continue;  // impossible anyway (curve would break)
          EXPECT_EQ(r.vertex, p.v);
          EXPECT_EQ(r.curve, p.curve);
          DeleteOptions force;
          force.force = true;
          const EditResult f = editor.deleteVertex(p.v, force);
          ASSERT_TRUE(f.ok()) << f.message;
          EXPECT_EQ(validity(d.mesh), "");
          EXPECT_EQ(curveProblem(d), "");
          EXPECT_NE(domainArea(d), area);
          ++forced;
        } else {
          EXPECT_NE(r.refusal, EditRefusal::ChangesDomain) << r.message;
          if (!r.ok()) continue;
          EXPECT_EQ(curveProblem(d), "");
          EXPECT_EQ(domainArea(d), area) << "deleting collinear point " << p.v << " changed the domain";
          ++deleted;
        }
      }
      EXPECT_GT(corners, 0u);
      EXPECT_GT(forced, 0u);
      EXPECT_GT(collinear + corners, 0u);
      (void)deleted;
    }
  }
  // The square's split points on its sides are exactly on them: they go without force.
  Domain square = squareDomain(SwapCriterion::MaxMin);
  DomainEditor editor(square);
  std::size_t gone = 0;
  for (const CurvePoint& p : curvePoints(square))
    if (!isCorner(square, p) && editor.deleteVertex(editor.nearestVertex(square.mesh.point(p.v))).ok()) {
      ++gone;
      break;
    }
  EXPECT_EQ(gone, 1u);
}

// Moves of curve points: a corner is refused (and forced, slides as before, changing the domain); a point
// on its neighbours' segment slides along it to a place exactly on it, the domain's area unchanged.
TEST(EditShape, MovingACornerIsRefusedAndACollinearPointStaysOnItsSegment) {
  for (SwapCriterion criterion : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    const Domain domains[] = {squareDomain(criterion), slantedDomain(criterion), airfoilDomain(criterion)};
    for (const Domain& original : domains) {
      const mpq_class area = domainArea(original);
      std::size_t slid = 0, refusedCorners = 0;
      for (const CurvePoint& p : curvePoints(original)) {
        Domain d = original;
        DomainEditor editor(d, criterion);
        const Point2 a = d.mesh.point(p.prev), v = d.mesh.point(p.v);
        // A third of the way towards the previous neighbour, and a little into the domain.
        const Point2 to{v.x + (a.x - v.x) / 3.0 - 0.01 * (a.y - v.y),
                        v.y + (a.y - v.y) / 3.0 + 0.01 * (a.x - v.x)};
        const DomainImage before = image(d);
        const EditResult r = editor.moveVertex(p.v, to);
        EXPECT_EQ(validity(d.mesh), "");
        if (isCorner(d, p)) {
          EXPECT_FALSE(r.ok()) << "corner " << p.v << " was moved";
          EXPECT_TRUE(image(d) == before);
          if (r.refusal != EditRefusal::ChangesDomain) continue;  // impossible anyway (a cell would fold)
          EXPECT_EQ(r.curve, p.curve);
          ++refusedCorners;
          // The refusal is the only obstacle: forced, the move is made (the corner slides, as before).
          MoveOptions force;
          force.force = true;
          const EditResult f = editor.moveVertex(p.v, to, force);
          ASSERT_TRUE(f.ok()) << f.message;
          EXPECT_EQ(validity(d.mesh), "");
          EXPECT_EQ(curveProblem(d), "");
          EXPECT_NE(domainArea(d), area);
        } else if (r.ok()) {
          EXPECT_NE(r.refusal, EditRefusal::ChangesDomain);
          const Point2 now = d.mesh.point(p.v);
          EXPECT_EQ(crossSign(d.mesh.point(p.prev), now, d.mesh.point(p.next)), 0)
              << "vertex " << p.v << " left its segment";
          EXPECT_EQ(domainArea(d), area);
          EXPECT_EQ(curveProblem(d), "");
          ++slid;
        } else {
          EXPECT_TRUE(image(d) == before);
        }
      }
      EXPECT_GT(refusedCorners, 0u);
      if (&original == &domains[0]) {
        EXPECT_GT(slid, 0u);  // the square's split points are on axis-aligned sides
      }
    }
  }
}

// The exact point a slid curve point goes to: on the segment exactly (the rational oracle), strictly between
// its ends, next to the point asked for; found for nearly all sides with small-integer ends, whatever their
// slope (a generic slanted side passes through almost no representable point).
TEST(EditShape, APointExactlyOnASegmentNearTheSlidPoint) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> coordinate(-5, 5);
  std::uniform_real_distribution<double> along(0.05, 0.95), any(-2.0, 2.0);
  std::size_t found = 0, integerMisses = 0;
  for (int i = 0; i < 2000; ++i) {
    const bool integer = i % 2 == 0;
    const Point2 a =
        integer ? Point2{double(coordinate(rng)), double(coordinate(rng))} : Point2{any(rng), any(rng)};
    const Point2 b =
        integer ? Point2{double(coordinate(rng)), double(coordinate(rng))} : Point2{any(rng), any(rng)};
    if (a == b) continue;
    const double t = along(rng);
    const Point2 q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const std::optional<Point2> p = pointOnSegmentNear(a, b, q);
    if (!p) {
      integerMisses += integer;
      continue;
    }
    ++found;
    EXPECT_EQ(crossSign(a, *p, b), 0);
    EXPECT_FALSE(*p == a || *p == b);
    EXPECT_LE(std::min(a.x, b.x), p->x);
    EXPECT_LE(p->x, std::max(a.x, b.x));
    EXPECT_LE(std::min(a.y, b.y), p->y);
    EXPECT_LE(p->y, std::max(a.y, b.y));
    EXPECT_LT(std::hypot(p->x - q.x, p->y - q.y), 1e-13 * (1.0 + std::hypot(q.x, q.y)));
  }
  EXPECT_GT(found, 900u);
  EXPECT_LT(integerMisses, 10u);  // of 1000: the few where no double near q's x or y solves exactly
}

}  // namespace
}  // namespace harley::test::edit
