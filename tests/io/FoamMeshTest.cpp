// The OpenFOAM polyMesh writer (io/FoamMesh.h): OpenFOAM's own checkMesh passes the meshes of Case 1 and
// Case 3 ("Mesh OK.", no failed check); the files read apart here obey the rules checkMesh takes for
// granted (upper-triangular order, owner below neighbour, normals out of the owner, patches by marker).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "SolverMeshFixtures.h"
#include "io/FoamMesh.h"
#include "support/RunProgram.h"
#include "util/Errors.h"

namespace harley {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFoamBashrc = "/usr/share/openfoam/etc/bashrc";

const char* kControlDict =
    "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object controlDict;\n}\n"
    "application checkMesh;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 0;\n"
    "deltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n";

// checkMesh reads the case's schemes and solution controls too; these are the least it accepts.
const char* kFvSchemes =
    "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object fvSchemes;\n}\n"
    "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\ndivSchemes { default none; }\n"
    "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
    "snGradSchemes { default corrected; }\n";
const char* kFvSolution =
    "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object fvSolution;\n}\n"
    "solvers {}\n";

// checkMesh on the case `caseDir` (its constant/polyMesh), with OpenFOAM's environment; fails the test
// when OpenFOAM is missing.
test::ProgramOutcome checkMesh(const std::string& caseDir) {
  EXPECT_TRUE(fs::exists(kFoamBashrc)) << "OpenFOAM missing: install openfoam (.ci/deps)";
  fs::create_directories(caseDir + "/system");
  test::writeFile(caseDir + "/system/controlDict", kControlDict);
  test::writeFile(caseDir + "/system/fvSchemes", kFvSchemes);
  test::writeFile(caseDir + "/system/fvSolution", kFvSolution);
  return test::runProgram(
      caseDir, "bash",
      std::string("-c '. ") + kFoamBashrc + " 2>/dev/null && checkMesh -case \"" + caseDir + "\"'");
}

void expectMeshOk(const std::string& caseDir) {
  const test::ProgramOutcome r = checkMesh(caseDir);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("Mesh OK."), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("prisms:"), std::string::npos) << r.out;
}

// One of the polyMesh's lists, read apart from the writer: the entries between the count's "(" and ")".
std::vector<std::string> listEntries(const std::string& file) {
  std::istringstream in(test::readFile(file));
  std::string line;
  std::vector<std::string> entries;
  bool inList = false;
  std::size_t count = 0;
  while (std::getline(in, line)) {
    if (!inList) {
      if (line == "(")
        inList = true;
      else if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0])))
        count = std::stoul(line);
      continue;
    }
    if (line == ")") break;
    entries.push_back(line);
  }
  EXPECT_EQ(entries.size(), count) << file;
  return entries;
}

struct Vec3 {
  double x, y, z;
};

struct ReadMesh {
  std::vector<Vec3> points;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<std::size_t> owner, neighbour;
};

ReadMesh readPolyMesh(const std::string& dir) {
  ReadMesh m;
  for (const std::string& e : listEntries(dir + "/points")) {
    Vec3 p{};
    std::sscanf(e.c_str(), "(%lf %lf %lf)", &p.x, &p.y, &p.z);
    m.points.push_back(p);
  }
  for (std::string e : listEntries(dir + "/faces")) {
    for (char& c : e)
      if (c == '(' || c == ')') c = ' ';
    std::istringstream s(e);
    std::size_t n = 0;
    s >> n;
    std::vector<std::size_t> f(n);
    for (std::size_t& v : f) s >> v;
    m.faces.push_back(f);
  }
  for (const std::string& e : listEntries(dir + "/owner")) m.owner.push_back(std::stoul(e));
  for (const std::string& e : listEntries(dir + "/neighbour")) m.neighbour.push_back(std::stoul(e));
  return m;
}

// What checkMesh relies on, checked here on the files: internal faces sorted by owner then neighbour, the
// owner the lower cell, every face's normal (Newell's, from its corners in order) pointing away from its
// owner's centre, every prism closed by its five faces.
void expectFoamOrdering(const std::string& dir, std::size_t cells) {
  const ReadMesh m = readPolyMesh(dir);
  ASSERT_EQ(m.owner.size(), m.faces.size());
  for (std::size_t f = 0; f < m.neighbour.size(); ++f) {
    EXPECT_LT(m.owner[f], m.neighbour[f]) << "face " << f;
    if (f > 0) {
      EXPECT_TRUE(std::pair(m.owner[f - 1], m.neighbour[f - 1]) < std::pair(m.owner[f], m.neighbour[f]))
          << "face " << f << " out of upper-triangular order";
    }
  }
  std::vector<Vec3> centre(cells, {0, 0, 0});
  std::vector<int> corners(cells, 0), faceCount(cells, 0);
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    ++faceCount[m.owner[f]];
    if (f < m.neighbour.size()) ++faceCount[m.neighbour[f]];
  }
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    if (m.faces[f].size() != 3) continue;  // the two triangles of a prism hold its six corners
    for (std::size_t v : m.faces[f]) {
      centre[m.owner[f]].x += m.points[v].x;
      centre[m.owner[f]].y += m.points[v].y;
      centre[m.owner[f]].z += m.points[v].z;
      ++corners[m.owner[f]];
    }
  }
  for (std::size_t c = 0; c < cells; ++c) {
    ASSERT_EQ(corners[c], 6) << "cell " << c;
    EXPECT_EQ(faceCount[c], 5) << "cell " << c;
    centre[c] = {centre[c].x / 6, centre[c].y / 6, centre[c].z / 6};
  }
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    Vec3 n{0, 0, 0}, mid{0, 0, 0};
    const auto& face = m.faces[f];
    for (std::size_t i = 0; i < face.size(); ++i) {
      const Vec3 a = m.points[face[i]], b = m.points[face[(i + 1) % face.size()]];
      n.x += (a.y - b.y) * (a.z + b.z);
      n.y += (a.z - b.z) * (a.x + b.x);
      n.z += (a.x - b.x) * (a.y + b.y);
      mid = {mid.x + a.x / face.size(), mid.y + a.y / face.size(), mid.z + a.z / face.size()};
    }
    const Vec3 c = centre[m.owner[f]];
    EXPECT_GT(n.x * (mid.x - c.x) + n.y * (mid.y - c.y) + n.z * (mid.z - c.z), 0) << "face " << f;
  }
}

