// Meshes made here written in the solver formats and read back as grids (pipeline/SolverMeshOutput.h,
// pipeline/SolverMeshInput.h): the same grid, numbering, curves and markers for SU2, MSH 4.1, MSH 2.2, and
// the same curves and markers for Triangle's .poly; meshes from elsewhere oriented and chained; the
// refusals named by file and line.
#include <gtest/gtest.h>

#include <algorithm>

#include "domain/DomainFromGrid.h"
#include "io/GmshFile.h"
#include "io/GridFile.h"
#include "io/PointFile.h"
#include "io/Su2File.h"
#include "io/TriangleFile.h"
#include "mesh/GridConversion.h"
#include "pipeline/GridOutput.h"
#include "pipeline/SolverMeshInput.h"
#include "pipeline/SolverMeshOutput.h"
#include "pipeline/Triangulate.h"
#include "support/InputErrors.h"
#include "support/TestData.h"

namespace harley {
namespace {

// Examples/case2.input (an airfoil in a circle, interior points) triangulated, with named markers.
pipeline::GridOutcome airfoilGrid() {
  pipeline::TriangulateRequest request;
  request.markers = {{"airfoil", MarkerKind::Wall, ""}, {"far", MarkerKind::Farfield, ""}};
  const pipeline::TriangulateOutcome t =
      pipeline::triangulateInput(readPointFile(test::sourcePath("examples/case2.input")), request);
  return pipeline::gridOf(t.domain);
}

TEST(SolverMeshRoundTrip, Su2AndBothMshVersionsGiveTheSameGridAndMarkersBack) {
  const pipeline::GridOutcome g = airfoilGrid();
  ASSERT_EQ(g.markers.size(), 2u);
  EXPECT_EQ(g.markers[0].name, "airfoil");
  const SolverMesh mesh = pipeline::solverMeshOf(g.grid, g.markers);
  const std::vector<std::pair<std::string, SolverMeshRead>> reads = {
      {"su2", parseSu2Text(formatSu2(mesh), "a.su2")},
      {"msh 4.1", parseMshText(formatMsh(mesh, MshVersion::V41), "a.msh")},
      {"msh 2.2", parseMshText(formatMsh(mesh, MshVersion::V22), "b.msh")}};
  for (const auto& [name, read] : reads) {
    const pipeline::GridRead back = pipeline::gridFromSolverMesh(read);
    EXPECT_TRUE(formatGrid(back.grid) == formatGrid(g.grid)) << name << ": the grid differs";
    ASSERT_EQ(back.markers.size(), 2u) << name;
    EXPECT_EQ(back.markers[0].name, "airfoil") << name;
    EXPECT_EQ(back.markers[1].name, "far") << name;
  }
}

// Each cell as its three corners' coordinates, smallest first; all cells sorted.
std::vector<std::array<std::pair<double, double>, 3>> cellsByCoordinates(const Grid& grid) {
  std::vector<std::array<std::pair<double, double>, 3>> cells;
  for (const auto& c : gridCellCorners(grid)) {
    std::array<std::pair<double, double>, 3> corners;
    for (int i = 0; i < 3; ++i) corners[i] = {grid.points[c[i]].x, grid.points[c[i]].y};
    std::sort(corners.begin(), corners.end());
    cells.push_back(corners);
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

TEST(SolverMeshRoundTrip, ThePolyGivesTheSameCurvesMarkersAndPointsBack) {
  const pipeline::GridOutcome g = airfoilGrid();
  const SolverMesh mesh = pipeline::solverMeshOf(g.grid, g.markers);
  const std::string node = formatTriangleNode(mesh);
  const PolyInput p = parsePolyText(formatTrianglePoly(mesh), "a.poly", &node, "a.node");
  ASSERT_EQ(p.input.curves.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const std::vector<Point2> curve(g.grid.points.begin() + g.grid.curveStart[k],
                                    g.grid.points.begin() + g.grid.curveStart[k + 1]);
    EXPECT_TRUE(p.input.curves[k].points == curve) << "curve " << k;
    EXPECT_EQ(p.curveMarkers[k], static_cast<long long>(k + 1));
  }
  const std::vector<Point2> interior(g.grid.points.begin() + g.grid.curveStart.back(), g.grid.points.end());
  EXPECT_TRUE(p.input.interior == interior) << "the interior points differ";
  // Triangulated again (constrained Delaunay, as the grid was), the same cells (the interior points are
  // numbered in the new mesh's order, so the cells are compared by their corners' coordinates).
  pipeline::TriangulateRequest request;
  const pipeline::GridOutcome again = pipeline::gridOf(pipeline::triangulateInput(p.input, request).domain);
  EXPECT_TRUE(cellsByCoordinates(again.grid) == cellsByCoordinates(g.grid)) << "the cells differ";
}

TEST(SolverMeshRoundTrip, AMeshFromElsewhereIsTurnedAndChained) {
  // Clockwise triangles, marker edges against the boundary's direction and out of order, the outer marker
  // first: the grid has them counter-clockwise, chained, the outer curve last.
  SolverMeshRead r;
  r.fileName = "x.su2";
  r.mesh.points = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1, 1}, {1, 2}, {2, 2}, {2, 1}};
  r.mesh.triangles = {{0, 7, 1}, {0, 4, 7}, {1, 6, 2}, {1, 7, 6}, {2, 5, 3}, {2, 6, 5}, {3, 4, 0}, {3, 5, 4}};
  r.mesh.boundary = {{1, 0, 0}, {3, 2, 0}, {2, 1, 0}, {0, 3, 0}, {5, 4, 1}, {6, 5, 1}, {7, 6, 1}, {4, 7, 1}};
  r.mesh.markers = {{"far", MarkerKind::Other, ""}, {"hole", MarkerKind::Other, ""}};
  r.triangleLines = {1, 2, 3, 4, 5, 6, 7, 8};
  r.boundaryLines = {9, 10, 11, 12, 13, 14, 15, 16};
  r.markerLines = {0, 0};
  const pipeline::GridRead g = pipeline::gridFromSolverMesh(r);
  ASSERT_EQ(g.markers.size(), 2u);
  EXPECT_EQ(g.markers[0].name, "hole");
  EXPECT_EQ(g.markers[1].name, "far");
  EXPECT_EQ(g.grid.curveStart, (std::vector<std::uint32_t>{0, 4, 8}));
  const Domain d = domainFromGrid(g.grid);  // a valid triangulation with its curves
  std::string why;
  EXPECT_TRUE(d.mesh.isValid(&why)) << why;
  EXPECT_EQ(d.mesh.cellCount(), 8u);
}

TEST(SolverMeshRoundTrip, AMarkerOfSeveralClosedChainsGivesACurveEach) {
  // Two holes under one marker "wall" (as a multi-element airfoil's SU2 file may have them).
  PointInput in;
  in.fileName = "holes.input";
  in.curves.push_back({{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {1, 2, 3, 4}});
  in.curves.push_back({{{3, 1}, {3, 2}, {4, 2}, {4, 1}}, {5, 6, 7, 8}});
  in.curves.push_back({{{0, 0}, {5, 0}, {5, 3}, {0, 3}}, {9, 10, 11, 12}});
  const pipeline::GridOutcome g = pipeline::gridOf(pipeline::triangulateInput(in, {}).domain);
  SolverMeshRead r;
  r.fileName = "holes.su2";
  r.mesh = pipeline::solverMeshOf(g.grid, {});
  for (BoundaryEdge& e : r.mesh.boundary) e.marker = e.marker == 2 ? 1 : 0;
  r.mesh.markers = {{"wall", MarkerKind::Other, ""}, {"far", MarkerKind::Other, ""}};
  const pipeline::GridRead back = pipeline::gridFromSolverMesh(r);
  ASSERT_EQ(back.markers.size(), 3u);
  EXPECT_EQ(back.markers[0].name, "wall");
  EXPECT_EQ(back.markers[1].name, "wall_2");
  EXPECT_EQ(back.markers[2].name, "far");
  EXPECT_TRUE(formatGrid(back.grid) == formatGrid(g.grid));
}

TEST(SolverMeshRoundTrip, MarkersThatDoNotCloseAreRefusedNamingTheMarker) {
  // The SU2 documentation's square: four markers round one boundary, none closed on its own.
  const std::string text =
      "NDIME= 2\nNELEM= 2\n5 0 1 2\n5 0 2 3\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\nNMARK= 2\n"
      "MARKER_TAG= lower\nMARKER_ELEMS= 1\n3 0 1\nMARKER_TAG= rest\nMARKER_ELEMS= 3\n3 1 2\n3 2 3\n3 3 0\n";
  test::expectInputError([&] { (void)pipeline::gridFromSolverMesh(parseSu2Text(text, "sq.su2")); }, "sq.su2",
                         11, {"marker lower", "do not close", "line 13", "runs on into marker rest"});
}

TEST(SolverMeshRoundTrip, BadMeshesAreRefusedWithTheLineAtFault) {
  const std::string head = "NDIME= 2\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\n";
  const auto bad = [&](const std::string& rest, std::size_t line, const std::vector<std::string>& words) {
    test::expectInputError([&] { (void)pipeline::gridFromSolverMesh(parseSu2Text(head + rest, "m.su2")); },
                           "m.su2", line, words);
  };
  const std::string square = "NELEM= 2\n5 0 1 2\n5 0 2 3\n";
  bad(square + "NMARK= 1\nMARKER_TAG= all\nMARKER_ELEMS= 3\n3 0 1\n3 1 2\n3 2 3\n", 9,
      {"boundary edge 3-0", "no marker"});
  bad(square + "NMARK= 1\nMARKER_TAG= all\nMARKER_ELEMS= 5\n3 0 1\n3 1 2\n3 2 3\n3 3 0\n3 0 2\n", 17,
      {"edge 0-2", "not on the mesh's boundary"});
  bad(square + "NMARK= 1\nMARKER_TAG= all\nMARKER_ELEMS= 5\n3 0 1\n3 1 2\n3 2 3\n3 3 0\n3 1 0\n", 17,
      {"edge 0-1", "twice"});
  bad("NELEM= 2\n5 0 1 2\n5 0 1 3\nNMARK= 0\n", 9, {"overlaps triangle 0"});
  bad("NELEM= 1\n5 0 1 1\nNMARK= 0\n", 8, {"no area"});
}

}  // namespace
}  // namespace harley
