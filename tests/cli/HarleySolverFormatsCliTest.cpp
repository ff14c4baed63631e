// `harley` and the boundary markers and solver formats (issue 18): --marker, the sidecar beside the input
// or the grid, several -o of the same mesh, --msh-version, -i of an .su2, .msh or .poly file, and the exit
// codes and messages of what it refuses (1 bad input or impossible request, 2 a malformed command line),
// with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "io/GmshFile.h"
#include "io/GridFile.h"
#include "io/MarkerFile.h"
#include "io/SolutionFile.h"
#include "io/Su2File.h"
#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

// Examples/case2.input (an airfoil, curve 1, in a circle, curve 2) meshed without questions.
const std::string kCase2 =
    "-i '" + test::sourcePath("examples/case2.input") + "' --max-ar 0 --smooth-iters 0";

std::vector<std::string> markerNames(const std::string& su2) {
  std::vector<std::string> names;
  for (const Marker& m : readSu2File(su2).mesh.markers) names.push_back(m.name);
  return names;
}

TEST(HarleySolverFormats, MarkerFlagsNameTheCurvesInEveryFormatAndTheGridsSidecar) {
  const std::string dir = test::scratchDirectory("cli_markers");
  const auto r = test::runHarley(
      dir, kCase2 + " --marker 1:wing:wall --marker 2:far:farfield -o a.grid -o a.su2 -o a.msh");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(markerNames(dir + "/a.su2"), (std::vector<std::string>{"wing", "far"}));
  const SolverMeshRead msh = readMshFile(dir + "/a.msh");
  ASSERT_EQ(msh.mesh.markers.size(), 2u);
  EXPECT_EQ(msh.mesh.markers[1].name, "far");
  EXPECT_EQ(test::readFile(dir + "/a.grid.markers"),
            "# HARLEY boundary markers: curve name [kind]\n1 wing wall\n2 far farfield\n");
  // Without names, no sidecar and the default names.
  ASSERT_EQ(test::runHarley(dir, kCase2 + " -o b.grid -o b.su2").exitCode, 0);
  EXPECT_FALSE(fs::exists(dir + "/b.grid.markers"));
  EXPECT_EQ(markerNames(dir + "/b.su2"), (std::vector<std::string>{"curve_1", "curve_2"}));
}

TEST(HarleySolverFormats, SeveralOutputsAreTheSameMeshAsSeparateRuns) {
  const std::string dir = test::scratchDirectory("cli_outputs");
  ASSERT_EQ(
      test::runHarley(dir, kCase2 + " -o all.grid -o all.su2 -o all.msh -o all.mesh -o all.node").exitCode,
      0);
  ASSERT_EQ(test::runHarley(dir, kCase2 + " -o one.su2").exitCode, 0);
  ASSERT_EQ(test::runHarley(dir, kCase2 + " -o one.grid").exitCode, 0);
  EXPECT_EQ(test::readFile(dir + "/all.su2"), test::readFile(dir + "/one.su2"));
  EXPECT_EQ(test::readFile(dir + "/all.grid"), test::readFile(dir + "/one.grid"));
  for (const char* f : {"/all.msh", "/all.mesh", "/all.node", "/all.ele", "/all.poly"})
    EXPECT_TRUE(fs::exists(dir + f)) << f;
  const Grid grid = readGridFile(dir + "/all.grid");
  const SolverMesh su2 = readSu2File(dir + "/all.su2").mesh;
  EXPECT_EQ(su2.points, grid.points);  // the grid's numbering, exactly
  EXPECT_EQ(su2.triangles.size(), grid.cellCount);
  EXPECT_EQ(su2.boundary.size(), grid.boundaryEdges.size());
}

TEST(HarleySolverFormats, TheMshVersionFlagChoosesTheLegacyFormat) {
  const std::string dir = test::scratchDirectory("cli_msh_version");
  ASSERT_EQ(test::runHarley(dir, kCase2 + " --msh-version 2.2 -o old.msh -o new.su2").exitCode, 0);
  EXPECT_EQ(test::readFile(dir + "/old.msh").rfind("$MeshFormat\n2.2 0 8\n", 0), 0u);
  ASSERT_EQ(test::runHarley(dir, kCase2 + " -o new.msh").exitCode, 0);
  EXPECT_EQ(test::readFile(dir + "/new.msh").rfind("$MeshFormat\n4.1 0 8\n", 0), 0u);
  const auto bad = test::runHarley(dir, kCase2 + " --msh-version 3 -o x.msh");
  EXPECT_EQ(bad.exitCode, 2) << bad.out;
  EXPECT_NE(bad.out.find("--msh-version takes 4.1 or 2.2"), std::string::npos) << bad.out;
}

