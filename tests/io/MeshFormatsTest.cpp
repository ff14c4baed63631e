// The mesh-format registry (core/pipeline/MeshFormats.h) that `harley -o` and the studio's exports choose
// from: a format by its extension whatever the case, the HARLEY grid for any other name, a later format
// taking an extension over, and the grid format writing exactly what writeGridFile writes.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace harley
