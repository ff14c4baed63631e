// `harley --graph FILE.graph -p ...`: a METIS/Chaco graph partitioned as a user runs it. Every figure is
// the test's own, from the graph file (read here by a parser of its own) and the part file written: the
// cut and the largest part of the summary line, the two-part cuts of the Walshaw archive's four graphs
// against the archive's best, and the refusals (a bad file's line, coordinate bisection, the
// options that belong to a mesh).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "support/RunProgram.h"
#include "support/TestData.h"

namespace harley {
namespace {

namespace fs = std::filesystem;
using Outcome = test::ProgramOutcome;

Outcome harley(const std::string& dir, const std::string& args) {
  return test::runProgram(dir, HARLEY_EXE, args);
}

// The test's own reading of an unweighted .graph: each vertex's 0-based neighbours.
std::vector<std::vector<std::uint32_t>> readAdjacency(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<std::uint32_t>> rows;
  bool header = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '%') continue;
    if (header) {
      header = false;
      continue;
    }
    std::istringstream words(line);
    std::vector<std::uint32_t> row;
    for (std::uint32_t u; words >> u;) row.push_back(u - 1);
    rows.push_back(row);
  }
  return rows;
}

std::vector<std::uint32_t> readParts(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::uint32_t> parts;
  std::string line;
  while (std::getline(in, line)) {
    EXPECT_TRUE(!line.empty() && std::all_of(line.begin(), line.end(), ::isdigit)) << path << ": " << line;
    parts.push_back(static_cast<std::uint32_t>(std::stoul(line)));
  }
  return parts;
}

struct Count {
  std::size_t cut = 0;
  std::size_t largest = 0;
};
Count countOf(const std::vector<std::vector<std::uint32_t>>& rows, const std::vector<std::uint32_t>& part,
              std::uint32_t parts) {
  Count c;
  std::vector<std::size_t> size(parts, 0);
  for (std::uint32_t v = 0; v < rows.size(); ++v) {
    ++size.at(part[v]);
    for (const std::uint32_t u : rows[v])
      if (u > v && part[u] != part[v]) ++c.cut;
  }
  c.largest = *std::max_element(size.begin(), size.end());
  return c;
}

// Partitions a Walshaw graph into two parts; checks the summary against the part file and returns the cut.
std::size_t twoPartCut(const std::string& name, const std::string& type) {
  const std::string dir = test::scratchDirectory("HarleyGraphCli." + name + type);
  const std::string graph = test::testDataPath("walshaw/" + name + ".graph");
  const Outcome run = harley(dir, "--graph " + graph + " -p --partition-dim 1 --partition-type " + type +
                                      " --refine-cut -o " + name);
  EXPECT_EQ(run.exitCode, 0) << run.out;
  const auto rows = readAdjacency(graph);
  const std::vector<std::uint32_t> part = readParts(dir + "/" + name + ".part.2");
  EXPECT_EQ(part.size(), rows.size());
  if (part.size() != rows.size()) return SIZE_MAX;
  const Count c = countOf(rows, part, 2);
  // The archive's records keep the largest part within 3% of half; so must we.
  EXPECT_LE(c.largest, static_cast<std::size_t>(1.03 * std::ceil(rows.size() / 2.0))) << name;
  std::smatch m;
  const std::regex line(
      "Partition: 2 parts, cut ([0-9]+) edges, largest part ([0-9]+) vertices \\(imbalance "
      "[0-9.]+\\), communication graph: 1 pairs, max degree 1, colours 1\n");
  EXPECT_TRUE(std::regex_search(run.out, m, line)) << run.out;
  if (m.size() == 3) {
    EXPECT_EQ(std::stoul(m[1]), c.cut) << run.out;
    EXPECT_EQ(std::stoul(m[2]), c.largest) << run.out;
  }
  return c.cut;
}

