// Refinement to a size field (refine/SizeMeasure.h, issue 19): after refinement every cell's longest edge is
// within kSizeTolerance of h at its centroid (checked by the test's own long double edge lengths), with a
// minimum angle at the same time; a cell limit stops it and says so; it ends by itself where h is far below
// the input's segments and next to sharp corners; and on the NLR 7301 with a threshold attractor the share
// of edges within [0.7, 1.4] of h at their midpoint, and the grading between neighbouring cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "domain/DomainTriangulation.h"
#include "pipeline/Refine.h"
#include "refine/SizeMeasure.h"
#include "size/BuildSizeField.h"
#include "support/Generators.h"
#include "support/TestData.h"

namespace harley {
namespace {

using Curve = std::vector<Point2>;

Domain makeDomain(const std::vector<Curve>& curves) {
  std::vector<bool> ccw;
  for (const Curve& c : curves) ccw.push_back(test::signedArea(c) > 0);
  return triangulateDomain(curves, ccw, {}, DomainOptions{});
}

long double length(const Point2& a, const Point2& b) {
  const long double dx = (long double)b.x - a.x, dy = (long double)b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

// The smallest angle of a cell in degrees, by the law of cosines in long double.
long double smallestAngle(const Point2& a, const Point2& b, const Point2& c) {
  const long double la = length(b, c), lb = length(c, a), lc = length(a, b);
  const auto angle = [](long double opp, long double s1, long double s2) {
    return std::acos(std::clamp((s1 * s1 + s2 * s2 - opp * opp) / (2 * s1 * s2), -1.0L, 1.0L)) * 180.0L /
           std::numbers::pi_v<long double>;
  };
  return std::min({angle(la, lb, lc), angle(lb, lc, la), angle(lc, la, lb)});
}

struct SizeCheck {
  std::size_t cells = 0, tooLong = 0, tooSharp = 0;
  long double worstRatio = 0;
};

SizeCheck checkCells(const Domain& d, const SizeField& field, double minAngle) {
  SizeCheck s;
  const Mesh& m = d.mesh;
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    ++s.cells;
    const Triangle& T = m.triangle(t);
    const Point2 a = m.point(T.v[0]), b = m.point(T.v[1]), c = m.point(T.v[2]);
    const long double longest = std::max({length(a, b), length(b, c), length(c, a)});
    const Point2 centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
    const long double ratio = longest / field.sizeAt(centroid);
    s.worstRatio = std::max(s.worstRatio, ratio);
    if (ratio > kSizeTolerance * (1 + 1e-12)) ++s.tooLong;
    if (minAngle > 0 && smallestAngle(a, b, c) < minAngle * (1 - 1e-9)) ++s.tooSharp;
  }
  return s;
}

pipeline::RefineOutcome refineTo(Domain& d, std::shared_ptr<const SizeField> field, double minAngle = 0,
                                 std::size_t maxCells = 0) {
  pipeline::RefineRequest r;
  r.sizeField = std::move(field);
  if (minAngle > 0) {
    r.options.measure = ShapeMeasure::MinAngle;
    r.options.target = minAngle;
  }
  r.options.maxCells = maxCells;
  return pipeline::refine(d, nullptr, r);
}

Curve square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

TEST(SizeRefinement, EveryCellWithinItsSizeOnAGradedBoxField) {
  Domain d = makeDomain({square(0, 0, 1)});
  SizeSpec spec;
  spec.sizeMax = 0.2;
  spec.boxes.push_back({0.4, 0.4, 0.6, 0.6, 0.01, 0.1});
  const auto field = buildSizeField(spec, d);
  const pipeline::RefineOutcome out = refineTo(d, field);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  EXPECT_TRUE(out.report.targetReached) << out.report.stopReason;
  const SizeCheck s = checkCells(d, *field, 0);
  EXPECT_EQ(s.tooLong, 0u) << "worst longest edge / h = " << s.worstRatio;
  // Fine at the box, coarse away from it: cells near (0.5, 0.5) are many times smaller than at the corners.
  EXPECT_GT(s.cells, 1000u);
  EXPECT_GT(s.worstRatio, 1.0L);  // refinement stops near the factor, not far below it
}

TEST(SizeRefinement, SizeAndMinimumAngleAtOnce) {
  const Curve main = test::readAirfoil("NLR7301-main.dat");
  Domain d = makeDomain({main, test::circleCurve(0.5, 0, 5, 40)});
  SizeSpec spec;
  spec.attractors.push_back({SizeAttractor::Kind::Curve, 1, {}, 0.02, 0.05, 0.4, 1.5});
  const auto field = buildSizeField(spec, d);
  const pipeline::RefineOutcome out = refineTo(d, field, 28);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  EXPECT_TRUE(out.report.stop == RefinementStop::TargetReached ||
              out.report.stop == RefinementStop::Unreachable)
      << out.report.stopReason;
  const SizeCheck s = checkCells(d, *field, 28);
  EXPECT_EQ(s.tooLong, 0u) << "worst " << s.worstRatio;
  // Only the cells the report owns up to (in a corner sharper than the angle) are below it.
  EXPECT_LE(s.tooSharp, out.report.cellsLeftBad);
}

TEST(SizeRefinement, StopsAtTheCellLimitAndSaysSo) {
  Domain d = makeDomain({square(0, 0, 1)});
  SizeSpec spec;
  spec.sizeMax = 1e-4;  // about 10^8 cells: far beyond the limit
  const auto field = buildSizeField(spec, d);
  const pipeline::RefineOutcome out = refineTo(d, field, 0, 20000);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  EXPECT_EQ(out.report.stop, RefinementStop::CellLimit);
  EXPECT_EQ(out.report.stopReason, "maximum number of cells reached");
  EXPECT_FALSE(out.report.targetReached);
  EXPECT_LE(d.mesh.cellCount(), 20000u);
  EXPECT_GE(d.mesh.cellCount(), 19990u);
}

TEST(SizeRefinement, EndsOnSharpSpikesWithSizesFarBelowTheirSegments) {
  // A star with 12 spikes of about 3 degrees: each spike's two long sides meet at a corner no refinement can
  // open, and the size (1e-3 of the star) is far below the input's segments.
  Curve star;
  for (int k = 0; k < 24; ++k) {
    const double a = k * std::numbers::pi / 12;
    const double r = k % 2 == 0 ? 1.0 : 0.05;
    star.push_back({r * std::cos(a), r * std::sin(a)});
  }
  Domain d = makeDomain({star});
  SizeSpec spec;
  spec.sizeMax = 0.01;
  const auto field = buildSizeField(spec, d);
  const pipeline::RefineOutcome out = refineTo(d, field, 20);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  EXPECT_NE(out.report.stop, RefinementStop::ImplicitCellLimit) << out.report.stopReason;
  const SizeCheck s = checkCells(d, *field, 0);
  EXPECT_EQ(s.tooLong, 0u) << "worst " << s.worstRatio;
}

// The NLR 7301 main element and flap in a far-field circle of radius 10 (as examples/case3.input without its
// slat), a threshold attractor on both elements: size 0.01 within 0.1, 0.5 beyond 2, gradation 1.2.
struct NlrResult {
  std::size_t edges = 0, inWindow = 0, cells = 0;
  std::size_t neighbourPairs = 0, neighboursWithinRatio = 0;
  double worstNeighbourRatio = 0;
  double smallestAngle = 180;
};

NlrResult nlrWithAttractor(double minAngle, int sizeSmoothingSweeps = kSizeSmoothingSweeps) {
  const Curve main = test::readAirfoil("NLR7301-main.dat"), flap = test::readAirfoil("NLR7301-flap.dat");
  Domain d = makeDomain({main, flap, test::circleCurve(0.5, 0, 10, 80)});
  SizeSpec spec;
  for (std::size_t k : {1u, 2u})
    spec.attractors.push_back({SizeAttractor::Kind::Curve, k, {}, 0.01, 0.1, 0.5, 2});
  spec.grading = 1.2;
  const auto field = buildSizeField(spec, d);
  pipeline::RefineRequest request;
  request.sizeField = field;
  if (minAngle > 0) {
    request.options.measure = ShapeMeasure::MinAngle;
    request.options.target = minAngle;
  }
  request.sizeSmoothingSweeps = sizeSmoothingSweeps;
  pipeline::refine(d, nullptr, request);
  std::string why;
  EXPECT_TRUE(d.mesh.isValid(&why)) << why;
  NlrResult r;
  const Mesh& m = d.mesh;
  // Each edge once: from the cell on one side, or from the only cell when it is a boundary edge.
  std::vector<long double> cellSize(m.triangleSlotCount(), 0);
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    ++r.cells;
    const Triangle& T = m.triangle(t);
    long double longest = 0;
    for (int i = 0; i < 3; ++i) {
      const Point2 a = m.point(T.v[(i + 1) % 3]), b = m.point(T.v[(i + 2) % 3]);
      longest = std::max(longest, length(a, b));
      const TriangleId u = T.n[i];
      if (m.isCell(u) && u < t) continue;
      ++r.edges;
      const long double ratio = length(a, b) / field->sizeAt({(a.x + b.x) / 2, (a.y + b.y) / 2});
      if (ratio >= 0.7L && ratio <= 1.4L) ++r.inWindow;
    }
    cellSize[t] = longest;
    r.smallestAngle =
        std::min<double>(r.smallestAngle, smallestAngle(m.point(T.v[0]), m.point(T.v[1]), m.point(T.v[2])));
  }
  // Neighbouring cells' sizes (longest edges) against the ratio plus 10%.
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = m.triangle(t).n[i];
      if (!m.isCell(u) || u < t) continue;
      const long double q = std::max(cellSize[t], cellSize[u]) / std::min(cellSize[t], cellSize[u]);
      ++r.neighbourPairs;
      r.neighboursWithinRatio += q <= 1.2L * 1.1L;
      r.worstNeighbourRatio = std::max<double>(r.worstNeighbourRatio, q);
    }
  }
  return r;
}