TEST(FoamMesh, Case1PassesCheckMesh) {
  const std::string dir = test::scratchDirectory("foam_case1");
  const SolverMesh mesh = test::solverMeshOfExample("case1.input");
  writeFoamPolyMesh(dir + "/case/constant/polyMesh", mesh);
  expectFoamOrdering(dir + "/case/constant/polyMesh", mesh.triangles.size());
  expectMeshOk(dir + "/case");
}

TEST(FoamMesh, Case3PassesCheckMeshWithAPatchPerMarkerTypedFromItsKind) {
  const std::string dir = test::scratchDirectory("foam_case3");
  const SolverMesh mesh = test::solverMeshOfExample(
      "case3.input", 25,
      {test::marker("slat", MarkerKind::Wall), test::marker("main", MarkerKind::Wall),
       test::marker("flap", MarkerKind::Symmetry), test::marker("farfield", MarkerKind::Farfield)});
  const std::string polyMesh = dir + "/case/constant/polyMesh";
  writeFoamPolyMesh(polyMesh, mesh);
  expectFoamOrdering(polyMesh, mesh.triangles.size());
  const std::string boundary = test::readFile(polyMesh + "/boundary");
  for (const char* patch :
       {"slat\n    {\n        type            wall;", "farfield\n    {\n        type            patch;",
        "flap\n    {\n        type            symmetry;",
        "frontAndBack\n    {\n        type            empty;"})
    EXPECT_NE(boundary.find(patch), std::string::npos) << patch << "\n" << boundary;
  // The flap is a closed curve, no plane: a symmetry patch (a symmetryPlane is OpenFOAM's fatal error).
  expectMeshOk(dir + "/case");
}

// A rectangle of two rows of triangles, its bottom a symmetry marker on the line y = 0.
SolverMesh strip() {
  SolverMesh m;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 5; ++i) m.points.push_back({0.5 * i, 0.5 * j});
  for (std::uint32_t i = 0; i < 4; ++i) {
    m.triangles.push_back({i, i + 1, i + 6});
    m.triangles.push_back({i, i + 6, i + 5});
  }
  for (std::uint32_t i = 0; i < 4; ++i) m.boundary.push_back({i, i + 1, 0});
  m.boundary.push_back({4, 9, 1});
  for (std::uint32_t i = 9; i > 5; --i) m.boundary.push_back({i, i - 1, 1});
  m.boundary.push_back({5, 0, 1});
  m.markers = {test::marker("bottom", MarkerKind::Symmetry), test::marker("rest", MarkerKind::Wall)};
  return m;
}

TEST(FoamMesh, AStraightSymmetryMarkerIsASymmetryPlaneCheckMeshPasses) {
  const std::string dir = test::scratchDirectory("foam_symmetry_plane");
  const std::string polyMesh = dir + "/case/constant/polyMesh";
  const SolverMesh mesh = strip();
  writeFoamPolyMesh(polyMesh, mesh);
  const std::string boundary = test::readFile(polyMesh + "/boundary");
  EXPECT_NE(boundary.find("bottom\n    {\n        type            symmetryPlane;"), std::string::npos)
      << boundary;
  expectFoamOrdering(polyMesh, mesh.triangles.size());
  expectMeshOk(dir + "/case");
}

TEST(FoamMesh, RefusesAPatchNameOpenFoamCannotReadAndLeavesNoFolder) {
  const std::string dir = test::scratchDirectory("foam_refusal");
  SolverMesh mesh = test::solverMeshOfExample("case2.input");
  for (const char* bad : {"a;b", "frontAndBack", "x(1)", "curve_2"}) {  // curve_2: curve 2's name
    mesh.markers[0].name = bad;
    EXPECT_THROW(writeFoamPolyMesh(dir + "/case/constant/polyMesh", mesh), OutputError) << bad;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(FoamMesh, AFailedWriteRemovesTheFoldersItMadeAndLeavesNoFile) {
  const std::string dir = test::scratchDirectory("foam_failure");
  const SolverMesh mesh = test::solverMeshOfExample("case2.input");
  // "points" is taken by a folder, so its rename fails after the other files were complete.
  fs::create_directories(dir + "/case/constant/polyMesh/points/x");
  EXPECT_THROW(writeFoamPolyMesh(dir + "/case/constant/polyMesh", mesh), OutputError);
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/case/constant/polyMesh"))
    left.push_back(e.path().filename().string());
  EXPECT_EQ(left, (std::vector<std::string>{"points", "x"})) << "a file was left beside the folder";
  fs::remove_all(dir + "/case");
  test::writeFile(dir + "/file", "a file, not a folder\n");
  EXPECT_THROW(writeFoamPolyMesh(dir + "/file/case/constant/polyMesh", mesh), OutputError);
  EXPECT_EQ(test::readFile(dir + "/file"), "a file, not a folder\n");
}

}  // namespace
}  // namespace harley
