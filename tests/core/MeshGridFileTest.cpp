// The grid file written straight from a mesh and its numbering (mesh/MeshGridFile.h, issue 20 item 5):
// byte for byte the file of the grid built from the same numbering (writeGridFile of gridFromNumbering),
// for point clouds and refined domains with holes, small (one window) and large (windows on every thread),
// with one to three threads; and a numbering whose counts are not the mesh's leaves the target as it was.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "mesh/GridConversion.h"
#include "mesh/MeshGridFile.h"
#include "refine/Refinement.h"
#include "support/Generators.h"
#include "support/Shapes.h"
#include "support/ThreadCountScope.h"
#include "triangulate/Triangulation.h"
#include "util/Parallel.h"

namespace harley {
namespace {

using test::ThreadCountScope;

bool counterClockwise(const std::vector<Point2>& curve) {
  double area = 0;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const Point2 &a = curve[k], &b = curve[(k + 1) % curve.size()];
    area += a.x * b.y - b.x * a.y;
  }
  return area > 0;
}

// The shape's domain refined to about `cells` cells.
Domain refinedDomain(const test::Shape& shape, std::size_t cells) {
  std::vector<bool> ccw;
  for (const std::vector<Point2>& curve : shape.curves) ccw.push_back(counterClockwise(curve));
  Domain d = triangulateDomain(shape.curves, ccw, shape.interior, {});
  RefinementOptions r;
  r.maxCells = cells;
  refineDomain(d, r);
  return d;
}

// `whole`: a grid the reader takes (its boundary all on curves), read back too.
void expectSameFile(const Mesh& mesh, const GridNumbering& numbering, const std::string& what,
                    bool whole = true) {
  for (unsigned threads : {1u, 2u, 3u}) {
    ThreadCountScope scope(threads);
    const std::string straight = formatGridOfMesh(mesh, numbering);
    EXPECT_EQ(straight, formatGrid(gridFromNumbering(mesh, numbering)))
        << what << ", " << threads << " threads";
    if (!whole) continue;
    // And it is a grid the reader takes, with the numbering's counts.
    const Grid read = parseGridText(straight, what);
    EXPECT_EQ(read.cellCount, numbering.cellCount) << what;
    EXPECT_EQ(read.edgeVertices.size(), numbering.edgeCount()) << what;
  }
}

TEST(MeshGridFile, APointCloudsFileIsTheGridsFile) {
  for (std::size_t n : {3u, 50u, 60000u}) {
    const Mesh mesh = test::uniformCloudMesh(n, n + 5);
    expectSameFile(mesh, numberPointCloudGrid(mesh), std::to_string(n) + " points");
  }
  const Mesh lattice = [] {
    TriangulationOptions options;
    options.threads = 1;
    return triangulatePointCloud(test::squareLattice(220), options).mesh;  // collinear hull points
  }();
  ASSERT_GT(lattice.triangleSlotCount(), 2u << 15);  // several windows of slots
  expectSameFile(lattice, numberPointCloudGrid(lattice), "lattice");
}

TEST(MeshGridFile, ADomainsFileIsTheGridsFile) {
  for (const test::Shape& shape : {test::nestedHoles(2), test::slitDomain(), test::coastline(6, 3)}) {
    const Domain d = refinedDomain(shape, 70000);
    expectSameFile(d.mesh, numberDomainGrid(d.mesh, curveVertices(d.curves)), shape.name);
  }
  // Cells outside the domain everywhere, and no curves (not a whole grid: its cells' sides on the holes are
  // no edges of it).
  Mesh holes = test::uniformCloudMesh(60000, 9);
  for (TriangleId t = 0; t < holes.triangleSlotCount(); t += 7)
    if (!holes.isGhost(t)) holes.setOutside(t, true);
  expectSameFile(holes, numberDomainGrid(holes, {}), "every 7th slot outside", false);
}

TEST(MeshGridFile, ANumberingThatMiscountsLeavesTheTargetAsItWas) {
  const Mesh mesh = test::uniformCloudMesh(60000, 4);
  GridNumbering numbering = numberPointCloudGrid(mesh);
  numbering.interiorBefore.back() += 1;
  const std::string path = ::testing::TempDir() + "mesh-grid-file-miscounted.grid";
  { std::ofstream(path) << "the user's file\n"; }
  EXPECT_THROW(writeGridFileOfMesh(path, mesh, numbering), std::logic_error);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "the user's file\n");
  EXPECT_THROW(gridFromNumbering(mesh, numbering), std::logic_error);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace harley