// The goal: at least 95% of the edges within [0.7, 1.4] of h at their midpoint (measured 98.4% by
// size alone, 96.6% with a minimum angle of 25 degrees as well, at about 20,000 cells).
TEST(SizeRefinement, Nlr7301ThresholdAttractorEdgesWithinTheWindow) {
  for (double angle : {0.0, 25.0}) {
    const NlrResult r = nlrWithAttractor(angle);
    const double share = double(r.inWindow) / double(r.edges);
    std::printf(
        "min angle %g: %zu cells, %zu edges, %.2f%% within [0.7, 1.4] h; neighbouring cells within 1.32: "
        "%.2f%%, worst %.3f; smallest angle %.2f\n",
        angle, r.cells, r.edges, 100 * share, 100.0 * r.neighboursWithinRatio / r.neighbourPairs,
        r.worstNeighbourRatio, r.smallestAngle);
    if (angle == 0) {
      EXPECT_GE(share, 0.95);
    } else {
      EXPECT_GE(r.smallestAngle, angle - 1e-9);  // no corner of this domain is sharper than 25 degrees
    }
    EXPECT_GT(r.cells, 15000u);
    EXPECT_LT(r.cells, 30000u);
  }
}

// The gradation in the result (issue 19): two cells sharing an edge differ in size (longest edge, the
// size measure's key, recomputed above from the mesh's points in long double) by at most the grading
// ratio plus 10% for at least 98% of the pairs, and by at most 1.5 times the ratio for every pair; with a
// minimum angle of 25 degrees as well, 97% and twice the ratio (docs/user-guide.md, "Neighbouring cells").
// Measured 98.5% (worst 1.57) and 97.8% (worst 2.32). The size smoothing is what meets it: refinement
// alone leaves 89.6% (worst 2.03) and 88.7%, so the last case fails if the mechanism is switched off.
TEST(SizeRefinement, Nlr7301NeighbouringCellsWithinTheGrading) {
  const double ratio = 1.2;
  const NlrResult bySize = nlrWithAttractor(0);
  const double share = double(bySize.neighboursWithinRatio) / double(bySize.neighbourPairs);
  EXPECT_GE(share, 0.98);
  EXPECT_LE(bySize.worstNeighbourRatio, 1.5 * ratio);
  EXPECT_GE(double(bySize.inWindow) / double(bySize.edges), 0.95);

  const NlrResult withAngle = nlrWithAttractor(25);
  EXPECT_GE(double(withAngle.neighboursWithinRatio) / double(withAngle.neighbourPairs), 0.97);
  EXPECT_LE(withAngle.worstNeighbourRatio, 2 * ratio);
  EXPECT_GE(withAngle.smallestAngle, 25 - 1e-9);

  const NlrResult refinedOnly = nlrWithAttractor(0, 0);
  EXPECT_LT(double(refinedOnly.neighboursWithinRatio) / double(refinedOnly.neighbourPairs), 0.95);
  // The smoothing never made the smallest angle worse (it sits at the input's points in the slot).
  EXPECT_GE(bySize.smallestAngle, refinedOnly.smallestAngle);
  EXPECT_NEAR(double(bySize.cells), double(refinedOnly.cells), 0.01 * refinedOnly.cells);
}

}  // namespace
}  // namespace harley
