// Random edit sequences (seeded) on a square, a square with holes and an airfoil in a box, with both swap
// criteria: after every edit the mesh is valid, the curves are valid closed boundary chains (also by
// validateCurves), the carried linear field is exact, a refused edit changed nothing, and the criterion holds
// where the edits promise it; at the end, undoing every step gives back the first mesh bit for bit, and
// redoing them the last one.
#include <gtest/gtest.h>

#include <map>

#include "EditTestSupport.h"
#include "support/MeshChecks.h"

namespace harley::test::edit {
namespace {

enum class Mix {
  KeepCriterion,  // only edits that promise to keep the criterion everywhere
  Everything,     // swaps and moves without reoptimisation too
};

struct Counts {
  std::size_t ok = 0, refused = 0;
  std::map<EditKind, std::size_t> done;
};

Counts runSequence(Domain domain, SwapCriterion criterion, Mix mix, std::uint64_t seed, int steps) {
  Domain& d = domain;
  std::vector<double> values = fieldValues(d.mesh);
  VectorAttribute<double> attribute(values);
  DomainEditor editor(d, criterion);
  editor.attach(attribute);
  EditHistory history(0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (VertexId v : d.curves.back().vertices) {
    x0 = std::min(x0, d.mesh.point(v).x);
    x1 = std::max(x1, d.mesh.point(v).x);
    y0 = std::min(y0, d.mesh.point(v).y);
    y1 = std::max(y1, d.mesh.point(v).y);
  }
  const double size = std::max(x1 - x0, y1 - y0);
  const auto randomVertex = [&] {
    if (unit(rng) < 0.3) {  // a curve point
      const auto& c = d.curves[static_cast<std::size_t>(unit(rng) * d.curves.size())].vertices;
      return c[static_cast<std::size_t>(unit(rng) * c.size())];
    }
    return static_cast<VertexId>(unit(rng) * d.mesh.vertexCount());
  };
  const auto neighbour = [&](VertexId v) {
    const Triangle& T = d.mesh.triangle(d.mesh.vertexTriangle(v));
    const VertexId w = T.v[next3(T.indexOf(v))];
    return w == kInfiniteVertex ? T.v[prev3(T.indexOf(v))] : w;
  };

  const DomainImage first = image(d, &values);
  Counts counts;
  for (int step = 0; step < steps; ++step) {
    const DomainImage before = image(d, &values);
    const double pick = unit(rng);
    EditResult r;
    std::string what;
    std::size_t curveSizeOfDeleted = 0;
    if (pick < 0.3) {
      struct {
        VertexId a = kNoId, b = kNoId;
        double t = 0.0;
      } onEdge;
      Point2 p{x0 + unit(rng) * (x1 - x0), y0 + unit(rng) * (y1 - y0)};
      if (unit(rng) < 0.3) {  // on a curve segment
        const auto& c = d.curves[static_cast<std::size_t>(unit(rng) * d.curves.size())].vertices;
        const std::size_t k = static_cast<std::size_t>(unit(rng) * c.size());
        const Point2 a = d.mesh.point(c[k]), b = d.mesh.point(c[(k + 1) % c.size()]);
        const double t = 0.25 + 0.5 * unit(rng);
        p = {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        if (unit(rng) < 0.5) onEdge = {c[k], c[(k + 1) % c.size()], t};
      } else if (unit(rng) < 0.2) {  // on a free edge
        const VertexId v = randomVertex();
        onEdge = {v, neighbour(v), 0.2 + 0.6 * unit(rng)};
      }
      r = onEdge.t > 0 ? editor.insertVertexOnEdge(onEdge.a, onEdge.b, onEdge.t) : editor.insertVertex(p);
    } else if (pick < 0.55) {
      const VertexId v = randomVertex();
      for (const DomainCurve& c : d.curves)
        if (std::find(c.vertices.begin(), c.vertices.end(), v) != c.vertices.end())
          curveSizeOfDeleted = c.vertices.size();
      // Half of them forced: a curve corner goes too (the domain's shape changes, its validity must not).
      r = editor.deleteVertex(v, DeleteOptions{unit(rng) < 0.5});
    } else if (pick < 0.8) {
      const VertexId v = randomVertex();
      const Point2 p = d.mesh.point(v), q = d.mesh.point(neighbour(v));
      const double reach = (unit(rng) < 0.2 ? 4.0 : 0.6) * std::hypot(q.x - p.x, q.y - p.y);
      MoveOptions o;
      o.reoptimise = mix == Mix::KeepCriterion || unit(rng) < 0.5;
      o.force = unit(rng) < 0.5;
      r = editor.moveVertex(v, {p.x + reach * (2 * unit(rng) - 1), p.y + reach * (2 * unit(rng) - 1)}, o);
    } else if (pick < 0.88 && mix == Mix::Everything) {
      const VertexId v = randomVertex();
      r = editor.swapEdge(v, neighbour(v));
    } else if (pick < 0.94) {
      const Point2 c{x0 + unit(rng) * (x1 - x0), y0 + unit(rng) * (y1 - y0)};
      const double h = 0.1 * size;
      RegionSmoothingOptions o;
      o.coefficient = 0.5;
      o.iterations = 2;
      o.reoptimise = mix == Mix::KeepCriterion || unit(rng) < 0.5;
      r = editor.smoothRegion(unit(rng) < 0.5
                                  ? Region::box({c.x - h, c.y - h}, {c.x + h, c.y + h})
                                  : Region::polygon({{c.x - h, c.y}, {c.x, c.y - h}, {c.x + h, c.y + h}}),
                              o);
    } else {
      const Point2 c{x0 + unit(rng) * (x1 - x0), y0 + unit(rng) * (y1 - y0)};
      const double h = 0.08 * size;
      RegionRefinementOptions o;
      o.refinement.measure = ShapeMeasure::MinAngle;
      o.refinement.target = 25.0;
      o.refinement.straightBoundary = true;
      o.maxNewCells = 40;
      r = editor.refineRegion(Region::box({c.x - h, c.y - h}, {c.x + h, c.y + h}), o);
    }
    what = std::string(editKindName(r.kind)) + " at step " + std::to_string(step) + ": " + r.message;
    if (!r.ok()) {
      ++counts.refused;
      EXPECT_FALSE(r.message.empty());
      EXPECT_TRUE(image(d, &values) == before) << "refused " << what << " changed the domain";
      if (curveSizeOfDeleted == 3) {
        EXPECT_EQ(r.refusal, EditRefusal::CurveTooShort) << what;
      }
      continue;
    }
    ++counts.ok;
    ++counts.done[r.kind];
    history.record(r);
    EXPECT_EQ(validity(d.mesh), "") << what;
    EXPECT_EQ(curveProblem(d), "") << what;
    EXPECT_EQ(fieldProblem(d.mesh, values), "") << what;
    if (step % 10 == 0) {
      EXPECT_EQ(gridProblem(d), "") << what;
    }
    if (mix == Mix::KeepCriterion) {
      if (criterion == SwapCriterion::MaxMin) {
        const auto bad = nonDelaunayEdges(d.mesh);
        EXPECT_TRUE(bad.empty()) << what << ": edge " << bad.front().first << "-" << bad.front().second
                                 << " is not Delaunay";
      } else if (step == steps / 2) {
        std::string first;
        EXPECT_EQ(countMinMaxViolationsExact(d.mesh, &first), 0u) << what << ": " << first;
      }
    }
    if (::testing::Test::HasFailure()) break;
  }
  if (mix == Mix::KeepCriterion && criterion == SwapCriterion::MinMax) {
    std::string first;
    EXPECT_EQ(countMinMaxViolationsExact(d.mesh, &first), 0u) << first;
  }
  EXPECT_EQ(gridProblem(d), "");
  const DomainImage last = image(d, &values);
  while (history.canUndo()) {
    history.undo(editor);
    EXPECT_EQ(validity(d.mesh), "");
  }
  EXPECT_TRUE(image(d, &values) == first) << "undoing every step did not give back the first mesh";
  while (history.canRedo()) history.redo(editor);
  EXPECT_TRUE(image(d, &values) == last) << "redoing every step did not give back the last mesh";
  return counts;
}

void expectVariety(const Counts& c) {
  EXPECT_GT(c.ok, 0u);
  EXPECT_GT(c.refused, 0u);
  EXPECT_GT(c.done.count(EditKind::InsertVertex), 0u);
  EXPECT_GT(c.done.count(EditKind::DeleteVertex), 0u);
  EXPECT_GT(c.done.count(EditKind::MoveVertex), 0u);
}

struct Case {
  const char* shape;
  SwapCriterion criterion;
  Mix mix;
};

class EditSequence : public ::testing::TestWithParam<Case> {};

TEST_P(EditSequence, KeepsEveryInvariantAndUndoesExactly) {
  const Case c = GetParam();
  const std::string shape = c.shape;
  Domain d = shape == "square"  ? squareDomain(c.criterion, 500)
             : shape == "holes" ? holeyDomain(c.criterion, 700)
                                : airfoilDomain(c.criterion, 700);
  for (std::uint64_t seed : {11u, 12u}) {
    const Counts counts = runSequence(d, c.criterion, c.mix, seed * 7919 + shape.size(), 70);
    expectVariety(counts);

    if (::testing::Test::HasFailure()) break;
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, EditSequence,
                         ::testing::Values(Case{"square", SwapCriterion::MaxMin, Mix::KeepCriterion},
                                           Case{"holes", SwapCriterion::MaxMin, Mix::KeepCriterion},
                                           Case{"airfoil", SwapCriterion::MaxMin, Mix::KeepCriterion},
                                           Case{"square", SwapCriterion::MinMax, Mix::KeepCriterion},
                                           Case{"holes", SwapCriterion::MinMax, Mix::KeepCriterion},
                                           Case{"airfoil", SwapCriterion::MinMax, Mix::KeepCriterion},
                                           Case{"holes", SwapCriterion::MaxMin, Mix::Everything},
                                           Case{"airfoil", SwapCriterion::MinMax, Mix::Everything}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.shape) +
                                  (info.param.criterion == SwapCriterion::MaxMin ? "MaxMin" : "MinMax") +
                                  (info.param.mix == Mix::KeepCriterion ? "Keeping" : "Mixed");
                         });

}  // namespace
}  // namespace harley::test::edit
