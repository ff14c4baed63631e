// Medit's .mesh and .sol (io/MeditFile.h): the exact text of a small mesh and of its solution.
#include <gtest/gtest.h>

#include "io/MeditFile.h"

namespace harley {
namespace {

TEST(MeditFile, TheMeshIsWrittenOneBasedWithCurveNumbersAsReferences) {
  SolverMesh m;
  m.points = {{0, 0}, {1, 0}, {0, 1}, {0.25, 0.25}};
  m.triangles = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  m.boundary = {{0, 1, 0}, {1, 2, 1}, {2, 0, 1}};
  m.markers = {{"bottom", MarkerKind::Wall, ""}, {"rest", MarkerKind::Farfield, ""}};
  EXPECT_EQ(formatMedit(m),
            "MeshVersionFormatted 2\n\nDimension 2\n\n"
            "Vertices\n4\n0 0 1\n1 0 1\n0 1 2\n0.25 0.25 0\n\n"
            "Edges\n3\n1 2 1\n2 3 2\n3 1 2\n\n"
            "Triangles\n3\n1 2 4 1\n2 3 4 1\n3 1 4 1\n\n"
            "End\n");
}

TEST(MeditFile, TheSolutionHoldsFourScalarsPerVertex) {
  const std::vector<Conserved> u = {{1, 0.5, -0.25, 2.5}, {1.5, 0, 0, 3}};
  EXPECT_EQ(formatMeditSolution(u),
            "MeshVersionFormatted 2\n\nDimension 2\n\nSolAtVertices\n2\n4 1 1 1 1\n"
            "1 0.5 -0.25 2.5\n1.5 0 0 3\n\nEnd\n");
  EXPECT_EQ(meditSolutionPath("dir/a.mesh"), "dir/a.sol");
  EXPECT_EQ(meditSolutionPath("b"), "b.sol");
}

}  // namespace
}  // namespace harley
