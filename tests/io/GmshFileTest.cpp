// Gmsh's .msh file, versions 4.1 and 2.2 (io/GmshFile.h): the sections as written, round trips of both
// versions, files as Gmsh itself writes them (sparse node tags, point elements, lines without a physical
// group), and one bad file per refusal with its file and line.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "io/GmshFile.h"
#include "support/InputErrors.h"

namespace harley {
namespace {

// A unit square with a square hole: outer curve 0-1-2-3 counter-clockwise, the hole 4-5-6-7 clockwise.
SolverMesh squareWithHole() {
  SolverMesh m;
  m.points = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1, 1}, {1, 2}, {2, 2}, {2, 1}};
  m.triangles = {{0, 1, 7}, {0, 7, 4}, {1, 2, 6}, {1, 6, 7}, {2, 3, 5}, {2, 5, 6}, {3, 0, 4}, {3, 4, 5}};
  m.boundary = {{4, 5, 0}, {5, 6, 0}, {6, 7, 0}, {7, 4, 0}, {0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {3, 0, 1}};
  m.markers = {{"wall", MarkerKind::Wall, ""}, {"farfield", MarkerKind::Farfield, ""}};
  return m;
}

void expectSameMesh(const SolverMesh& read, const SolverMesh& written) {
  EXPECT_EQ(read.points, written.points);
  EXPECT_EQ(read.triangles, written.triangles);
  EXPECT_EQ(read.boundary, written.boundary);
  ASSERT_EQ(read.markers.size(), written.markers.size());
  for (std::size_t k = 0; k < read.markers.size(); ++k)
    EXPECT_EQ(read.markers[k].name, written.markers[k].name);
}

TEST(GmshFile, Version41HasPhysicalNamesOneCurveEntityPerMarkerAndOneSurface) {
  const std::string text = formatMsh(squareWithHole(), MshVersion::V41);
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0), 0u) << text;
  EXPECT_NE(
      text.find("$PhysicalNames\n3\n1 1 \"wall\"\n1 2 \"farfield\"\n2 1 \"domain\"\n$EndPhysicalNames\n"),
      std::string::npos)
      << text;
  // Two curves with their boxes and physical tags, one surface bounded by both.
  EXPECT_NE(
      text.find("$Entities\n0 2 1 0\n1 1 1 0 2 2 0 1 1 0\n2 0 0 0 3 3 0 1 2 0\n1 0 0 0 3 3 0 1 1 2 1 2\n"
                "$EndEntities\n"),
      std::string::npos)
      << text;
  // Nodes by entity: the hole's four on curve 1, the outer four on curve 2; no interior point.
  EXPECT_NE(text.find("$Nodes\n2 8 1 8\n1 1 0 4\n5\n6\n7\n8\n1 1 0\n1 2 0\n2 2 0\n2 1 0\n1 2 0 4\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("$Elements\n3 16 1 16\n1 1 1 4\n1 5 6\n"), std::string::npos) << text;
  EXPECT_NE(text.find("2 1 2 8\n9 1 2 8\n"), std::string::npos) << text;
}

TEST(GmshFile, Version22HasPhysicalThenElementaryTags) {
  const std::string text = formatMsh(squareWithHole(), MshVersion::V22);
  EXPECT_EQ(text.rfind("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", 0), 0u) << text;
  EXPECT_NE(text.find("$Nodes\n8\n1 0 0 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("$Elements\n16\n1 1 2 1 1 5 6\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n5 1 2 2 2 1 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n9 2 2 1 1 1 2 8\n"), std::string::npos) << text;
}

TEST(GmshFile, BothVersionsRoundTripExactly) {
  SolverMesh m = squareWithHole();
  m.points[0] = {0.1 + 0.2 - 0.3, 0};  // 5.55e-17: needs its 17 digits
  for (const MshVersion v : {MshVersion::V41, MshVersion::V22})
    expectSameMesh(parseMshText(formatMsh(m, v), "round.msh").mesh, m);
}

TEST(GmshFile, AFileAsGmshWritesItIsRead) {
  // Sparse node tags, a point element, parametric nodes on a curve, and lines of a curve that has no
  // physical group (grouped by their curve entity, named curve_K).
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Entities\n1 1 1 0\n7 0 0 0 0 0 0 0\n3 0 0 0 1 1 0 0 0\n1 0 0 0 1 1 0 0 1 3\n$EndEntities\n"
      "$Nodes\n3 3 10 30\n0 7 0 1\n10\n0 0 0\n1 3 1 1\n20\n1 0 0 0.5\n2 1 0 1\n30\n0 1 0\n$EndNodes\n"
      "$Elements\n3 5 1 5\n0 7 15 1\n1 10\n1 3 1 3\n2 10 20\n3 20 30\n4 30 10\n2 1 2 1\n5 10 20 30\n"
      "$EndElements\n$NodeData\n1\n\"x\"\n$EndNodeData\n";
  const SolverMeshRead read = parseMshText(text, "gmsh.msh");
  EXPECT_EQ(read.mesh.points, (std::vector<Point2>{{0, 0}, {1, 0}, {0, 1}}));
  ASSERT_EQ(read.mesh.triangles.size(), 1u);
  EXPECT_EQ(read.mesh.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  ASSERT_EQ(read.mesh.boundary.size(), 3u);
  ASSERT_EQ(read.mesh.markers.size(), 1u);
  EXPECT_EQ(read.mesh.markers[0].name, "curve_1");
  EXPECT_EQ(read.boundaryLines[0], 27u);
}

std::string withLine(const std::string& text, int line, const std::string& replacement) {
  std::istringstream in(text);
  std::string l, out;
  for (int k = 1; std::getline(in, l); ++k) out += (k == line ? replacement : l) + "\n";
  return out;
}

void expectBad(const std::string& text, std::size_t line, const std::vector<std::string>& words) {
  test::expectInputError([&] { (void)parseMshText(text, "bad.msh"); }, "bad.msh", line, words);
}

TEST(GmshFile, BadFilesAreRefusedWithFileAndLine) {
  const std::string v22 = formatMsh(squareWithHole(), MshVersion::V22);
  // Lines of v22: 1-3 format, 4-9 names, 10 $Nodes, 11 count, 12-19 nodes, 20 $EndNodes, 21 $Elements,
  // 22 count, 23-38 elements, 39 $EndElements.
  expectBad(withLine(v22, 2, "2.2 1 8"), 2, {"binary"});
  expectBad(withLine(v22, 2, "4.0 0 8"), 2, {"version 4.0", "4.1 and 2.2"});
  expectBad(withLine(v22, 12, "1 0 0 1"), 12, {"z = 1", "z = 0"});
  expectBad(withLine(v22, 13, "2 nan 0 0"), 13, {"x", "finite"});
  expectBad(withLine(v22, 31, "9 2 2 1 1 1 2 99"), 31, {"node 99", "not in $Nodes"});
  expectBad(withLine(v22, 31, "9 3 2 1 1 1 2 8 7"), 31, {"type 3", "quadrangle", "triangles"});
  expectBad(withLine(v22, 11, "9"), 20, {"announces 9", "holds 8"});
  expectBad(withLine(v22, 13, "1 1 0 0"), 13, {"node 1", "defined twice"});
  expectBad(withLine(v22, 39, "$End"), 39, {"$EndElements"});
  expectBad(withLine(v22, 1, "$Mesh"), 1, {"$MeshFormat"});

  const std::string v41 = formatMsh(squareWithHole(), MshVersion::V41);
  // 10 $Entities, 11 counts, 12-13 curves, 14 surface, 15 $EndEntities, 16 $Nodes, 17 header, 18 block.
  expectBad(withLine(v41, 17, "2 9 1 9"), 35, {"announces 9 nodes", "hold 8"});
  expectBad(withLine(v41, 11, "0 2 1 1"), 11, {"3-D"});
  expectBad(v41.substr(0, v41.find("$Elements")), 36, {"no $Elements"});
}

}  // namespace
}  // namespace harley
