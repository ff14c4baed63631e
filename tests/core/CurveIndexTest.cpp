// The one curve model (domain/CurveIndex.h): built from a domain's curves, kept in step by the insertion
// mechanism when a boundary segment is split, and by unlink and renumber when a vertex goes; its lists and
// positions always those of the curves it stands for. Every test runs on both storages (Dense for
// refinement, Sparse for the studio's editor): they must behave alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "domain/CurveIndex.h"
#include "domain/DomainTriangulation.h"
#include "triangulate/Inserter.h"

namespace harley {
namespace {

Domain squareWithHole() {
  const std::vector<Point2> interior{{0.5, 0.5}, {3.5, 0.5}, {2.0, 3.5}, {0.5, 2.0}, {3.5, 3.5}};
  return triangulateDomain({{{1, 1}, {1, 3}, {3, 3}, {3, 1}}, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}},
                           {false, true}, interior, DomainOptions{});
}

class CurveIndexStorage : public ::testing::TestWithParam<CurveIndex::Storage> {};

void expectSameAs(const CurveIndex& index, const std::vector<DomainCurve>& curves) {
  ASSERT_EQ(index.curveCount(), curves.size());
  for (std::uint32_t k = 0; k < curves.size(); ++k) {
    const std::vector<VertexId>& c = curves[k].vertices;
    EXPECT_EQ(index.vertices(k), c);
    for (std::size_t p = 0; p < c.size(); ++p) {
      const CurveIndex::Entry e = index.at(c[p]);
      EXPECT_EQ(e.curve, k);
      EXPECT_EQ(e.next, c[(p + 1) % c.size()]);
      EXPECT_EQ(e.previous, c[(p + c.size() - 1) % c.size()]);
      EXPECT_EQ(index.position(c[p]), p);
    }
  }
}

TEST_P(CurveIndexStorage, StandsForTheCurvesItWasMadeOf) {
  const Domain d = squareWithHole();
  const CurveIndex index(d.curves, d.mesh.vertexCount(), GetParam());
  expectSameAs(index, d.curves);
  EXPECT_FALSE(index.at(VertexId(d.mesh.vertexCount() - 1)).onCurve());   // an interior point
  EXPECT_FALSE(index.at(VertexId(d.mesh.vertexCount() + 10)).onCurve());  // beyond the end
  const std::vector<VertexId>& outer = d.curves[1].vertices;
  VertexId first = kNoId;
  EXPECT_EQ(index.segmentCurve(outer[2], outer[1], &first), 1u);
  EXPECT_EQ(first, outer[1]);
  EXPECT_EQ(index.segmentCurve(outer[0], outer[2]), kNoId);
}

TEST_P(CurveIndexStorage, AnInsertionOnASegmentLinksTheVertexBetweenItsEnds) {
  Domain d = squareWithHole();
  CurveIndex index(d.curves, d.mesh.vertexCount(), GetParam());
  Inserter inserter(d.mesh, SwapCriterion::MaxMin);
  inserter.setObserver(&index);
  // Split every boundary segment once, then put a point inside: the lists follow the splits, in order.
  std::vector<DomainCurve> expected = d.curves;
  for (std::uint32_t k = 0; k < d.curves.size(); ++k) {
    const std::vector<VertexId> c = d.curves[k].vertices;
    for (std::size_t p = 0; p < c.size(); ++p) {
      const VertexId a = c[p], b = c[(p + 1) % c.size()];
      TriangleId t = kNoId;
      int i = -1;
      for (TriangleId u = 0; u < d.mesh.triangleSlotCount() && t == kNoId; ++u)
        for (int j = 0; j < 3; ++j) {
          const Triangle& U = d.mesh.triangle(u);
          if (U.v[next3(j)] == a && U.v[prev3(j)] == b) t = u, i = j;
        }
      ASSERT_NE(t, kNoId);
      ASSERT_TRUE(d.mesh.isConstrained(t, i));
      const Point2 m{0.5 * (d.mesh.point(a).x + d.mesh.point(b).x),
                     0.5 * (d.mesh.point(a).y + d.mesh.point(b).y)};
      const VertexId v = inserter.insertAt(m, {Location::Kind::OnEdge, t, i}).vertex;
      std::vector<VertexId>& e = expected[k].vertices;
      e.insert(std::find(e.begin(), e.end(), a) + 1, v);
      EXPECT_EQ(index.at(v).previous, a);
      EXPECT_EQ(index.at(v).next, b);
    }
  }
  const VertexId inside = inserter.insert({2.0, 0.5}, 0).vertex;
  EXPECT_FALSE(index.at(inside).onCurve());
  expectSameAs(index, expected);
  std::vector<DomainCurve> written = d.curves;
  index.writeTo(written);
  for (std::size_t k = 0; k < written.size(); ++k) EXPECT_EQ(written[k].vertices, expected[k].vertices);
}

TEST_P(CurveIndexStorage, UnlinkAndRenumberFollowARemovalsCompaction) {
  const Domain d = squareWithHole();
  CurveIndex index(d.curves, d.mesh.vertexCount(), GetParam());
  std::vector<DomainCurve> expected = d.curves;
  // Remove the outer curve's first point: its neighbours join and the list begins at the next one.
  const VertexId gone = expected[1].vertices.front();
  index.unlink(gone);
  expected[1].vertices.erase(expected[1].vertices.begin());
  EXPECT_FALSE(index.at(gone).onCurve());
  expectSameAs(index, expected);
  // The hole's third point takes the freed id, as the last vertex takes a deleted one's.
  const VertexId from = expected[0].vertices[2];
  index.renumber(from, gone);
  expected[0].vertices[2] = gone;
  EXPECT_FALSE(index.at(from).onCurve());
  expectSameAs(index, expected);
}

INSTANTIATE_TEST_SUITE_P(BothStorages, CurveIndexStorage,
                         ::testing::Values(CurveIndex::Storage::Dense, CurveIndex::Storage::Sparse),
                         [](const auto& info) {
                           return info.param == CurveIndex::Storage::Dense ? std::string("Dense")
                                                                           : std::string("Sparse");
                         });

}  // namespace
}  // namespace harley
