// The solution-format registry (core/pipeline/SolutionFormats.h) that harley's -is/-os, harley-field and
// the studio's open-solution choose from: a format by its extension whatever the case, the HARLEY solution
// file for any other name, a .vtk read but never written, the VTK files refused with the reason in the
// engine's own registry, a later format taking an extension over; and the files written through it read
// back through it, the CSV's points matched to the grid's in another order.
#include <gtest/gtest.h>

#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "pipeline/SolutionFormats.h"
#include "support/TestData.h"
#include "util/Errors.h"

namespace harley {
namespace {

// A stand-in that takes .vtu and says so.
class NamedFormat : public pipeline::SolutionFormat {
 public:
  std::string name() const override { return "stand-in"; }
  std::vector<std::string> extensions() const override { return {".vtu"}; }
  bool atItsOwnPoints() const override { return false; }
  pipeline::SolutionInput read(const std::string&, const std::vector<Point2>&, double,
                               ProgressObserver*) const override {
    return {};
  }
  void write(const std::string&, const pipeline::SolutionOutput&) const override {}
};

TEST(SolutionFormats, TheExtensionChoosesAndAnyOtherNameIsAHarleyFile) {
  pipeline::SolutionFormatRegistry formats = pipeline::coreSolutionFormats();
  const pipeline::SolutionFormat& harley = formats.forReading("channel.soln");
  EXPECT_EQ(harley.name(), "HARLEY solution");
  EXPECT_FALSE(harley.atItsOwnPoints());
  EXPECT_EQ(&formats.forReading("out"), &harley);
  EXPECT_EQ(&formats.forReading(".csv"), &harley);  // a bare extension names no file
  const pipeline::SolutionFormat& csv = formats.forReading("restart_flow.CSV");
  EXPECT_EQ(csv.name(), "SU2 restart CSV");
  EXPECT_TRUE(csv.atItsOwnPoints());
  EXPECT_EQ(&formats.forWriting("a.csv"), &csv);
  // Without VTK a .vtu or .vtk is named and refused with the reason, not read as a HARLEY file.
  const pipeline::SolutionFormat& vtu = formats.forReading("internal.vtu");
  EXPECT_EQ(&formats.forReading("CASE_T.VTK"), &vtu);
  EXPECT_TRUE(vtu.atItsOwnPoints());
  try {
    (void)vtu.read("internal.vtu", {}, 1.4, nullptr);
    FAIL() << "read a .vtu without VTK";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "internal.vtu: reading a solution from a VTK file needs a build with VTK");
  }
  EXPECT_THROW(formats.forWriting("a.vtu").write("a.vtu", {}), OutputError);
  // A legacy .vtk is read, never written: its name falls back to the HARLEY file, as -os always wrote.
  EXPECT_EQ(&formats.forWriting("a.vtk"), &harley);
  // A later format takes an extension over; the fallback stays.
  auto standIn = std::make_shared<NamedFormat>();
  formats.add(standIn);
  EXPECT_EQ(&formats.forReading("x.vtu"), standIn.get());
  EXPECT_EQ(&formats.forWriting("x.VTU"), standIn.get());
  EXPECT_EQ(&formats.forReading("x.vtk"), &vtu);
  EXPECT_EQ(&formats.forReading("x"), &harley);
  EXPECT_EQ(formats.formats().size(), pipeline::coreSolutionFormats().formats().size() + 1);
}

TEST(SolutionFormats, WhatIsWrittenThroughTheRegistryReadsBack) {
  const Grid grid = readGridFile(test::sourcePath("examples/case4/channel.grid"));
  Solution solution;
  solution.fsmach = 0.5;
  for (std::size_t i = 0; i < grid.points.size(); ++i)
    solution.values.push_back({1.0 + 0.01 * double(i), 0.1 / double(i + 3), -0.2, 2.5 + 1e-9 * double(i)});
  const pipeline::SolutionFormatRegistry formats = pipeline::coreSolutionFormats();
  const std::string dir = test::scratchDirectory("SolutionFormats");
  SolutionEncoding ascii;
  ascii.kind = SolutionEncoding::Kind::Ascii;
  for (const std::string name : {"flow.csv", "flow.soln"}) {
    const std::string path = dir + "/" + name;
    formats.forWriting(path).write(path, {&grid, &solution, ascii, PointForm::Conservative, 1.4});
    // The CSV's reader matches its points to the grid's: given the grid reversed, the values come reversed.
    std::vector<Point2> reversed(grid.points.rbegin(), grid.points.rend());
    const pipeline::SolutionInput read = formats.forReading(path).read(path, reversed, 1.4, nullptr);
    ASSERT_EQ(read.solution.values.size(), solution.values.size()) << name;
    EXPECT_EQ(read.form, PointForm::Conservative);
    const bool matched = formats.forReading(path).atItsOwnPoints();
    for (std::size_t i = 0; i < solution.values.size(); ++i) {
      const std::size_t from = matched ? solution.values.size() - 1 - i : i;
      ASSERT_EQ(read.solution.values[i], solution.values[from]) << name << " point " << i;
    }
  }
  EXPECT_EQ(readSolutionFile(dir + "/flow.soln").fsmach, 0.5);  // the fallback wrote a HARLEY file
}

}  // namespace
}  // namespace harley