TEST(HarleySolverFormats, TheSidecarBesideTheInputIsReadAndTheFlagsComeAfterIt) {
  const std::string dir = test::scratchDirectory("cli_sidecar");
  fs::copy_file(test::sourcePath("examples/case2.input"), dir + "/in.dat");
  test::writeFile(dir + "/in.dat.markers",
                  "# the airfoil and the far field\n1 airfoil wall\n2 outer farfield\n");
  const std::string in = "-i in.dat --max-ar 0 --smooth-iters 0";
  ASSERT_EQ(test::runHarley(dir, in + " -o s.su2").exitCode, 0);
  EXPECT_EQ(markerNames(dir + "/s.su2"), (std::vector<std::string>{"airfoil", "outer"}));
  ASSERT_EQ(test::runHarley(dir, in + " --marker 2:ff -o t.su2").exitCode, 0);
  EXPECT_EQ(markerNames(dir + "/t.su2"), (std::vector<std::string>{"airfoil", "ff"}));
  // A bad sidecar line: its file and line, exit 1, nothing written.
  test::writeFile(dir + "/in.dat.markers", "1 airfoil\n2 out er far\n");
  const auto r = test::runHarley(dir, in + " -o u.su2");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: in.dat.markers:2: expected K NAME [KIND]"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/u.su2"));
}

TEST(HarleySolverFormats, AMarkerForNoCurveOrWithABadNameIsRefused) {
  const std::string dir = test::scratchDirectory("cli_marker_refusals");
  auto r = test::runHarley(dir, kCase2 + " --marker 3:wall -o x.su2");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: --marker: there is no curve 3 to name wall: the domain has 2 curves"),
            std::string::npos)
      << r.out;
  r = test::runHarley(dir, kCase2 + " --marker '1:a\"b' -o x.su2");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("double quote"), std::string::npos) << r.out;
  r = test::runHarley(dir, kCase2 + " --marker wall -o x.su2");
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("--marker takes K:NAME[:KIND]"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/x.su2"));
}

TEST(HarleySolverFormats, AMeshReadWithDashIConvertsAndKeepsItsMarkers) {
  const std::string dir = test::scratchDirectory("cli_mesh_input");
  ASSERT_EQ(test::runHarley(dir, kCase2 + " --marker 1:wing:wall --marker 2:far -o a.su2 -o a.grid").exitCode,
            0);
  auto r = test::runHarley(dir, "-i a.su2 -o b.msh -o b.grid");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("Number of curves = 2"), std::string::npos) << r.out;
  EXPECT_EQ(test::readFile(dir + "/b.grid"), test::readFile(dir + "/a.grid"));
  // SU2 holds the names, not the kinds (a sidecar a.su2.markers would give them).
  EXPECT_EQ(test::readFile(dir + "/b.grid.markers"),
            "# HARLEY boundary markers: curve name [kind]\n1 wing\n2 far\n");
  r = test::runHarley(dir, "-i b.msh -o c.su2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(test::readFile(dir + "/c.su2"), test::readFile(dir + "/a.su2"));
  // The grid's sidecar is read with -ig: a partition of it writes the names again.
  r = test::runHarley(dir, "-ig a.grid -p --partition-dim 1 --partition-type 1 -o p.su2");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(markerNames(dir + "/p.su2"), (std::vector<std::string>{"wing", "far"}));
  // So does a partition of a mesh read with -i.
  r = test::runHarley(dir, "-i a.su2 -p --partition-dim 1 --partition-type 1 -o q.grid");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/q.grid.part.2"));
}

