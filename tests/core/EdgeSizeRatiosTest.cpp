// The share of edges within [0.7, 1.4] of their size (size/EdgeSizeRatios.h, issue 19), against the test's
// own count: the cells' edges collected as sorted vertex pairs (so each edge once, shared or on a curve),
// each length over a field the test evaluates itself at the midpoint, in long double.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <utility>

#include "domain/DomainTriangulation.h"
#include "size/EdgeSizeRatios.h"
#include "support/Generators.h"

namespace harley {
namespace {

class LinearField final : public SizeField {
 public:
  double sizeAt(const Point2& p) const override { return 0.05 + 0.04 * p.x + 0.01 * p.y; }
};

TEST(EdgeSizeRatios, CountsEachEdgeOnceAndTheShareInTheWindow) {
  const std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Point2> hole{{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}};  // clockwise: a hole
  const std::vector<Point2> interior = test::uniformPoints(400, 7, 0.02, 0.98);
  std::vector<Point2> inside;
  for (const Point2& p : interior)
    if (!(p.x > 0.38 && p.x < 0.62 && p.y > 0.38 && p.y < 0.62)) inside.push_back(p);
  const Domain d = triangulateDomain({hole, square}, {false, true}, inside, DomainOptions{});
  const Mesh& mesh = d.mesh;
  std::map<std::pair<VertexId, VertexId>, int> edges;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t)) continue;
    const Triangle& tri = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const VertexId a = tri.v[i], b = tri.v[(i + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::size_t within = 0;
  for (const auto& [e, count] : edges) {
    const Point2 a = mesh.point(e.first), b = mesh.point(e.second);
    const long double mx = (a.x + (long double)b.x) / 2, my = (a.y + (long double)b.y) / 2;
    const long double h = 0.05L + 0.04L * mx + 0.01L * my;
    const long double ratio = std::hypot((long double)b.x - a.x, (long double)b.y - a.y) / h;
    within += ratio >= 0.7L && ratio <= 1.4L;
  }
  const LinearField field;
  const EdgeSizeRatios r = edgeSizeRatios(mesh, field);
  ASSERT_EQ(r.ratios.size(), edges.size());
  EXPECT_EQ(r.within, within);
  EXPECT_GT(within, 0u);
  EXPECT_LT(within, edges.size());
  EXPECT_DOUBLE_EQ(r.share(), double(within) / double(edges.size()));
  const auto [lo, hi] = std::minmax_element(r.ratios.begin(), r.ratios.end());
  EXPECT_GT(*lo, 0.0);
  EXPECT_GT(*hi, *lo);
}

TEST(EdgeSizeRatios, NoCellsNoShare) {
  const LinearField field;
  const EdgeSizeRatios r = edgeSizeRatios(Mesh{}, field);
  EXPECT_TRUE(r.ratios.empty());
  EXPECT_EQ(r.share(), 0.0);
}

// The worker's form: the plain result while not told to stop; nothing once told, also when told midway
// (the field sets the flag at its 100th size, and the loop must notice it at its next poll).
class StoppingField final : public SizeField {
 public:
  explicit StoppingField(std::atomic<bool>& stop) : stop_(stop) {}
  double sizeAt(const Point2& p) const override {
    if (++calls_ == 100) stop_ = true;
    return 0.05 + 0.04 * p.x + 0.01 * p.y;
  }

 private:
  std::atomic<bool>& stop_;
  mutable int calls_ = 0;
};

TEST(EdgeSizeRatios, AWorkerToldToStopGetsNothing) {
  const std::vector<Point2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Domain d =
      triangulateDomain({square}, {true}, test::uniformPoints(20000, 8, 0.01, 0.99), DomainOptions{});
  ASSERT_GT(d.mesh.triangleSlotCount(), 3 * 4096u);
  const LinearField field;
  std::atomic<bool> stop = false;
  const std::optional<EdgeSizeRatios> whole = edgeSizeRatios(d.mesh, field, stop);
  ASSERT_TRUE(whole.has_value());
  const EdgeSizeRatios plain = edgeSizeRatios(d.mesh, field);
  EXPECT_EQ(whole->ratios, plain.ratios);
  EXPECT_EQ(whole->within, plain.within);
  stop = true;
  EXPECT_FALSE(edgeSizeRatios(d.mesh, field, stop).has_value());
  std::atomic<bool> later = false;
  const StoppingField stopping(later);
  EXPECT_FALSE(edgeSizeRatios(d.mesh, stopping, later).has_value());
}

}  // namespace
}  // namespace harley
