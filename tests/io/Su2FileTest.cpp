// The SU2 mesh file (io/Su2File.h): the SU2 documentation's square byte for byte, round trips, and one bad
// file per refusal, each named by file and line.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdlib>
#include <sstream>
#include <string>

#include "io/Su2File.h"
#include "support/InputErrors.h"

namespace harley {
namespace {

// The 3x3-point square of SU2's documentation (su2code.github.io, docs_v7 "Mesh File", section
// Specification): its sections as the page lists them, in the order of its example generators (NDIME,
// NELEM, NPOIN, NMARK), with the page's 14-decimal coordinates.
const char* const kDocumentedSquare =
    "NDIME= 2\n"
    "NELEM= 8\n"
    "5 0 1 3\n"
    "5 1 4 3\n"
    "5 1 2 4\n"
    "5 2 5 4\n"
    "5 3 4 6\n"
    "5 4 7 6\n"
    "5 4 5 7\n"
    "5 5 8 7\n"
    "NPOIN= 9\n"
    "0.00000000000000 0.00000000000000\n"
    "0.50000000000000 0.00000000000000\n"
    "1.00000000000000 0.00000000000000\n"
    "0.00000000000000 0.50000000000000\n"
    "0.50000000000000 0.50000000000000\n"
    "1.00000000000000 0.50000000000000\n"
    "0.00000000000000 1.00000000000000\n"
    "0.50000000000000 1.00000000000000\n"
    "1.00000000000000 1.00000000000000\n"
    "NMARK= 4\n"
    "MARKER_TAG= lower\n"
    "MARKER_ELEMS= 2\n"
    "3 0 1\n"
    "3 1 2\n"
    "MARKER_TAG= right\n"
    "MARKER_ELEMS= 2\n"
    "3 2 5\n"
    "3 5 8\n"
    "MARKER_TAG= upper\n"
    "MARKER_ELEMS= 2\n"
    "3 8 7\n"
    "3 7 6\n"
    "MARKER_TAG= left\n"
    "MARKER_ELEMS= 2\n"
    "3 6 3\n"
    "3 3 0\n";

// The one formatting difference we document: a coordinate is written in its shortest exact form ("0.5"),
// the page prints 14 decimals. Every coordinate line of `text` rewritten so, every other line kept.
std::string withShortestCoordinates(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  bool inPoints = false;
  while (std::getline(in, line)) {
    if (line.rfind("NPOIN=", 0) == 0) {
      inPoints = true;
    } else if (line.rfind("NMARK=", 0) == 0) {
      inPoints = false;
    } else if (inPoints) {
      std::istringstream words(line);
      std::string x, y;
      words >> x >> y;
      char buffer[64];
      std::string rewritten;
      for (const std::string& w : {x, y}) {
        const auto end = std::to_chars(buffer, buffer + sizeof buffer, std::strtod(w.c_str(), nullptr)).ptr;
        rewritten += (rewritten.empty() ? "" : " ") + std::string(buffer, end);
      }
      line = rewritten;
    }
    out += line + "\n";
  }
  return out;
}

SolverMesh documentedSquare() {
  SolverMesh m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.points.push_back({0.5 * i, 0.5 * j});
  m.triangles = {{0, 1, 3}, {1, 4, 3}, {1, 2, 4}, {2, 5, 4}, {3, 4, 6}, {4, 7, 6}, {4, 5, 7}, {5, 8, 7}};
  m.boundary = {{0, 1, 0}, {1, 2, 0}, {2, 5, 1}, {5, 8, 1}, {8, 7, 2}, {7, 6, 2}, {6, 3, 3}, {3, 0, 3}};
  for (const char* name : {"lower", "right", "upper", "left"})
    m.markers.push_back({name, MarkerKind::Other, ""});
  return m;
}

TEST(Su2File, TheDocumentedSquareIsWrittenByteForByteApartFromTheCoordinatesShortestForm) {
  const std::string ours = formatSu2(documentedSquare());
  EXPECT_EQ(ours, withShortestCoordinates(kDocumentedSquare));
  // The documented file itself reads as the same mesh.
  const SolverMeshRead read = parseSu2Text(kDocumentedSquare, "square.su2");
  EXPECT_EQ(read.mesh.points, documentedSquare().points);
  EXPECT_EQ(read.mesh.triangles, documentedSquare().triangles);
  EXPECT_EQ(read.mesh.boundary, documentedSquare().boundary);
  EXPECT_EQ(read.mesh.markers, documentedSquare().markers);
  EXPECT_EQ(read.triangleLines.front(), 3u);
  EXPECT_EQ(read.boundaryLines.back(), 37u);
}

TEST(Su2File, ARoundTripGivesTheSameMeshExactly) {
  SolverMesh m = documentedSquare();
  m.points[4] = {0.1 + 0.2, 1.0 / 3.0};  // reals that need all 17 digits
  const SolverMeshRead read = parseSu2Text(formatSu2(m), "round.su2");
  EXPECT_EQ(read.mesh.points, m.points);
  EXPECT_EQ(read.mesh.triangles, m.triangles);
  EXPECT_EQ(read.mesh.boundary, m.boundary);
  EXPECT_EQ(read.mesh.markers, m.markers);
}

TEST(Su2File, TheReaderTakesCommentsLegacyIndicesAndSectionsInAnyOrder) {
  const std::string text =
      "% a comment\nNDIME=2\nNPOIN= 3 3\n0 0 0\n1 0 1\n0 1 2\nNELEM= 1\n5 0 1 2 0\n"
      "NMARK= 1\nMARKER_TAG= wall\nMARKER_ELEMS= 3\n3 0 1\n3 1 2\n3 2 0\n";
  const SolverMeshRead read = parseSu2Text(text, "t.su2");
  ASSERT_EQ(read.mesh.points.size(), 3u);
  ASSERT_EQ(read.mesh.triangles.size(), 1u);
  EXPECT_EQ(read.mesh.boundary.size(), 3u);
  EXPECT_EQ(read.mesh.markers.front().name, "wall");
}

// A small valid file with one line changed.
std::string square(int line, const std::string& replacement) {
  std::istringstream in(kDocumentedSquare);
  std::string l, out;
  for (int k = 1; std::getline(in, l); ++k) out += (k == line ? replacement : l) + "\n";
  return out;
}

void expectBad(const std::string& text, std::size_t line, const std::vector<std::string>& words) {
  test::expectInputError([&] { (void)parseSu2Text(text, "bad.su2"); }, "bad.su2", line, words);
}

TEST(Su2File, BadFilesAreRefusedWithFileAndLine) {
  expectBad(square(1, "NDIME= 3"), 1, {"2-D"});
  expectBad(square(3, "9 0 1 4 3"), 3, {"type 9", "quadrilateral", "triangle"});
  expectBad(square(3, "5 0 1 30"), 3, {"point index 30", "out of range", "NPOIN= 9"});
  expectBad(square(12, "nan 0"), 12, {"x", "finite"});
  expectBad(square(21, "FFD_NBOX= 1"), 21, {"unexpected keyword FFD_NBOX="});
  expectBad(square(2, "NELEM= 9"), 11, {"NELEM= 9", "announces 9", "has 8"});
  expectBad(square(11, "NPOIN= 10"), 21, {"NPOIN= 10", "has 9"});
  expectBad(square(25, "5 0 1 3"), 25, {"marker lower", "type 5", "lines"});
  expectBad(square(30, "MARKER_TAG= right"), 30, {"a second marker named right"});
  expectBad(square(21, "NMARK= 5"), 37, {"NMARK= 5", "announces 5", "has 4"});
  expectBad(square(2, "NELEM= 1000000000"), 2, {"too short"});
  // A count on a last line without a newline (found by fuzz_su2_file: the bound on the lines left wrapped).
  expectBad("NDIME= 2\nNELEM= 99", 2, {"too short"});
  expectBad("NDIME= 2\nNELEM= 0\nNPOIN= 0\n", 3, {"no NMARK"});
  expectBad(square(5, "5 1 4"), 5, {"5 i j k"});
}

}  // namespace
}  // namespace harley