TEST(HarleySolverFormats, ABadMeshFileIsRefusedWithItsLineAndNothingIsWritten) {
  const std::string dir = test::scratchDirectory("cli_bad_mesh");
  test::writeFile(dir + "/q.su2", "NDIME= 2\nNELEM= 1\n9 0 1 2 3\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\nNMARK= 0\n");
  auto r = test::runHarley(dir, "-i q.su2 -o out.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: q.su2:3: element 0 has type 9 (a quadrilateral)"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out.grid"));
  test::writeFile(
      dir + "/open.su2",
      "NDIME= 2\nNELEM= 2\n5 0 1 2\n5 0 2 3\nNPOIN= 4\n0 0\n1 0\n1 1\n0 1\nNMARK= 2\nMARKER_TAG= lower\n"
      "MARKER_ELEMS= 1\n3 0 1\nMARKER_TAG= rest\nMARKER_ELEMS= 3\n3 1 2\n3 2 3\n3 3 0\n");
  r = test::runHarley(dir, "-i open.su2 -o out.grid");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_NE(r.out.find("harley: open.su2:11: marker lower: its edges do not close"), std::string::npos)
      << r.out;
  r = test::runHarley(dir, "-i open.su2 -ig other.grid -p");
  EXPECT_EQ(r.exitCode, 2) << r.out;
}

TEST(HarleySolverFormats, APolyFileIsAnInputWithItsHolesAndItsSidecar) {
  const std::string dir = test::scratchDirectory("cli_poly");
  ASSERT_EQ(
      test::runHarley(dir, kCase2 + " --marker 1:wing:wall --marker 2:far -o t.node -o t.grid").exitCode, 0);
  EXPECT_EQ(test::readFile(dir + "/t.poly.markers"), test::readFile(dir + "/t.grid.markers"));
  const auto r = test::runHarley(dir, "-i t.poly --max-ar 0 --smooth-iters 0 -o again.grid");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("Reading curve 2 Number of points 80"), std::string::npos) << r.out;
  const Grid before = readGridFile(dir + "/t.grid"), after = readGridFile(dir + "/again.grid");
  EXPECT_EQ(after.cellCount, before.cellCount);  // the hole's triangles removed again
  EXPECT_EQ(after.curveStart, before.curveStart);
  EXPECT_EQ(test::readFile(dir + "/again.grid.markers"), test::readFile(dir + "/t.grid.markers"));
  test::writeFile(dir + "/bad.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n2 2 3\n0\n");
  const auto bad = test::runHarley(dir, "-i bad.poly --max-ar 0 -o x.grid");
  EXPECT_EQ(bad.exitCode, 1) << bad.out;
  EXPECT_NE(bad.out.find("harley: bad.poly:6: point 1 ends 1 segment"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir + "/x.grid"));
}

TEST(HarleySolverFormats, AnAdaptedMeshInMeditHasItsSolutionBesideItInGridOrder) {
  const std::string dir = test::scratchDirectory("cli_medit_sol");
  const std::string c4 = test::sourcePath("examples/case4");
  // The grid's sidecar names its one curve; the adapted grid is written with it.
  fs::copy_file(c4 + "/channel.grid", dir + "/c.grid");
  test::writeFile(dir + "/c.grid.markers", "1 channel wall\n");
  const auto r =
      test::runHarley(dir, "-ig c.grid -is '" + c4 +
                               "/channel.soln' -a --max-cells 2500 --power 0.5 --smooth-iters 0 -o a.mesh "
                               "-o a.grid -os a.soln --solution-format ascii");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(test::readFile(dir + "/a.grid.markers"),
            "# HARLEY boundary markers: curve name [kind]\n1 channel wall\n");
  const Grid grid = readGridFile(dir + "/a.grid");
  // The .sol's values are the solution file's, point by point (both in the grid's order).
  const std::string sol = test::readFile(dir + "/a.sol");
  ASSERT_EQ(sol.rfind("MeshVersionFormatted 2\n\nDimension 2\n\nSolAtVertices\n" +
                          std::to_string(grid.points.size()) + "\n4 1 1 1 1\n",
                      0),
            0u);
  const Solution solution = readSolutionFile(dir + "/a.soln");
  ASSERT_EQ(solution.values.size(), grid.points.size());
  std::istringstream values(sol.substr(sol.find("4 1 1 1 1\n") + 10));
  for (const Conserved& u : solution.values) {
    Conserved v;
    values >> v.rho >> v.rhoU >> v.rhoV >> v.E;
    ASSERT_EQ(v, u);
  }
  EXPECT_NE(test::readFile(dir + "/a.mesh").find("Triangles\n" + std::to_string(grid.cellCount) + "\n"),
            std::string::npos);
}

}  // namespace
}  // namespace harley
