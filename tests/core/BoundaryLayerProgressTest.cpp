// The boundary layer's progress and Cancel (pipeline::growBoundaryLayers with a ProgressObserver, as the
// studio's layer worker runs it): the insertion's reports are of one total, never go back and end at it;
// the planning reports its rounds; a Cancel from the observer, in the planning or midway through the
// insertion, throws OperationCancelled and leaves the domain given exactly as it was; and an observer
// changes nothing of the layer grown.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "domain/DomainTriangulation.h"
#include "layers/LayerPlan.h"
#include "pipeline/BoundaryLayers.h"
#include "support/Generators.h"
#include "support/Shapes.h"
#include "util/Errors.h"

namespace harley {
namespace {

// Two cylinders side by side in a far-field circle; layers on both.
Domain twoCylinders() {
  const std::vector<std::vector<Point2>> curves{test::circleCurve(0.0, 0.0, 0.5, 96),
                                                test::circleCurve(1.3, 0.0, 0.5, 96),
                                                test::circleCurve(0.6, 0.0, 8.0, 96)};
  std::vector<bool> ccw;
  for (const auto& c : curves) ccw.push_back(test::signedArea(c) > 0);
  return triangulateDomain(curves, ccw, {}, DomainOptions{});
}

pipeline::BoundaryLayerRequest request() {
  pipeline::BoundaryLayerRequest r;
  r.walls = {1, 2};
  r.firstHeight = 2e-3;
  r.growth = 1.2;
  r.maxLayers = 12;
  r.maxLayersGiven = true;
  return r;
}

struct Report {
  std::string stage;
  std::size_t done, total;
};

// Records every report; asks for Cancel once `cancelAfter` reports of `cancelStage` were made.
class RecordingObserver : public ProgressObserver {
 public:
  std::vector<Report> reports;
  std::string cancelStage;
  std::size_t cancelAfter = 0;

  void progress(std::string_view stage, std::size_t done, std::size_t total) override {
    reports.push_back({std::string(stage), done, total});
  }
  bool cancelRequested() const override {
    if (cancelStage.empty()) return false;
    std::size_t seen = 0;
    for (const Report& r : reports) seen += r.stage == cancelStage;
    return seen >= cancelAfter;
  }
  std::vector<Report> of(const std::string& stage) const {
    std::vector<Report> out;
    for (const Report& r : reports)
      if (r.stage == stage) out.push_back(r);
    return out;
  }
};

// The whole mesh and the curves, compared slot by slot.
void expectSameDomain(const Domain& a, const Domain& b) {
  ASSERT_EQ(a.mesh.vertexCount(), b.mesh.vertexCount());
  ASSERT_EQ(a.mesh.triangleSlotCount(), b.mesh.triangleSlotCount());
  for (VertexId v = 0; v < a.mesh.vertexCount(); ++v) {
    ASSERT_EQ(a.mesh.point(v).x, b.mesh.point(v).x) << "vertex " << v;
    ASSERT_EQ(a.mesh.point(v).y, b.mesh.point(v).y) << "vertex " << v;
  }
  for (TriangleId t = 0; t < a.mesh.triangleSlotCount(); ++t) {
    ASSERT_EQ(a.mesh.triangle(t).v, b.mesh.triangle(t).v) << "triangle " << t;
    ASSERT_EQ(a.mesh.triangle(t).n, b.mesh.triangle(t).n) << "triangle " << t;
    ASSERT_EQ(a.mesh.isCell(t), b.mesh.isCell(t)) << "triangle " << t;
    for (int i = 0; i < 3; ++i) ASSERT_EQ(a.mesh.isConstrained(t, i), b.mesh.isConstrained(t, i));
  }
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (std::size_t c = 0; c < a.curves.size(); ++c) EXPECT_EQ(a.curves[c].vertices, b.curves[c].vertices);
}

TEST(BoundaryLayerProgress, MonotoneAndEndingAtItsTotal) {
  Domain d = twoCylinders();
  RecordingObserver observer;
  const pipeline::BoundaryLayerOutcome out = pipeline::growBoundaryLayers(d, request(), nullptr, &observer);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;

  const std::vector<Report> plan = observer.of(kLayerPlanStage);
  ASSERT_FALSE(plan.empty());
  for (std::size_t k = 0; k < plan.size(); ++k) EXPECT_EQ(plan[k].done, k) << "round " << k;

  const std::vector<Report> insert = observer.of(kLayerInsertStage);
  ASSERT_GE(insert.size(), 10u) << "the bar should move, not jump";
  std::size_t points = 0;
  for (const pipeline::WallLayerSummary& w : out.walls) points += w.points;
  const std::size_t total = insert.front().total;
  EXPECT_GT(total, points);  // the points, then the cells' sides
  for (std::size_t k = 0; k < insert.size(); ++k) {
    EXPECT_EQ(insert[k].total, total);
    EXPECT_LE(insert[k].done, total);
    if (k > 0) {
      EXPECT_GE(insert[k].done, insert[k - 1].done) << "report " << k;
    }
  }
  EXPECT_EQ(insert.back().done, total);
  // The planning comes first, then the insertion alone.
  EXPECT_EQ(observer.reports.front().stage, kLayerPlanStage);
  EXPECT_EQ(observer.reports.back().stage, kLayerInsertStage);

  // The same layer without an observer.
  Domain without = twoCylinders();
  const pipeline::BoundaryLayerOutcome plain = pipeline::growBoundaryLayers(without, request(), nullptr);
  expectSameDomain(without, d);
  EXPECT_EQ(plain.cells->cells, out.cells->cells);
}

TEST(BoundaryLayerProgress, CancelLeavesTheDomainAsItWas) {
  for (const char* stage : {kLayerPlanStage, kLayerInsertStage}) {
    SCOPED_TRACE(stage);
    Domain d = twoCylinders();
    const Domain before = d;
    RecordingObserver observer;
    observer.cancelStage = stage;
    observer.cancelAfter = stage == std::string(kLayerPlanStage) ? 1 : 5;  // midway through the points
    EXPECT_THROW(pipeline::growBoundaryLayers(d, request(), nullptr, &observer), OperationCancelled);
    const std::vector<Report> reports = observer.of(stage);
    ASSERT_EQ(reports.size(), observer.cancelAfter);
    if (stage == std::string(kLayerInsertStage)) {
      EXPECT_LT(reports.back().done, reports.back().total);
    }
    std::string why;
    ASSERT_TRUE(d.mesh.isValid(&why)) << why;
    expectSameDomain(d, before);
  }
}

}  // namespace
}  // namespace harley
