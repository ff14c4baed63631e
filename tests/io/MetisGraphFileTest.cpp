// The METIS/Chaco .graph reader (io/MetisGraphFile): what a valid file holds, comments, isolated vertices
// (empty lines), vertex weights and sizes, and every refusal with its file, line and words.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "io/MetisGraphFile.h"
#include "support/InputErrors.h"
#include "support/TestData.h"

namespace harley {
namespace {

std::vector<std::uint32_t> row(const MetisGraph& g, std::uint32_t v) {
  return {g.adjacency.begin() + g.offsets[v], g.adjacency.begin() + g.offsets[v + 1]};
}

TEST(MetisGraphFile, ReadsAdjacencyCommentsAndAnIsolatedVertex) {
  // A path 1-2-3 and an isolated vertex 4 (its empty line), comments before and among the lines.
  const MetisGraph g = parseMetisGraph("% a comment\n4 2\n2\n% between\n3 1\n2\n\n", "p.graph");
  ASSERT_EQ(g.offsets.size(), 5u);
  EXPECT_EQ(g.edges, 2u);
  EXPECT_EQ(row(g, 0), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(row(g, 1), (std::vector<std::uint32_t>{0, 2}));  // ascending, though the file lists 3 1
  EXPECT_EQ(row(g, 2), (std::vector<std::uint32_t>{1}));
  EXPECT_TRUE(row(g, 3).empty());
  EXPECT_EQ(g.weight, (std::vector<std::uint32_t>(4, 1)));
}

TEST(MetisGraphFile, ReadsVertexWeightsAndSkipsSizes) {
  const MetisGraph w = parseMetisGraph("3 2 10 1\n5 2\n7 1 3\n1 2\n", "w.graph");
  EXPECT_EQ(w.weight, (std::vector<std::uint32_t>{5, 7, 1}));
  EXPECT_EQ(row(w, 1), (std::vector<std::uint32_t>{0, 2}));
  const MetisGraph s = parseMetisGraph("2 1 110\n9 4 2\n9 6 1\n", "s.graph");
  EXPECT_EQ(s.weight, (std::vector<std::uint32_t>{4, 6}));
  EXPECT_EQ(row(s, 0), (std::vector<std::uint32_t>{1}));
}

TEST(MetisGraphFile, RefusesBadFilesNamingTheLine) {
  const std::string f = "bad.graph";
  const auto parse = [&](const std::string& text) { return [text, f] { parseMetisGraph(text, f); }; };
  test::expectInputError(parse(""), f, 0, {"empty"});
  test::expectInputError(parse("% only\n3\n"), f, 2, {"header"});
  test::expectInputError(parse("3 x\n"), f, 1, {"edge count", "whole number"});
  test::expectInputError(parse("0 0\n"), f, 1, {"vertex count", "at least 1"});
  // Vertex 1 lists 2, vertex 2 lists nobody: the asymmetry is on vertex 1's line.
  test::expectInputError(parse("2 1\n2\n\n"), f, 2,
                         {"vertex 1 lists 2", "vertex 2 (line 3) does not list 1"});
  test::expectInputError(parse("2 1\n% c\n2\n3\n"), f, 4, {"vertex 2", "neighbour 3 out of range"});
  test::expectInputError(parse("2 1\n2\n0\n"), f, 3, {"neighbour 0 out of range"});
  test::expectInputError(parse("2 1\n1 2\n1\n"), f, 2, {"vertex 1 lists itself"});
  test::expectInputError(parse("3 2\n2 2\n1 3\n2\n"), f, 2, {"lists neighbour 2 twice"});
  test::expectInputError(parse("3 2\n2\n1 3\n"), f, 3, {"ends after 2 vertex lines", "says 3"});
  test::expectInputError(parse("2 1\n2\n1\n1\n"), f, 4, {"after the last vertex"});
  test::expectInputError(parse("3 1\n2\n1 3\n2\n"), f, 3, {"more than the header's 1 edge"});
  test::expectInputError(parse("3 3\n2\n1 3\n2\n"), f, 1, {"says 3 edges", "give 2"});
  test::expectInputError(parse("2 1 1\n2 1\n1 1\n"), f, 1, {"edge weights"});
  test::expectInputError(parse("2 1 10 2\n1 1 2\n1 1 1\n"), f, 1, {"one weight per vertex, not 2"});
  test::expectInputError(parse("2 1 12\n"), f, 1, {"format", "0 or 1"});
  test::expectInputError(parse("2 1 10\n0 2\n1 1\n"), f, 2, {"vertex 1's weight", "at least 1"});
  test::expectInputError(parse("2 1 10\n"
                               "\n1 1\n"),
                         f, 2, {"vertex 1", "before the vertex's weight"});
  test::expectInputError(parse("2 1\n2\n99999999999999999999999\n"), f, 3, {"neighbour", "above"});
}

TEST(MetisGraphFile, ReadsTheWalshawGraphWhole) {
  const std::string path = test::testDataPath("walshaw/3elt.graph");
  const MetisGraph g = readMetisGraph(path);
  EXPECT_EQ(g.weight.size(), 4720u);
  EXPECT_EQ(g.edges, 13722u);
  // Every edge once as an unordered pair, counted apart from the reader's own check.
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t v = 0; v < 4720; ++v)
    for (const std::uint32_t u : row(g, v)) pairs.insert(std::minmax(u, v));
  EXPECT_EQ(pairs.size(), 13722u);
  test::expectInputError([] { readMetisGraph("/nonexistent/x.graph"); }, "/nonexistent/x.graph", 0, {});
}

}  // namespace
}  // namespace harley
