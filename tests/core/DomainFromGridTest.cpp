// Rebuilding a domain from a grid file: the cells come back exactly, the outside is filled so the mesh is
// complete and valid, and writing it again gives the same grid; for point clouds, concave and multiply
// connected domains, refined or not.
#include <gtest/gtest.h>

#include <set>

#include "domain/CurveValidation.h"
#include "domain/DomainFromGrid.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "support/Generators.h"
#include "support/MeshChecks.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace harley {
namespace {

std::set<std::pair<std::uint32_t, std::uint32_t>> undirected(const Grid& g) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& e : g.edgeVertices) edges.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  return edges;
}

// grid -> domain -> grid: the same points, cells, boundary and curves, and the same edges.
void roundTrip(const Grid& grid, const std::string& name) {
  SCOPED_TRACE(name);
  const Domain d = domainFromGrid(grid);
  std::string why;
  ASSERT_TRUE(d.mesh.isValid(&why)) << why;
  EXPECT_EQ(d.mesh.cellCount(), grid.cellCount);
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : d.curves) curves.push_back(c.vertices);
  const Grid again = gridFromDomain(d.mesh, curves);
  EXPECT_EQ(again.points, grid.points);
  EXPECT_EQ(again.cellCount, grid.cellCount);
  EXPECT_EQ(again.curveStart, grid.curveStart);
  EXPECT_EQ(again.boundaryCurve, grid.boundaryCurve);
  ASSERT_EQ(again.boundaryEdges.size(), grid.boundaryEdges.size());
  for (std::size_t k = 0; k < grid.boundaryEdges.size(); ++k)
    EXPECT_EQ(again.edgeVertices[again.boundaryEdges[k]], grid.edgeVertices[grid.boundaryEdges[k]]);
  EXPECT_EQ(undirected(again), undirected(grid));
  // And the text the file reader accepts.
  EXPECT_NO_THROW(parseGridText(formatGrid(again), name));
}

TEST(DomainFromGrid, PointCloudGridsComeBackExactly) {
  for (SwapCriterion c : {SwapCriterion::MaxMin, SwapCriterion::MinMax}) {
    TriangulationOptions o;
    o.criterion = c;
    roundTrip(gridFromMesh(triangulatePointCloud(test::uniformPoints(3000, 41), o).mesh), "cloud");
  }
  roundTrip(gridFromMesh(triangulatePointCloud(test::squareLattice(20), {}).mesh), "lattice");
}

TEST(DomainFromGrid, ConcaveAndMultiplyConnectedGridsComeBack) {
  // An L-shaped grid made by hand: concave, so the outside fills a notch.
  Grid notch;
  notch.points = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  notch.cellCount = 4;
  notch.edgeVertices = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 0}, {0, 2}, {0, 3}, {0, 4}};
  notch.edgeCells = {{0, kNoId}, {0, kNoId}, {1, kNoId}, {2, kNoId}, {3, kNoId},
                     {3, kNoId}, {1, 0},     {2, 1},     {3, 2}};
  notch.boundaryEdges = {0, 1, 2, 3, 4, 5};
  notch.boundaryCurve = {1, 1, 1, 1, 1, 1};
  notch.curveStart = {0, 6};
  roundTrip(notch, "notch");

  // The three-element airfoil, triangulated and refined, written as the CLI writes it.
  const PointInput input = readPointFile(test::sourcePath("examples/case3.input"));
  std::vector<std::vector<Point2>> polygons;
  std::vector<bool> ccw;
  for (const CurveSummary& c : validateCurves(input)) {
    polygons.push_back(c.points);
    ccw.push_back(c.counterClockwise);
  }
  Domain d = triangulateDomain(polygons, ccw, {}, {});
  RefinementOptions r;
  r.maxCells = 3000;
  refineDomain(d, r);
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : d.curves) curves.push_back(c.vertices);
  const Grid refined = gridFromDomain(d.mesh, curves);
  roundTrip(refined, "case3");

  // A domain rebuilt from its grid refines further like any other.
  Domain again = domainFromGrid(refined);
  r.maxCells = 6000;
  refineDomain(again, r);
  std::string why;
  EXPECT_TRUE(again.mesh.isValid(&why)) << why;
  EXPECT_GT(again.mesh.cellCount(), refined.cellCount);
}

TEST(DomainFromGrid, AGridThatIsNoTriangulationIsAGeometryError) {
  Grid g = gridFromMesh(triangulatePointCloud(test::uniformPoints(50, 43), {}).mesh);
  // Move an interior vertex far outside: its cells fold over the boundary.
  g.points.back() = {10.0, 10.0};
  EXPECT_THROW(domainFromGrid(g), GeometryError);
}

}  // namespace
}  // namespace harley
