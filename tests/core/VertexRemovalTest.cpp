// The mesh surgery of a vertex removal (mesh/VertexRemoval.h), on its own: the star replaced by an
// ear-clipped fill, ids and slots compacted, the hooks told of every write beyond the star.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "mesh/Connectivity.h"
#include "mesh/VertexRemoval.h"
#include "triangulate/Triangulation.h"

namespace harley {
namespace {

RemovalStar starOf(const Mesh& mesh, VertexId v) {
  RemovalStar s;
  forEachTriangleAround(mesh, v, [&](TriangleId t, int k) {
    const Triangle& T = mesh.triangle(t);
    s.triangles.push_back(t);
    s.ring.push_back(T.v[next3(k)]);
    s.outer.push_back(T.n[k]);
    s.linkConstrained.push_back(mesh.isConstrained(t, k));
  });
  return s;
}

TEST(VertexRemoval, RemovesInteriorVerticesKeepingTheMeshValidAndDense) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point2> points;
  for (int i = 0; i < 300; ++i) points.push_back({u(rng), u(rng)});
  Mesh mesh = triangulatePointCloud(points, {}).mesh;
  std::size_t removed = 0;
  for (VertexId v = 0; v < mesh.vertexCount() && removed < 60; v += 3) {
    const RemovalStar s = starOf(mesh, v);
    bool ghost = false;
    for (TriangleId t : s.triangles) ghost = ghost || mesh.isGhost(t);
    if (ghost) continue;  // a hull vertex: its cavity is not a polygon of real triangles
    CavityFill fill;
    ASSERT_TRUE(earClip(mesh, s.ring, fill.triangles));
    fill.outside.assign(fill.triangles.size(), 0);
    const std::size_t vertices = mesh.vertexCount(), slots = mesh.triangleSlotCount();
    const VertexId last = static_cast<VertexId>(vertices - 1);
    const Point2 lastPoint = mesh.point(last);
    std::size_t slotMoves = 0, vertexMoves = 0;
    RemovalHooks hooks;
    hooks.beforeSlotMoves = [&](TriangleId t) {
      EXPECT_EQ(t, mesh.triangleSlotCount() - 1);
      ++slotMoves;
    };
    hooks.beforeVertexMoves = [&](VertexId x) {
      EXPECT_EQ(x, last);
      ++vertexMoves;
    };
    hooks.beforeCornerRenamed = [&](TriangleId t) { EXPECT_GE(mesh.triangle(t).indexOf(last), 0); };
    const VertexRemoval r = removeVertex(mesh, v, s, fill, hooks);
    ++removed;
    EXPECT_EQ(r.lastVertex, last);
    EXPECT_EQ(r.cavity.size(), s.ring.size() - 2);
    EXPECT_EQ(mesh.vertexCount(), vertices - 1);
    EXPECT_EQ(mesh.triangleSlotCount(), slots - 2);
    EXPECT_LE(slotMoves, 2u);
    EXPECT_EQ(vertexMoves, 1u);
    if (v != last) {
      EXPECT_EQ(mesh.point(v), lastPoint);  // the last vertex took the removed one's id
    }
    std::string why;
    ASSERT_TRUE(mesh.isValid(&why)) << why;
  }
  EXPECT_GT(removed, 30u);
}

}  // namespace
}  // namespace harley