TEST(HarleyGraphCli, SpectralTwoPartCutsWithinThreePercentOfTheArchivesBest) {
  // The archive's best two-part cuts and the issue's target, 3% above them (docs/performance.md, "The Walshaw
  // records, third round"): the grown starts of the cut refinement are what reaches it on 3elt and crack.
  EXPECT_LE(twoPartCut("3elt", "spectral"), 89u);        // best 87
  EXPECT_LE(twoPartCut("4elt", "spectral"), 141u);       // best 137
  EXPECT_LE(twoPartCut("crack", "spectral"), 187u);      // best 182
  EXPECT_LE(twoPartCut("whitaker3", "spectral"), 129u);  // best 126
}

TEST(HarleyGraphCli, EveryGraphTypeWritesOnePartPerVertexAndTheSummaryItsCounts) {
  const std::string dir = test::scratchDirectory("HarleyGraphCli.Types");
  // A copy in the scratch folder: without -o the parts go beside the graph, as gpmetis writes them.
  const std::string graph = dir + "/3elt.graph";
  fs::copy_file(test::testDataPath("walshaw/3elt.graph"), graph, fs::copy_options::overwrite_existing);
  const auto rows = readAdjacency(graph);
  for (const std::string type : {"2", "3", "4"}) {
    const Outcome run = harley(dir, "--graph 3elt.graph -p --partition-dim 3 --partition-type " + type);
    ASSERT_EQ(run.exitCode, 0) << run.out;
    EXPECT_NE(
        run.out.find("Reading graph 3elt.graph: 4720 vertices, 13722 edges\nnumber of partitions = 8\n"),
        std::string::npos)
        << run.out;
    EXPECT_EQ(run.out.find("Fiedler Value = ") != std::string::npos, type == "3") << run.out;
    const std::string written = graph + ".part.8";
    ASSERT_TRUE(fs::exists(written)) << run.out;
    const std::vector<std::uint32_t> part = readParts(written);
    fs::remove(written);
    ASSERT_EQ(part.size(), rows.size());
    EXPECT_TRUE(std::all_of(part.begin(), part.end(), [](std::uint32_t p) { return p < 8; }));
    const Count c = countOf(rows, part, 8);
    EXPECT_NE(run.out.find("Partition: 8 parts, cut " + std::to_string(c.cut) + " edges, largest part " +
                           std::to_string(c.largest) + " vertices (imbalance "),
              std::string::npos)
        << run.out;
  }
}

// The first Fiedler value printed: the exact solver's -lambda_2, the multilevel solve's -(its Rayleigh
// quotient), which lies above lambda_2 and within 3% of it on this airfoil graph.
TEST(HarleyGraphCli, SpectralPrintsTheExactOrTheMultilevelFiedlerValue) {
  const std::string dir = test::scratchDirectory("HarleyGraphCli.Fiedler");
  const std::string graph = test::testDataPath("walshaw/3elt.graph");
  const std::regex fiedler(R"(Fiedler Value = (-\d\.\d{14}E[-+]\d\d)\n)");
  std::map<std::string, double> value;
  for (const std::string solver : {"exact", "multilevel"}) {
    const Outcome run =
        harley(dir, "--graph " + graph + " -p --partition-dim 1 --partition-type 3 --spectral " + solver +
                        " -o " + solver);
    ASSERT_EQ(run.exitCode, 0) << run.out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(run.out, m, fiedler)) << run.out;
    value[solver] = -std::stod(m[1]);
  }
  EXPECT_NEAR(value["exact"], 2.28292851810109e-03, 1e-15);
  EXPECT_GE(value["multilevel"], value["exact"] * (1 - 1e-12));
  EXPECT_LE(value["multilevel"], value["exact"] * 1.03);
  EXPECT_EQ(
      harley(dir, "--graph " + graph + " -p --partition-dim 1 --partition-type 3 --spectral fast").exitCode,
      2);
}

