// The mesh-format registry (core/pipeline/MeshFormats.h) that `harley -o` and the studio's exports choose
// from: a format by its extension whatever the case, the HARLEY grid for any other name, a later format
// taking an extension over, and the grid format writing exactly what writeGridFile writes.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/GridFile.h"
#include "mesh/GridConversion.h"
#include "pipeline/MeshFormats.h"
#include "support/TestData.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"

namespace harley {
namespace {

// A stand-in format that records where it was asked to write.
class RecordingFormat : public pipeline::MeshFormat {
 public:
  explicit RecordingFormat(std::string extension) : extension_(std::move(extension)) {}
  std::string name() const override { return "recording " + extension_; }
  std::vector<std::string> extensions() const override { return {extension_}; }
  bool opensAsDocument() const override { return false; }
  bool needsGrid() const override { return false; }
  void write(const std::string& path, const pipeline::MeshOutput&) const override { written = path; }
  mutable std::string written;

 private:
  std::string extension_;
};

TEST(MeshFormats, TheExtensionChoosesAndAnyOtherNameIsAHarleyGrid) {
  pipeline::MeshFormatRegistry formats = pipeline::coreMeshFormats();
  const pipeline::MeshFormat* grid = formats.byExtension("case.grid");
  ASSERT_NE(grid, nullptr);
  EXPECT_TRUE(grid->opensAsDocument());
  EXPECT_TRUE(grid->needsGrid());
  EXPECT_EQ(formats.byExtension("CASE.GRID"), grid);
  EXPECT_EQ(formats.byExtension("case.dat"), grid);
  EXPECT_EQ(formats.byExtension("case.vtu"), nullptr);
  EXPECT_EQ(formats.byExtension(".grid"), nullptr);  // a bare extension names no file
  // The manual's -o takes any name: channel.grid.2 is a grid.
  EXPECT_EQ(&formats.forPath("channel.grid.2"), grid);
  EXPECT_EQ(&formats.forPath("out"), grid);

  auto vtu = std::make_shared<RecordingFormat>(".vtu");
  formats.add(vtu);
  EXPECT_EQ(formats.byExtension("x.VTU"), vtu.get());
  EXPECT_EQ(formats.withExtension(".vtu"), vtu.get());
  EXPECT_EQ(formats.withExtension("vtu"), nullptr);
  // A later format takes an extension over; the fallback stays.
  auto other = std::make_shared<RecordingFormat>(".grid");
  formats.add(other);
  EXPECT_EQ(formats.byExtension("x.grid"), other.get());
  EXPECT_EQ(&formats.forPath("x.grid.2"), grid);
  EXPECT_EQ(formats.formats().size(), pipeline::coreMeshFormats().formats().size() + 2);
  formats.forPath("y.vtu").write("y.vtu", {});
  EXPECT_EQ(vtu->written, "y.vtu");
}

TEST(MeshFormats, ARegistryWithoutAFallbackRefusesAnUnknownName) {
  pipeline::MeshFormatRegistry formats;
  formats.add(std::make_shared<RecordingFormat>(".vtu"));
  EXPECT_THROW((void)formats.forPath("x.grid"), OutputError);
}

TEST(MeshFormats, TheGridFormatWritesTheGridFilesBytes) {
  const std::string dir = test::scratchDirectory("MeshFormats.Grid");
  const std::vector<Point2> points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.4, 0.6}};
  const PointCloudTriangulation t = triangulatePointCloud(points, {});
  const Grid grid = gridFromMesh(t.mesh);
  pipeline::MeshOutput output;
  output.mesh = &t.mesh;
  output.grid = &grid;
  pipeline::coreMeshFormats().forPath(dir + "/a.grid").write(dir + "/a.grid", output);
  writeGridFile(dir + "/b.grid", grid);
  EXPECT_EQ(test::readFile(dir + "/a.grid"), test::readFile(dir + "/b.grid"));
  EXPECT_FALSE(test::readFile(dir + "/a.grid").empty());
  pipeline::MeshOutput noGrid;
  EXPECT_THROW(pipeline::coreMeshFormats().forPath("c.grid").write(dir + "/c.grid", noGrid), OutputError);
}

TEST(MeshFormats, TheSolverFormatsAreChosenByExtension) {
  const pipeline::MeshFormatRegistry formats = pipeline::coreMeshFormats();
  EXPECT_EQ(formats.forPath("a.su2").name(), "SU2 mesh");
  EXPECT_EQ(formats.forPath("a.MSH").name(), "Gmsh mesh");
  EXPECT_EQ(formats.forPath("a.mesh").name(), "Medit mesh");
  EXPECT_EQ(formats.forPath("a.node").name(), "Triangle files");
  EXPECT_EQ(formats.forPath("a.grid").name(), "HARLEY grid");
  for (const char* ext : {".su2", ".msh", ".mesh", ".node"}) {
    EXPECT_TRUE(formats.forPath(std::string("a") + ext).needsGrid()) << ext;
    EXPECT_FALSE(formats.forPath(std::string("a") + ext).opensAsDocument()) << ext;
  }
}

TEST(MeshFormats, AGridWithNamedCurvesIsWrittenWithItsSidecar) {
  const std::string dir = test::scratchDirectory("MeshFormats.Sidecar");
  const PointCloudTriangulation t = triangulatePointCloud(std::vector<Point2>{{0, 0}, {1, 0}, {0, 1}}, {});
  const Grid grid = gridFromMesh(t.mesh);
  pipeline::MeshOutput output;
  output.mesh = &t.mesh;
  output.grid = &grid;
  const pipeline::MeshFormatRegistry formats = pipeline::coreMeshFormats();
  formats.forPath(dir + "/plain.grid").write(dir + "/plain.grid", output);
  EXPECT_FALSE(std::filesystem::exists(dir + "/plain.grid.markers"));  // default names: no sidecar
  const std::vector<Marker> markers = {{"hull", MarkerKind::Farfield, ""}};
  output.markers = markers;
  formats.forPath(dir + "/named.grid").write(dir + "/named.grid", output);
  EXPECT_EQ(test::readFile(dir + "/named.grid.markers"),
            "# HARLEY boundary markers: curve name [kind]\n1 hull farfield\n");
  formats.forPath(dir + "/named.node").write(dir + "/named.node", output);
  for (const char* f : {"/named.node", "/named.ele", "/named.poly", "/named.poly.markers"})
    EXPECT_TRUE(std::filesystem::exists(dir + f)) << f;
}

}  // namespace
}  // namespace harley
