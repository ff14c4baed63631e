// The size field's parts and gradation (core/size, issue 19), each against a computation of the test's own:
// the attractors' distance index against a scan of every segment in long double; the grading sweeps against
// the minimum over all nodes of the cones they stand for; the gradation bound |h(p) - h(q)| <= (R - 1)|p - q|
// by sampling pairs of points (near, far, outside the grid) and checking it directly; the field never above
// what its attractors and boxes ask; the expressions through muParser; and the messages of bad parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "domain/DomainTriangulation.h"
#include "size/BuildSizeField.h"
#include "size/SegmentDistance.h"
#include "size/SizeExpression.h"
#include "support/Generators.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;

Domain makeDomain(const std::vector<Curve>& curves) {
  std::vector<bool> ccw;
  for (const Curve& c : curves) ccw.push_back(test::signedArea(c) > 0);
  return triangulateDomain(curves, ccw, {}, DomainOptions{});
}

Curve square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

// Distance from p to segment a-b: to the line when the foot falls between the ends, else to the nearer end.
long double scanDistance(const Point2& p, const std::vector<SegmentDistance::Segment>& segments) {
  long double best = INFINITY;
  for (const auto& s : segments) {
    const long double ax = s.a.x, ay = s.a.y, bx = s.b.x, by = s.b.y, px = p.x, py = p.y;
    const long double dx = bx - ax, dy = by - ay, len = std::sqrt(dx * dx + dy * dy);
    const long double toA = std::hypot(px - ax, py - ay), toB = std::hypot(px - bx, py - by);
    long double d = std::min(toA, toB);
    if (len > 0) {
      const long double along = ((px - ax) * dx + (py - ay) * dy) / len;
      if (along > 0 && along < len) d = std::min(d, std::fabs((px - ax) * dy - (py - ay) * dx) / len);
    }
    best = std::min(best, d);
  }
  return best;
}

TEST(SegmentDistance, MatchesAScanOfEverySegment) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1, 1);
  // A wiggly closed curve of 500 segments, a few long ones, and isolated points (segments of length 0).
  std::vector<SegmentDistance::Segment> segments;
  Curve c;
  for (int k = 0; k < 500; ++k) {
    const double a = 2 * M_PI * k / 500;
    const double r = 0.5 + 0.1 * std::sin(17 * a);
    c.push_back({r * std::cos(a), 0.3 * r * std::sin(a)});
  }
  for (std::size_t k = 0; k < c.size(); ++k) segments.push_back({c[k], c[(k + 1) % c.size()]});
  segments.push_back({{-0.9, 0.9}, {0.9, 0.8}});
  for (int k = 0; k < 5; ++k) {
    const Point2 p{u(rng), u(rng)};
    segments.push_back({p, p});
  }
  const SegmentDistance index(segments), coarse(segments, 0.5);  // buckets of the segments, and of 1/16
  for (int q = 0; q < 20000; ++q) {
    const double spread = q % 3 == 0 ? 5.0 : 1.2;  // a third of the queries far outside the segments' box
    const Point2 p{spread * u(rng), spread * u(rng)};
    const long double exact = scanDistance(p, segments);
    const double limit = q % 2 == 0 ? INFINITY : 0.3 * std::fabs(u(rng));
    ASSERT_NEAR(index.distance(p, limit), std::min<long double>(exact, limit), 1e-12)
        << p.x << " " << p.y << " limit " << limit;
    ASSERT_NEAR(coarse.distance(p, limit), std::min<long double>(exact, limit), 1e-12)
        << p.x << " " << p.y << " limit " << limit;
  }
}

TEST(GradeNodeSizes, EqualsTheMinimumOverAllNodesOfTheirCones) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.01, 1.0);
  SizeGrid grid;
  grid.nx = 17;
  grid.ny = 11;
  grid.spacing = 0.05;
  for (double ratio : {1.0, 1.1, 1.2, 2.0}) {
    std::vector<double> v(grid.nodeCount());
    for (double& x : v) x = u(rng) * u(rng);
    std::vector<double> w = v;
    gradeNodeSizes(grid, ratio, w);
    const double c = (ratio - 1) * grid.spacing / std::sqrt(2.0);
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        double expected = INFINITY;
        for (int l = 0; l < grid.ny; ++l)
          for (int k = 0; k < grid.nx; ++k)
            expected = std::min(expected, v[l * grid.nx + k] + c * (std::abs(i - k) + std::abs(j - l)));
        ASSERT_NEAR(w[j * grid.nx + i], expected, 1e-14) << i << "," << j << " ratio " << ratio;
      }
  }
}

