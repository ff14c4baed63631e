// The CGNS and OpenFOAM formats in the registry (pipeline/CgnsFormat.h, pipeline/FoamFormat.h): chosen by
// `.cgns` and by a path ending in constant/polyMesh (alone too, or with a slash), writing the grid's mesh
// with the output's markers and its solution at the grid's points, and refusing a solution without the grid's
// numbering.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/CgnsFile.h"
#include "pipeline/CgnsFormat.h"
#include "pipeline/GridOutput.h"
#include "pipeline/MeshFormats.h"
#include "pipeline/Triangulate.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

TEST(CgnsFoamFormats, TheNamesChooseThem) {
  const pipeline::MeshFormatRegistry formats = pipeline::coreMeshFormatsWithCgns();
  const pipeline::MeshFormat* cgns = formats.byExtension("a.cgns");
  ASSERT_NE(cgns, nullptr);
  EXPECT_EQ(cgns->name(), "CGNS");
  EXPECT_EQ(formats.byExtension("A.CGNS"), cgns);
  EXPECT_EQ(formats.byExtension(".cgns"), nullptr);
  const pipeline::MeshFormat* foam = formats.byExtension("case/constant/polyMesh");
  ASSERT_NE(foam, nullptr);
  EXPECT_EQ(foam->name(), "OpenFOAM polyMesh");
  EXPECT_EQ(formats.byExtension("constant/polyMesh"), foam);
  EXPECT_EQ(formats.withExtension("constant/polyMesh"), foam);
  EXPECT_EQ(foam->extensions().front(), "constant/polyMesh");  // as a dialog or the help shows it
  EXPECT_EQ(formats.byExtension("runs/case/constant/polyMesh/"), foam);
  EXPECT_EQ(&formats.forPath("polyMesh"), formats.byExtension("x.grid"));  // a HARLEY grid named polyMesh
  EXPECT_FALSE(cgns->opensAsDocument());
  EXPECT_FALSE(foam->opensAsDocument());
}

struct Case2 {
  pipeline::TriangulateOutcome t;
  pipeline::GridOutcome grid;
  std::vector<Conserved> perVertex;
};

Case2 case2() {
  Case2 c;
  c.t = pipeline::triangulateInput(readPointFile(test::sourcePath("examples/case2.input")), {});
  c.grid = pipeline::gridOf(c.t.domain);
  for (VertexId v = 0; v < c.t.domain.mesh.vertexCount(); ++v) {
    const Point2 p = c.t.domain.mesh.point(v);
    c.perVertex.push_back({1 + p.x, p.y, 0.5, 3 + p.x * p.y});
  }
  return c;
}

TEST(CgnsFoamFormats, TheCgnsFormatWritesTheMarkersAndTheSolutionAtTheGridsPoints) {
  const std::string dir = test::scratchDirectory("cgnsfoam_cgns");
  const Case2 c = case2();
  std::vector<Marker> markers(1);
  markers[0].name = "wing";
  markers[0].kind = MarkerKind::Wall;
  pipeline::SolutionData solution;
  solution.values = c.perVertex;
  pipeline::MeshOutput output;
  output.mesh = &c.t.domain.mesh;
  output.grid = &c.grid.grid;
  output.markers = markers;
  output.solution = &solution;
  output.meshVertexOfGridPoint = c.grid.meshVertexOfGridPoint;
  pipeline::coreMeshFormatsWithCgns().forPath(dir + "/a.cgns").write(dir + "/a.cgns", output);
  const CgnsContents back = readCgnsFile(dir + "/a.cgns");
  ASSERT_EQ(back.mesh.markers.size(), c.grid.grid.curveCount());
  EXPECT_EQ(back.mesh.markers[0].name, "wing");
  EXPECT_EQ(back.mesh.markers[0].kind, MarkerKind::Wall);
  EXPECT_EQ(back.mesh.markers.back().name, "curve_" + std::to_string(c.grid.grid.curveCount()));
  EXPECT_EQ(back.mesh.points, c.grid.grid.points);
  ASSERT_EQ(back.solution.size(), c.grid.grid.points.size());
  for (std::size_t i = 0; i < back.solution.size(); ++i) {  // U at the grid point's own place
    const Point2 p = c.grid.grid.points[i];
    EXPECT_EQ(back.solution[i], (Conserved{1 + p.x, p.y, 0.5, 3 + p.x * p.y})) << i;
  }
  output.meshVertexOfGridPoint = {};
  EXPECT_THROW(pipeline::coreMeshFormatsWithCgns().forPath(dir + "/b.cgns").write(dir + "/b.cgns", output),
               OutputError);
  EXPECT_FALSE(fs::exists(dir + "/b.cgns"));
}

TEST(CgnsFoamFormats, ThePolyMeshFormatMakesTheFoldersAndNamesThePatches) {
  const std::string dir = test::scratchDirectory("cgnsfoam_foam");
  const Case2 c = case2();
  std::vector<Marker> markers(1);
  markers[0].name = "body";
  markers[0].kind = MarkerKind::Wall;
  pipeline::MeshOutput output;
  output.mesh = &c.t.domain.mesh;
  output.grid = &c.grid.grid;
  output.markers = markers;
  const std::string path = dir + "/case/constant/polyMesh";
  pipeline::coreMeshFormatsWithCgns().forPath(path).write(path, output);
  for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"})
    EXPECT_TRUE(fs::is_regular_file(path + "/" + f)) << f;
  const std::string boundary = test::readFile(path + "/boundary");
  EXPECT_NE(boundary.find("    body\n    {\n        type            wall;"), std::string::npos) << boundary;
  EXPECT_NE(boundary.find("    curve_2\n    {\n        type            patch;"), std::string::npos)
      << boundary;
}

}  // namespace
}  // namespace harley
