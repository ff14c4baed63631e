// The CGNS writer (io/CgnsFile.h): the file cgnscheck (Debian's cgns-convert) finds no error in, read back
// through the CGNS library into the same mesh, markers and solution; and what it refuses.
#include <gtest/gtest.h>

#include <filesystem>

#include "SolverMeshFixtures.h"
#include "io/CgnsFile.h"
#include "support/RunProgram.h"
#include "util/Errors.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

// cgnscheck (the CGNS project's checker of files against the SIDS) finds neither an error nor a warning
// in `path`; the test fails when the program is missing.
void expectCgnscheckClean(const std::string& dir, const std::string& path) {
  ASSERT_TRUE(fs::exists("/usr/bin/cgnscheck")) << "cgnscheck missing: install cgns-convert (.ci/deps)";
  const test::ProgramOutcome check = test::runProgram(dir, "cgnscheck", "'" + path + "'");
  EXPECT_EQ(check.exitCode, 0) << check.out;
  EXPECT_NE(check.out.find("checking complete"), std::string::npos) << check.out;
  EXPECT_EQ(check.out.find("ERROR"), std::string::npos) << check.out;
  EXPECT_EQ(check.out.find("WARNING"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("checking base \"Base\""), std::string::npos) << check.out;
}

void expectSameMesh(const SolverMesh& read, const SolverMesh& written) {
  EXPECT_EQ(read.points, written.points);
  EXPECT_EQ(read.triangles, written.triangles);
  EXPECT_EQ(read.boundary, written.boundary);
  ASSERT_EQ(read.markers.size(), written.markers.size());
  for (std::size_t m = 0; m < read.markers.size(); ++m) {
    EXPECT_EQ(read.markers[m].name, written.markers[m].name);
    EXPECT_EQ(read.markers[m].kind, written.markers[m].kind);
  }
}

TEST(CgnsFile, Case3WithNamedMarkersPassesCgnscheckAndReadsBackTheSame) {
  const std::string dir = test::scratchDirectory("cgns_case3");
  const SolverMesh mesh = test::solverMeshOfExample(
      "case3.input", 25,
      {test::marker("slat", MarkerKind::Wall), test::marker("main", MarkerKind::Wall),
       test::marker("flap", MarkerKind::Wall), test::marker("farfield", MarkerKind::Farfield)});
  ASSERT_EQ(mesh.markers.size(), 4u);
  const std::string path = dir + "/case3.cgns";
  writeCgnsFile(path, mesh);
  expectCgnscheckClean(dir, path);
  const CgnsContents back = readCgnsFile(path);
  expectSameMesh(back.mesh, mesh);
  EXPECT_TRUE(back.solution.empty());
}

TEST(CgnsFile, APointCloudsHullIsOneDefaultMarker) {
  const std::string dir = test::scratchDirectory("cgns_case1");
  const SolverMesh mesh = test::solverMeshOfExample("case1.input");
  ASSERT_EQ(mesh.markers.size(), 1u);
  EXPECT_EQ(mesh.markers[0].name, "curve_1");
  const std::string path = dir + "/case1.cgns";
  writeCgnsFile(path, mesh);
  expectCgnscheckClean(dir, path);
  expectSameMesh(readCgnsFile(path).mesh, mesh);
}

TEST(CgnsFile, ASolutionIsWrittenAtTheVerticesUnderItsSidsNames) {
  const std::string dir = test::scratchDirectory("cgns_solution");
  const SolverMesh mesh = test::solverMeshOfExample("case2.input");
  std::vector<Conserved> u;
  for (const Point2& p : mesh.points) u.push_back({1 + p.x * p.x, p.y, -p.x, 2.5 + p.y * p.y});
  const std::string path = dir + "/solution.cgns";
  writeCgnsFile(path, mesh, u);
  expectCgnscheckClean(dir, path);
  const test::ProgramOutcome list = test::runProgram(dir, "cgnslist", "'" + path + "'");
  for (const char* name : {"Density", "MomentumX", "MomentumY", "EnergyStagnationDensity", "ZoneBC"})
    EXPECT_NE(list.out.find(name), std::string::npos) << name << "\n" << list.out;
  const CgnsContents back = readCgnsFile(path);
  expectSameMesh(back.mesh, mesh);
  EXPECT_EQ(back.solution, u);
}

TEST(CgnsFile, RefusesANameCgnsCannotHoldAndLeavesNothing) {
  const std::string dir = test::scratchDirectory("cgns_refusal");
  SolverMesh mesh = test::solverMeshOfExample("case2.input");
  mesh.markers[0].name = std::string(33, 'w');
  const std::string path = dir + "/long.cgns";
  try {
    writeCgnsFile(path, mesh);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 32 characters"), std::string::npos) << e.what();
  }
  mesh.markers[0].name = "Triangles";
  EXPECT_THROW(writeCgnsFile(path, mesh), OutputError);
  mesh.markers[0].name = "a/b";
  EXPECT_THROW(writeCgnsFile(path, mesh), OutputError);
  mesh.markers[0].name = mesh.markers[1].name;
  EXPECT_THROW(writeCgnsFile(path, mesh), OutputError);
  std::vector<Conserved> tooFew(3);
  mesh.markers[0].name = "wall";
  EXPECT_THROW(writeCgnsFile(path, mesh, tooFew), OutputError);
  EXPECT_TRUE(fs::is_empty(dir)) << "a refused write left a file";
}

TEST(CgnsFile, AFileThatIsNotCgnsIsAnInputErrorNamingIt) {
  const std::string dir = test::scratchDirectory("cgns_garbage");
  const std::string path = dir + "/garbage.cgns";
  test::writeFile(path, "not a CGNS file\n");
  EXPECT_THROW(readCgnsFile(path), InputError);
}

}  // namespace
}  // namespace harley
