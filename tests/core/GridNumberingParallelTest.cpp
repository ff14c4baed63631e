// The grid's numbering on several threads (mesh/GridConversion.cpp, issue 20 item 5): cells and interior
// edges numbered as the loop in order numbers them, for a point cloud's grid and for a mesh with cells
// outside the domain, so the file written is the same whatever the thread count.
#include <gtest/gtest.h>

#include "mesh/GridConversion.h"
#include "support/Generators.h"
#include "support/ThreadCountScope.h"
#include "triangulate/Triangulation.h"
#include "util/Parallel.h"

namespace harley {
namespace {

using test::ThreadCountScope;

void expectSameGrid(const Grid& a, const Grid& b) {
  EXPECT_EQ(a.cellCount, b.cellCount);
  EXPECT_EQ(a.points, b.points);
  EXPECT_TRUE(a.edgeVertices == b.edgeVertices);
  EXPECT_TRUE(a.edgeCells == b.edgeCells);
  EXPECT_EQ(a.boundaryEdges, b.boundaryEdges);
  EXPECT_EQ(a.boundaryCurve, b.boundaryCurve);
  EXPECT_EQ(a.curveStart, b.curveStart);
}

Mesh cloudMesh() {
  TriangulationOptions options;
  options.threads = 1;
  Mesh mesh = triangulatePointCloud(test::uniformPoints(60000, 21), options).mesh;
  EXPECT_GT(mesh.triangleSlotCount(), 1u << 16);  // above the numbering's parallel threshold
  return mesh;
}

TEST(GridNumberingParallel, APointCloudsGridIsTheSameWithOneToThreeThreads) {
  const Mesh mesh = cloudMesh();
  Grid one;
  {
    ThreadCountScope scope(1);
    one = gridFromMesh(mesh);
  }
  EXPECT_EQ(one.edgeVertices.size(), 3 * mesh.vertexCount() - one.curveStart[1] - 3);
  for (unsigned threads : {2u, 3u}) {
    ThreadCountScope scope(threads);
    expectSameGrid(gridFromMesh(mesh), one);
  }
}

TEST(GridNumberingParallel, CellsOutsideTheDomainAreSkippedAlike) {
  Mesh mesh = cloudMesh();
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); t += 7)
    if (!mesh.isGhost(t)) mesh.setOutside(t, true);
  Grid one;
  {
    ThreadCountScope scope(1);
    one = gridFromDomain(mesh, {});
  }
  EXPECT_EQ(one.cellCount, mesh.cellCount());
  ThreadCountScope scope(2);
  expectSameGrid(gridFromDomain(mesh, {}), one);
}

}  // namespace
}  // namespace harley