// The METIS type calls the library as gpmetis does (Debian's metis package): the same parts, byte for
// byte, as gpmetis -ptype=rb|kway -ufactor=30 on the same graph. harley keeps each vertex's neighbours in
// ascending order, so the graph is written here with its rows sorted (on a file whose rows are in another
// order METIS sees another graph and cuts differently).
TEST(HarleyGraphCli, MetisTypeGivesGpmetisPartsOnTheSameGraph) {
  const std::string dir = test::scratchDirectory("HarleyGraphCli.Gpmetis");
  ASSERT_EQ(test::runProgram(dir, "/bin/sh", "-c 'command -v gpmetis'").exitCode, 0)
      << "gpmetis is missing: install Debian's metis package (.ci/deps)";
  for (const std::string name : {"3elt", "whitaker3"}) {
    const auto rows = readAdjacency(test::testDataPath("walshaw/" + name + ".graph"));
    std::size_t edges = 0;
    for (const auto& r : rows) edges += r.size();
    std::ostringstream text;
    text << rows.size() << " " << edges / 2 << "\n";
    for (auto r : rows) {
      std::sort(r.begin(), r.end());
      for (std::size_t k = 0; k < r.size(); ++k) text << (k ? " " : "") << r[k] + 1;
      text << "\n";
    }
    test::writeFile(dir + "/" + name + ".graph", text.str());
    for (const auto& [scheme, ptype] : {std::pair{"recursive", "rb"}, std::pair{"kway", "kway"}}) {
      const Outcome ours = harley(dir, "--graph " + name +
                                           ".graph -p --partition-dim 3 --partition-type 4 "
                                           "--metis-scheme " +
                                           std::string(scheme) + " -o ours");
      ASSERT_EQ(ours.exitCode, 0) << ours.out;
      const Outcome theirs = test::runProgram(
          dir, "gpmetis", "-ptype=" + std::string(ptype) + " -ufactor=30 " + name + ".graph 8");
      ASSERT_EQ(theirs.exitCode, 0) << theirs.out;
      EXPECT_EQ(test::readFile(dir + "/ours.part.8"), test::readFile(dir + "/" + name + ".graph.part.8"))
          << name << " " << scheme;
    }
  }
}

TEST(HarleyGraphCli, RefusesBadGraphsAndMeshOptionsWritingNothing) {
  const std::string dir = test::scratchDirectory("HarleyGraphCli.Refusals");
  test::writeFile(dir + "/asym.graph", "% a path with one end missing\n3 2\n2\n1 3\n\n");
  Outcome run = harley(dir, "--graph asym.graph -p --partition-dim 1 --partition-type 3 -o out");
  EXPECT_EQ(run.exitCode, 1) << run.out;
  EXPECT_NE(run.out.find("harley: asym.graph:4: vertex 2 lists 3 as a neighbour, but vertex 3 (line 5) does "
                         "not list 2\n"),
            std::string::npos)
      << run.out;
  EXPECT_FALSE(fs::exists(dir + "/out.part.2"));

  const std::string graph = test::testDataPath("walshaw/3elt.graph");
  run = harley(dir, "--graph " + graph + " -p --partition-dim 1 --partition-type 1 -o out");
  EXPECT_EQ(run.exitCode, 1) << run.out;
  EXPECT_NE(
      run.out.find("coordinate bisection (type 1) sorts the cells by their centroids, and a graph has no "
                   "coordinates"),
      std::string::npos)
      << run.out;
  EXPECT_FALSE(fs::exists(dir + "/out.part.2"));

  for (const std::string& misuse :
       {std::string("--graph ") + graph + " --partition-dim 1", "--graph " + graph + " -p --balance edges",
        "--graph " + graph + " -p -ig grid.dat", "--graph " + graph + " -p -o out.vtu"}) {
    run = harley(dir, misuse);
    EXPECT_EQ(run.exitCode, 2) << misuse << "\n" << run.out;
    EXPECT_EQ(run.out.rfind("harley: ", 0), 0u) << run.out;
  }
  run = harley(dir, "--graph " + graph + " -p --partition-dim 13 --partition-type 3");
  EXPECT_EQ(run.exitCode, 2) << run.out;
  run = harley(dir, "--help");
  EXPECT_NE(run.out.find("--graph FILE.graph"), std::string::npos);
}

}  // namespace
}  // namespace harley