// A field with a steep attractor at a point, a box, a curve attractor and an expression: the raw parts
// change far faster than any grading allows.
SizeSpec steepSpec(double ratio) {
  SizeSpec spec;
  spec.sizeMax = 1.0;
  spec.grading = ratio;
  spec.attractors.push_back({SizeAttractor::Kind::Point, 0, {0.3, 0.7}, 0.002, 0.0, 1.0, 0.01});
  spec.attractors.push_back({SizeAttractor::Kind::Curve, 1, {}, 0.01, 0.02, 0.8, 0.05});
  spec.boxes.push_back({0.6, 0.1, 0.8, 0.2, 0.005, 0.0});
  spec.expressions.push_back("0.3 + 0.29 * sin(40 * x) * cos(35 * y)");
  return spec;
}

TEST(GradedSizeField, HoldsTheGradationBoundBetweenAnyTwoPoints) {
  const Curve hole = test::circleCurve(0.5, 0.5, 0.1, 40);
  Domain d = makeDomain({hole, square(0, 0, 1)});
  for (double ratio : {1.05, 1.2, 1.5, 3.0}) {
    const auto field = buildSizeField(steepSpec(ratio), d);
    const double g = ratio - 1;
    std::mt19937_64 rng(static_cast<std::uint64_t>(ratio * 1000));
    std::uniform_real_distribution<double> u(-0.2, 1.2);  // beyond the grid too
    std::normal_distribution<double> near(0.0, 1.0);
    double tightest = 0;  // the largest |dh| / (g |p - q|) seen: the bound is met, and not by a wide margin
    for (int k = 0; k < 300000; ++k) {
      const Point2 p{u(rng), u(rng)};
      const double scale = std::pow(10.0, -1 - 4 * std::fabs(u(rng)));  // pairs from 1e-6 apart to 0.1
      const Point2 q =
          k % 4 == 0 ? Point2{u(rng), u(rng)} : Point2{p.x + scale * near(rng), p.y + scale * near(rng)};
      const double hp = field->sizeAt(p), hq = field->sizeAt(q);
      const double dist = std::hypot(q.x - p.x, q.y - p.y);
      ASSERT_LE(std::fabs(hq - hp), g * dist + 1e-12 * std::max(hp, hq))
          << "R " << ratio << " at (" << p.x << ", " << p.y << ") and (" << q.x << ", " << q.y << ")";
      if (dist > 1e-9) tightest = std::max(tightest, std::fabs(hq - hp) / (g * dist));
    }
    EXPECT_GT(tightest, 0.7) << "R " << ratio << ": the field grows at the ratio somewhere";
    EXPECT_GT(field->smallest(), 0.0);
    EXPECT_LE(field->smallest(), 0.002 + g * 0.03);  // the point attractor's size, about
  }
}

TEST(GradedSizeField, NeverAboveWhatTheAttractorsAndBoxesAsk) {
  const Curve hole = test::circleCurve(0.5, 0.5, 0.1, 40);
  Domain d = makeDomain({hole, square(0, 0, 1)});
  SizeSpec spec = steepSpec(1.2);
  spec.expressions.clear();
  const auto field = buildSizeField(spec, d);
  std::vector<SegmentDistance::Segment> holeSegments;
  for (std::size_t k = 0; k < hole.size(); ++k)
    holeSegments.push_back({hole[k], hole[(k + 1) % hole.size()]});
  const auto threshold = [](const SizeAttractor& a, long double dist) -> long double {
    if (dist <= a.distMin) return a.sizeMin;
    if (dist >= a.distMax) return a.sizeMax;
    return a.sizeMin + (a.sizeMax - a.sizeMin) * (dist - a.distMin) / (a.distMax - a.distMin);
  };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 100000; ++k) {
    const Point2 p{u(rng), u(rng)};
    long double raw = *spec.sizeMax;
    const SizeAttractor& point = spec.attractors[0];
    raw = std::min(raw, threshold(point, std::hypot((long double)p.x - 0.3L, (long double)p.y - 0.7L)));
    raw = std::min(raw, threshold(spec.attractors[1], scanDistance(p, holeSegments)));
    const SizeBox& b = spec.boxes[0];
    if (p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1) raw = std::min<long double>(raw, b.size);
    ASSERT_LE(field->sizeAt(p), raw * (1 + 1e-12)) << p.x << " " << p.y;
  }
}

TEST(GradedSizeField, AFieldThatGrowsSlowlyIsKeptAsGiven) {
  Domain d = makeDomain({square(0, 0, 2)});
  SizeSpec spec;
  spec.expressions.push_back("0.05 + 0.01 * x + 0.02 * y");  // grows by 0.022 per unit: under R - 1 = 0.2
  const auto field = buildSizeField(spec, d);
  const SizeGrid& g = field->grid();
  for (int j = 0; j < g.ny; j += 7)
    for (int i = 0; i < g.nx; i += 5) {
      const Point2 p = g.node(i, j);
      EXPECT_NEAR(field->sizeAt(p), 0.05 + 0.01 * p.x + 0.02 * p.y, 1e-12);
    }
  // Linear on every grid triangle: exact between the nodes too (inside the grid).
  EXPECT_NEAR(field->sizeAt({0.123, 1.777}), 0.05 + 0.00123 + 0.03554, 1e-12);
  EXPECT_DOUBLE_EQ(field->ratio(), kDefaultGrading);
}

