// examples/shock-reflection/run.sh --coarse end to end: harley meshes the channel, rhoCentralFoam solves
// it, harley -a adapts to foamToVTK's solution twice, and every solve is measured against the exact
// solution beside a uniform mesh of as many cells. Checks the printed lines (their format, one per solve),
// that the adapted mesh is better at equal cells, and the files the loop made.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

struct CycleLine {
  int cycle = -1;
  long cells = 0, uniformCells = 0;
  double error = 0, uniformError = 0;
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The first line of a HARLEY grid: n_cells n_edges n_b_edges n_points.
long gridCells(const std::string& path) {
  std::istringstream in(test::readFile(path));
  long cells = -1;
  in >> cells;
  return cells;
}

TEST(ShockReflectionLoop, CoarseLoopAdaptsBetterThanUniformAtEqualCells) {
  const std::string work = test::scratchDirectory("ShockReflectionLoop.Coarse");
  const std::string script = test::sourcePath("examples/shock-reflection/run.sh");
  // Standard output alone (the cycle lines); the script's messages on standard error go to a file.
  const test::ProgramOutcome run =
      test::runProgram(work, "env",
                       std::string("HARLEY='") + HARLEY_EXE + "' HARLEY_FIELD='" + HARLEY_FIELD_EXE +
                           "' bash -c \"'" + script + "' --coarse --work loop 2>stderr.txt\"");
  ASSERT_EQ(run.exitCode, 0) << run.out << test::readFile(work + "/stderr.txt");

  const std::regex format(
      "cycle ([0-9]+): cells ([0-9]+), L1 density error ([0-9.eE+-]+), uniform mesh of ([0-9]+) cells: "
      "([0-9.eE+-]+)");
  std::vector<CycleLine> cycles;
  for (const std::string& line : lines(run.out)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, format)) << "not a cycle line: \"" << line << "\"";
    cycles.push_back({std::stoi(m[1]), std::stol(m[2]), std::stol(m[4]), std::stod(m[3]), std::stod(m[5])});
  }
  ASSERT_EQ(cycles.size(), 3u) << run.out;  // the starting mesh and two adaptation cycles

  for (std::size_t k = 0; k < cycles.size(); ++k) {
    const CycleLine& c = cycles[k];
    EXPECT_EQ(c.cycle, int(k)) << run.out;
    EXPECT_GT(c.error, 0) << run.out;
    // The grid each line names has the cells it says (the adapted grids are adaptK.grid).
    EXPECT_EQ(gridCells(work + "/loop/" + (k == 0 ? "mesh0" : "adapt" + std::to_string(k)) + ".grid"),
              c.cells);
    if (k == 0) {  // the starting mesh is the uniform one
      EXPECT_EQ(c.uniformCells, c.cells);
      EXPECT_EQ(c.uniformError, c.error);
      continue;
    }
    EXPECT_GT(c.cells, cycles[k - 1].cells) << run.out;
    EXPECT_EQ(gridCells(work + "/loop/uniform" + std::to_string(k) + ".grid"), c.uniformCells);
    EXPECT_LE(std::abs(c.uniformCells - c.cells), 1) << run.out;  // equal cells, to one
    EXPECT_LT(c.error, c.uniformError) << "cycle " << k << ": the adapted mesh is no better\n" << run.out;
    EXPECT_LT(c.error, cycles[k - 1].error) << run.out;
  }

  // The last solve ran on harley's polyMesh with the four sides as the patches 0/ sets.
  const std::string boundary = test::readFile(work + "/loop/adapt2/constant/polyMesh/boundary");
  for (const char* patch : {"inlet", "outlet", "top", "bottom", "frontAndBack"})
    EXPECT_TRUE(std::regex_search(boundary, std::regex(std::string("\\n\\s*") + patch + "\\s*\\n\\s*\\{")))
        << patch << " missing:\n"
        << boundary;
  EXPECT_EQ(boundary.find("channel"), std::string::npos) << boundary;
}

TEST(ShockReflectionLoop, SaysWhatIsMissing) {
  const std::string work = test::scratchDirectory("ShockReflectionLoop.Missing");
  const std::string script = test::sourcePath("examples/shock-reflection/run.sh");
  const test::ProgramOutcome run =
      test::runProgram(work, "env",
                       "HARLEY=/nonexistent/harley HARLEY_FIELD='" + std::string(HARLEY_FIELD_EXE) +
                           "' FOAM_BASHRC=/nonexistent/bashrc bash '" + script + "' --coarse --work loop");
  EXPECT_EQ(run.exitCode, 1) << run.out;
  EXPECT_NE(run.out.find("run.sh: cannot run the loop; missing:"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("harley (/nonexistent/harley;"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("OpenFOAM's environment (/nonexistent/bashrc;"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(work + "/loop")) << "nothing is made before the check";
}

}  // namespace
}  // namespace harley