TEST(GradedSizeField, SizeMinAndSizeMaxBoundIt) {
  Domain d = makeDomain({square(0, 0, 1)});
  SizeSpec spec;
  spec.sizeMin = 0.05;
  spec.sizeMax = 0.3;
  spec.grading = 10;  // steep enough to reach the maximum within the square
  spec.attractors.push_back({SizeAttractor::Kind::Point, 0, {0.5, 0.5}, 0.001, 0.1, 0.3, 0.5});
  const auto field = buildSizeField(spec, d);
  EXPECT_DOUBLE_EQ(field->smallest(), 0.05);
  EXPECT_DOUBLE_EQ(field->largest(), 0.3);
  EXPECT_DOUBLE_EQ(field->sizeAt({0.5, 0.5}), 0.05);
  EXPECT_DOUBLE_EQ(field->sizeAt({0.0, 0.0}), 0.3);
}

TEST(SizeExpression, EvaluatesThroughMuParser) {
  const SizeExpression e("0.1 + 0.5 * sqrt(x^2 + y^2) + min(x, y)");
  EXPECT_NEAR(e.at({3, 4}), 0.1 + 2.5 + 3, 1e-15);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ImpossibleRequest& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SizeFieldErrors, NameTheOptionTheCurveAndThePoint) {
  Domain d = makeDomain({square(0, 0, 1)});
  EXPECT_EQ(messageOf([] { SizeExpression("0.1 +"); }),
            "--size-expr \"0.1 +\": Unexpected end of expression at position 6");
  EXPECT_EQ(messageOf([] { SizeExpression("0.1 + z"); }),
            "--size-expr \"0.1 + z\": Unexpected token \"z\" found at position 6.");
  SizeSpec negative;
  negative.expressions.push_back("x - 0.5");
  // The first node refused is the grid's corner, one spacing beyond the square's corner (0, 0).
  const std::string m = messageOf([&] { buildSizeField(negative, d); });
  EXPECT_EQ(m.rfind("--size-expr \"x - 0.5\": the size is -0.5", 0), 0u) << m;
  EXPECT_NE(m.find(" at (-"), std::string::npos) << m;
  EXPECT_NE(m.find("(it must be positive over the domain's bounding box)"), std::string::npos) << m;
  SizeSpec curve;
  curve.attractors.push_back({SizeAttractor::Kind::Curve, 3, {}, 0.01, 0.1, 0.5, 2});
  EXPECT_EQ(messageOf([&] { buildSizeField(curve, d); }),
            "--attractor curve:3:0.01:0.1:0.5:2: there is no curve 3 (the input has 1 curves)");
  SizeSpec s;
  s.sizeMax = 0;
  EXPECT_EQ(messageOf([&] { validateSizeSpec(s); }), "--size-max: a size must be a positive number, not 0");
  s.sizeMax = 1;
  s.sizeMin = -2;
  EXPECT_EQ(messageOf([&] { validateSizeSpec(s); }), "--size-min: a size must be a positive number, not -2");
  s.sizeMin.reset();
  s.grading = 0.9;
  EXPECT_EQ(messageOf([&] { validateSizeSpec(s); }),
            "--grading 0.9: the ratio must be at least 1 (1 keeps the size constant)");
  s.grading = 1.2;
  s.attractors.push_back({SizeAttractor::Kind::Curve, 1, {}, 0.01, 0.5, 0.5, 0.2});
  EXPECT_EQ(messageOf([&] { validateSizeSpec(s); }),
            "--attractor curve:1:0.01:0.5:0.5:0.2: the distance D2 must be at least D1");
  s.attractors.back() = {SizeAttractor::Kind::Curve, 1, {}, 0.0, 0.1, 0.5, 0.2};
  EXPECT_EQ(messageOf([&] { validateSizeSpec(s); }),
            "--attractor curve:1:0:0.1:0.5:0.2 (HMIN): a size must be a positive number, not 0");
  s.attractors.clear();
  s.boxes.push_back({0, 0, 1, 1, -1, 0.1});
  EXPECT_EQ(messageOf([&] { validateSizeSpec(s); }),
            "--size-box 0,0,1,1:-1:0.1: a size must be a positive number, not -1");
  s.boxes.back() = {1, 0, 0, 1, 1, 0.1};
  EXPECT_EQ(messageOf([&] { validateSizeSpec(s); }),
            "--size-box 1,0,0,1:1:0.1: the box needs X0 < X1 and Y0 < Y1");
}

}  // namespace
}  // namespace harley
