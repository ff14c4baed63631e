// `harley -p` (the manual's Case 5) as a user runs it, every result checked by the test's own counts from the
// files written: the screen output (the questions or their flags, the Fiedler values with the manual's sign,
// the summary line and the schedule), the part file (every cell in one part, the cut and the largest part of
// the summary), the schedule file (the pairs and shared vertices counted by brute force, a proper colouring
// within max degree + 1), the first Fiedler value against a dense eigen-solve of the grid's dual graph, -p on
// a grid read with -ig and after Case 4, the .vtu and .pvtu read back with VTK's readers (when built with
// VTK), and the usage errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "domain/DomainTriangulation.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "mesh/GridConversion.h"
#include "refine/Refinement.h"
#include "support/RunProgram.h"
#include "support/TestData.h"
#ifdef HARLEY_WITH_VTK
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "util/Errors.h"
#include "vtk/PvtuWriter.h"
#endif

namespace harley {
namespace {

namespace fs = std::filesystem;
using Outcome = test::ProgramOutcome;

Outcome harley(const std::string& dir, const std::string& args, const std::string& input = "") {
  return test::runProgram(dir, HARLEY_EXE, args, input);
}

// A domain file: the channel [0,4] x [0,1] round a square hole (Case 2 input, the outer curve last).
void writeChannelInput(const std::string& path) {
  test::writeFile(path, "2\n4\n1.5 0.3\n1.5 0.7\n2.5 0.7\n2.5 0.3\n4\n0 0\n4 0\n4 1\n0 1\n");
}

std::vector<std::uint32_t> readParts(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::uint32_t> parts;
  std::string line;
  while (std::getline(in, line)) {
    EXPECT_TRUE(!line.empty() &&
                std::all_of(line.begin(), line.end(), [](char c) { return c >= '0' && c <= '9'; }))
        << path << ": \"" << line << "\"";
    parts.push_back(static_cast<std::uint32_t>(std::stoul(line)));
  }
  return parts;
}

struct Exchange {
  std::uint32_t cycle, a, b, shared;
};
std::vector<Exchange> readSchedule(const std::string& path) {
  std::ifstream in(path);
  std::vector<Exchange> s;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Exchange e{};
    std::string extra;
    EXPECT_TRUE(fields >> e.cycle >> e.a >> e.b >> e.shared) << path << ": \"" << line << "\"";
    EXPECT_FALSE(fields >> extra) << path << ": \"" << line << "\"";
    s.push_back(e);
  }
  return s;
}

// The summary line's numbers.
struct Summary {
  std::size_t parts = 0, cut = 0, largest = 0, pairs = 0, degree = 0, colours = 0;
  double imbalance = 0;
};
Summary summary(const std::string& out) {
  static const std::regex line(
      R"(Partition: (\d+) parts, cut (\d+) edges, largest part (\d+) cells \(imbalance ([0-9.]+)\), communication graph: (\d+) pairs, max degree (\d+), colours (\d+))");
  std::smatch m;
  Summary s;
  if (!std::regex_search(out, m, line)) {
    ADD_FAILURE() << "no summary line in:\n" << out;
    return s;
  }
  s.parts = std::stoul(m[1]), s.cut = std::stoul(m[2]), s.largest = std::stoul(m[3]);
  s.imbalance = std::stod(m[4]);
  s.pairs = std::stoul(m[5]), s.degree = std::stoul(m[6]), s.colours = std::stoul(m[7]);
  return s;
}

// Everything the files and the summary must agree on, counted here from the grid file.
void checkFiles(const Grid& grid, const std::string& partFile, const std::string& scheduleFile,
                const Summary& s, std::size_t parts) {
  const std::vector<std::uint32_t> part = readParts(partFile);
  ASSERT_EQ(part.size(), grid.cellCount) << "one line per cell";
  std::vector<std::size_t> cells(parts, 0);
  for (const std::uint32_t p : part) {
    ASSERT_LT(p, parts);
    ++cells[p];
  }
  EXPECT_EQ(s.parts, parts);
  EXPECT_EQ(*std::max_element(cells.begin(), cells.end()), s.largest);
  std::size_t cut = 0;
  for (const auto& [l, r] : grid.edgeCells)
    if (l != kNoId && r != kNoId && part[l] != part[r]) ++cut;
  EXPECT_EQ(cut, s.cut);

  // Pairs of parts sharing vertices, by brute force over the cells' corners.
  const auto corners = gridCellCorners(grid);
  std::vector<std::set<std::uint32_t>> partsAt(grid.points.size());
  for (std::size_t c = 0; c < corners.size(); ++c)
    for (const VertexId v : corners[c]) partsAt[v].insert(part[c]);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> shared;
  for (const auto& ps : partsAt)
    for (const std::uint32_t a : ps)
      for (const std::uint32_t b : ps)
        if (a < b) ++shared[{a, b}];
  const std::vector<Exchange> schedule = readSchedule(scheduleFile);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> listed;
  std::map<std::uint32_t, std::set<std::uint32_t>> cyclesOf;
  std::map<std::uint32_t, std::size_t> degree;
  std::uint32_t lastCycle = 0;
  for (const Exchange& e : schedule) {
    EXPECT_LT(e.a, e.b);
    EXPECT_GE(e.cycle, std::max(1u, lastCycle)) << "sorted by cycle, from 1";
    lastCycle = e.cycle;
    listed[{e.a, e.b}] = e.shared;
    EXPECT_TRUE(cyclesOf[e.a].insert(e.cycle).second) << "part " << e.a << " twice in cycle " << e.cycle;
    EXPECT_TRUE(cyclesOf[e.b].insert(e.cycle).second) << "part " << e.b << " twice in cycle " << e.cycle;
    ++degree[e.a], ++degree[e.b];
  }
  EXPECT_EQ(listed, shared);
  std::size_t maxDegree = 0;
  for (const auto& [p, d] : degree) maxDegree = std::max(maxDegree, d);
  EXPECT_EQ(s.pairs, shared.size());
  EXPECT_EQ(s.degree, maxDegree);
  EXPECT_EQ(s.colours, lastCycle);
  EXPECT_LE(s.colours, maxDegree + 1);
}

TEST(HarleyPartitionCli, SpectralAfterCase3PrintsTheManualsOutputAndWritesConsistentFiles) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.Spectral");
  writeChannelInput(dir + "/channel.input");
  const Outcome run =
      harley(dir,
             "-i channel.input -o channel.grid --max-cells 700 --smooth-iters 0 -p --partition-dim 3 "
             "--partition-type spectral --spectral exact");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("Grid write complete\nnumber of partitions = 8\n"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("Enter dimension of coloring:"), std::string::npos)
      << "the flags answer the questions";
  // Seven Fiedler values, breadth-first, negative (the manual's L = -D + A), in Fortran's E format.
  const std::regex fiedler(R"(Fiedler Value = (-\d\.\d{14}E[-+]\d\d)\n)");
  std::vector<double> values;
  for (auto it = std::sregex_iterator(run.out.begin(), run.out.end(), fiedler); it != std::sregex_iterator();
       ++it)
    values.push_back(std::stod((*it)[1]));
  ASSERT_EQ(values.size(), 7u) << run.out;
  EXPECT_NE(run.out.find("Partitioning write complete\nPartition: 8 parts"), std::string::npos) << run.out;

  const Grid grid = readGridFile(dir + "/channel.grid");
  const Summary s = summary(run.out);
  checkFiles(grid, dir + "/channel.grid.part.8", dir + "/channel.grid.comm.8", s, 8);
  // The balance: 8 parts of cells within 3% of the average (the default tolerance, no refinement: exact
  // medians) - and the imbalance printed is the test's own.
  EXPECT_LE(double(s.largest), grid.cellCount / 8.0 * 1.03 + 3);
  EXPECT_NEAR(s.imbalance, s.largest * 8.0 / grid.cellCount, 1e-4);

  // The first Fiedler value is -lambda_2 of the whole grid's dual graph, solved densely here.
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(grid.cellCount, grid.cellCount);
  for (const auto& [l, r] : grid.edgeCells)
    if (l != kNoId && r != kNoId) L(l, l) += 1, L(r, r) += 1, L(l, r) -= 1, L(r, l) -= 1;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(L, Eigen::EigenvaluesOnly);
  EXPECT_NEAR(values[0], -dense.eigenvalues()(1), 1e-12 + 1e-9 * dense.eigenvalues()(1));

  // The schedule on the screen: one line per cycle, as many as the colours.
  const std::regex cycle(R"(\ncycle (\d+):)");
  std::size_t cycles = 0;
  for (auto it = std::sregex_iterator(run.out.begin(), run.out.end(), cycle); it != std::sregex_iterator();
       ++it)
    EXPECT_EQ(std::stoul((*it)[1]), ++cycles);
  EXPECT_EQ(cycles, s.colours);
  EXPECT_NE(run.out.find("Communication cost "), std::string::npos);
}

TEST(HarleyPartitionCli, TheQuestionsAreAskedWithTheMenuAndAnsweredOnStandardInput) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.Questions");
  writeChannelInput(dir + "/channel.input");
  const Outcome run = harley(dir, "-i channel.input -o c.grid --max-cells 500 --smooth-iters 0 -p", "2\n2\n");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("Enter dimension of coloring: 2\n"
                         "    1 : Coordinate bisection\n"
                         "    2 : Cuthill-McKee\n"
                         "    3 : Spectral\n"
                         "    4 : METIS\n"
                         "Enter partitioning type: 2\n"
                         "number of partitions = 4\n"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(run.out.find("Fiedler Value"), std::string::npos) << "Cuthill-McKee has none";
  checkFiles(readGridFile(dir + "/c.grid"), dir + "/c.grid.part.4", dir + "/c.grid.comm.4", summary(run.out),
             4);
  // No answers: the defaults (3, coordinate bisection), shown as "/".
  const Outcome none = harley(dir, "-i channel.input -o d.grid --max-cells 500 --smooth-iters 0 -p");
  ASSERT_EQ(none.exitCode, 0) << none.out;
  EXPECT_NE(none.out.find("Enter partitioning type: /\nnumber of partitions = 8\n"), std::string::npos)
      << none.out;
  // An answer out of range is refused with the default taken.
  const Outcome odd =
      harley(dir, "-i channel.input -o e.grid --max-cells 500 --smooth-iters 0 -p", "40\n7\n");
  ASSERT_EQ(odd.exitCode, 0) << odd.out;
  EXPECT_NE(odd.out.find("The dimension of coloring is a whole number from 0 to 12; taking 3."),
            std::string::npos);
  EXPECT_NE(odd.out.find("The partitioning type is 1, 2, 3 or 4; taking 1."), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/e.grid.part.8"));
}

TEST(HarleyPartitionCli, AGridReadWithIgIsPartitionedAndWrittenBesideTheOutput) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.Grid");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o in.grid --max-cells 1200 --smooth-iters 0").exitCode, 0);
  const Grid grid = readGridFile(dir + "/in.grid");
  for (const char* type : {"1", "cuthill-mckee", "3", "metis"}) {
    SCOPED_TRACE(type);
    const Outcome run =
        harley(dir, std::string("-ig in.grid -o out.grid -p --partition-dim 4 --balance edges --refine-cut "
                                "--partition-type ") +
                        type);
    ASSERT_EQ(run.exitCode, 0) << run.out;
    EXPECT_NE(run.out.find("Number of cells = " + std::to_string(grid.cellCount) + "\n"), std::string::npos);
    const std::string metisNote =
        std::string(type) == "metis" ? "METIS refines its own cuts: --refine-cut is for types 1 to 3.\n" : "";
    EXPECT_NE(
        run.out.find("Grid read complete\nGrid write complete\n" + metisNote + "number of partitions = 16\n"),
        std::string::npos)
        << run.out;
    EXPECT_EQ(test::readFile(dir + "/out.grid"), test::readFile(dir + "/in.grid"))
        << "the grid is written as read";
    const Summary s = summary(run.out);
    checkFiles(grid, dir + "/out.grid.part.16", dir + "/out.grid.comm.16", s, 16);
    // Edge balance: each edge weighs 1, shared by its cells; every part within 3% (plus a cell per level).
    const std::vector<std::uint32_t> part = readParts(dir + "/out.grid.part.16");
    std::vector<double> load(16, 0.0);
    for (const auto& [l, r] : grid.edgeCells) {
      const bool interior = l != kNoId && r != kNoId;
      if (l != kNoId) load[part[l]] += interior ? 0.5 : 1.0;
      if (r != kNoId) load[part[r]] += interior ? 0.5 : 1.0;
    }
    EXPECT_LE(*std::max_element(load.begin(), load.end()), grid.edgeVertices.size() / 16.0 * 1.03 + 4 * 3.0);
  }
}

TEST(HarleyPartitionCli, AnAdaptedGridIsPartitionedAfterCase4) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.Adapt");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o g.1 --max-cells 600 --smooth-iters 0").exitCode, 0);
  const Grid start = readGridFile(dir + "/g.1");
  Solution q;
  q.fsmach = 0.5;
  for (const Point2& p : start.points)
    q.values.push_back({1.0 + 0.2 * std::tanh((p.x - 2.0) / 0.1), 0.3, 0.0, 2.5});
  writeSolutionFile(dir + "/q.1", q, {});
  const Outcome run =
      harley(dir,
             "-ig g.1 -is q.1 -a -o g.2 -os q.2 --power 0.5 --max-cells 1200 --smooth-iters 0 -p "
             "--partition-dim 2 --partition-type 3");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  EXPECT_NE(run.out.find("Solution write complete\nnumber of partitions = 4\n"), std::string::npos)
      << run.out;
  const Grid adapted = readGridFile(dir + "/g.2");
  EXPECT_GT(adapted.cellCount, start.cellCount);
  checkFiles(adapted, dir + "/g.2.part.4", dir + "/g.2.comm.4", summary(run.out), 4);
}

// -p with an OpenFOAM output: the case's folders are made as without -p, and the part and schedule files
// go beside the polyMesh folder (not into it as hidden files when the path ends in a slash).
TEST(HarleyPartitionCli, APolyMeshOutputMakesItsFoldersAndThePartFilesGoBesideIt) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.PolyMesh");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o in.grid --max-cells 600 --smooth-iters 0").exitCode, 0);
  for (const std::string output : {"a/constant/polyMesh", "b/constant/polyMesh/"}) {
    SCOPED_TRACE(output);
    const std::string base = dir + "/" + output.substr(0, output.find("polyMesh")) + "polyMesh";
    const Outcome run = harley(dir, "-ig in.grid -p --partition-dim 2 --partition-type 1 -o " + output);
    ASSERT_EQ(run.exitCode, 0) << run.out;
    for (const char* file : {"points", "faces", "owner", "neighbour", "boundary"})
      EXPECT_TRUE(fs::is_regular_file(base + "/" + file)) << file;
    EXPECT_TRUE(fs::is_regular_file(base + ".part.4"));
    EXPECT_TRUE(fs::is_regular_file(base + ".comm.4"));
    EXPECT_FALSE(fs::exists(base + "/.part.4"));
    EXPECT_FALSE(fs::exists(base + "/.comm.4"));
  }
}

TEST(HarleyPartitionCli, UsageErrorsAreRefusedWithAMessage) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.Usage");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o in.grid --max-cells 200 --smooth-iters 0").exitCode, 0);
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"-ig in.grid -p --partition-dim 13", "--partition-dim takes a whole number from 0 to 12"},
      {"-ig in.grid -p --partition-dim two", "--partition-dim takes a whole number from 0 to 12"},
      {"-ig in.grid -p --partition-type 5", "--partition-type takes 1|coordinate"},
      {"-ig in.grid -p --balance vertices", "--balance takes cells or edges"},
      {"-ig in.grid -p --message-cost 1", "--message-cost takes ALPHA,BETA"},
      {"-ig in.grid -p --partition-dim", "needs a dimension 0..12 after it"},
      {"-i channel.input --partition-dim 3", "need -p"},
      {"-ig in.grid --partition-type 1", "need -p"},
      {"-ig in.grid", "or of a partitioning run (-p)"},
      {"-ig in.grid -i channel.input -p", "-ig with -p partitions the grid read"},
      {"-i channel.input -o x.pvtu", ""},
  };
  for (const auto& c : cases) {
    const Outcome run = harley(dir, c.args);
    EXPECT_EQ(run.exitCode, 2) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find("harley: "), std::string::npos) << c.args;
  }
  // More parts than cells is no malformed command line but a request no grid of that size can meet: the
  // reason and exit 1 (ImpossibleRequest), and nothing written.
  const Outcome impossible = harley(dir, "-ig in.grid -o out.grid -p --partition-dim 12 --partition-type 1");
  EXPECT_EQ(impossible.exitCode, 1) << impossible.out;
  EXPECT_NE(impossible.out.find("harley: cannot split"), std::string::npos) << impossible.out;
  EXPECT_FALSE(fs::exists(dir + "/out.grid.part.4096"));
  // A grid that is not there: an input error naming it.
  const Outcome missing = harley(dir, "-ig nothere.grid -p --partition-dim 1");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.out.find("nothere.grid"), std::string::npos) << missing.out;
}

#ifdef HARLEY_WITH_VTK
TEST(HarleyPartitionCli, VtuAndPvtuOutputsReadBackWithVtksReaders) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.Vtk");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o in.grid --max-cells 900 --smooth-iters 0").exitCode, 0);
  const Grid grid = readGridFile(dir + "/in.grid");

  // -o G.vtu: one file, a "part" cell array equal to the part file (written as G.part.P).
  const Outcome one = harley(dir, "-ig in.grid -o one.vtu -p --partition-dim 3 --partition-type 1");
  ASSERT_EQ(one.exitCode, 0) << one.out;
  EXPECT_NE(one.out.find("Grid write complete\nPartitioning write complete\n"), std::string::npos) << one.out;
  const std::vector<std::uint32_t> part = readParts(dir + "/one.part.8");
  ASSERT_EQ(part.size(), grid.cellCount);
  vtkNew<vtkXMLUnstructuredGridReader> single;
  single->SetFileName((dir + "/one.vtu").c_str());
  single->Update();
  vtkUnstructuredGrid* ug = single->GetOutput();
  ASSERT_EQ(ug->GetNumberOfCells(), vtkIdType(grid.cellCount));
  vtkDataArray* partArray = ug->GetCellData()->GetArray("part");
  ASSERT_NE(partArray, nullptr);
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c) ASSERT_EQ(partArray->GetTuple1(c), part[c]) << c;

  // -o G.pvtu: the pieces G_0.vtu ... G_7.vtu beside it, read through the parallel reader.
  const Outcome run = harley(dir, "-ig in.grid -o many.pvtu -p --partition-dim 3 --partition-type 3");
  ASSERT_EQ(run.exitCode, 0) << run.out;
  for (int p = 0; p < 8; ++p) EXPECT_TRUE(fs::exists(dir + "/many_" + std::to_string(p) + ".vtu")) << p;
  const std::vector<std::uint32_t> parts = readParts(dir + "/many.part.8");
  vtkNew<vtkXMLPUnstructuredGridReader> reader;
  reader->SetFileName((dir + "/many.pvtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* all = reader->GetOutput();
  ASSERT_EQ(all->GetNumberOfCells(), vtkIdType(grid.cellCount)) << "total cells equal the grid's";
  vtkDataArray* cellIds = all->GetCellData()->GetArray("GlobalCellId");
  vtkDataArray* cellParts = all->GetCellData()->GetArray("part");
  vtkDataArray* pointIds = all->GetPointData()->GetArray("GlobalPointId");
  ASSERT_NE(cellIds, nullptr);
  ASSERT_NE(cellParts, nullptr);
  ASSERT_NE(pointIds, nullptr);
  std::set<std::uint32_t> seen;
  for (vtkIdType c = 0; c < all->GetNumberOfCells(); ++c) {
    const auto id = static_cast<std::uint32_t>(cellIds->GetTuple1(c));
    ASSERT_LT(id, grid.cellCount);
    EXPECT_TRUE(seen.insert(id).second) << "cell " << id << " in two pieces";
    EXPECT_EQ(cellParts->GetTuple1(c), parts[id]);
  }
  // Points: each piece's are its cells' corners, so interface points come more than once; each is the grid
  // point its global id names.
  EXPECT_GT(all->GetNumberOfPoints(), vtkIdType(grid.points.size())) << "interface points duplicated";
  for (vtkIdType k = 0; k < all->GetNumberOfPoints(); ++k) {
    const auto id = static_cast<std::size_t>(pointIds->GetTuple1(k));
    ASSERT_LT(id, grid.points.size());
    double xyz[3];
    all->GetPoint(k, xyz);
    EXPECT_EQ(xyz[0], grid.points[id].x);
    EXPECT_EQ(xyz[1], grid.points[id].y);
  }

  // After Case 4 the pieces carry the solution: a linear density, which the adaptation interpolates exactly.
  Solution q;
  for (const Point2& p : grid.points) q.values.push_back({1.0 + 0.1 * p.x + 0.05 * p.y, 0.3, 0.0, 2.5});
  writeSolutionFile(dir + "/q.1", q, {});
  const Outcome adapted = harley(dir,
                                 "-ig in.grid -is q.1 -a -o ad.pvtu -os q.2 --power 0.5 --max-cells 1300 "
                                 "--smooth-iters 0 -p --partition-dim 2 --partition-type 1");
  ASSERT_EQ(adapted.exitCode, 0) << adapted.out;
  vtkNew<vtkXMLPUnstructuredGridReader> again;
  again->SetFileName((dir + "/ad.pvtu").c_str());
  again->Update();
  vtkUnstructuredGrid* ad = again->GetOutput();
  EXPECT_EQ(ad->GetNumberOfCells(), vtkIdType(readParts(dir + "/ad.part.4").size()));
  EXPECT_GT(ad->GetNumberOfCells(), vtkIdType(grid.cellCount));
  vtkDataArray* rho = ad->GetPointData()->GetArray("rho");
  ASSERT_NE(rho, nullptr);
  for (vtkIdType k = 0; k < ad->GetNumberOfPoints(); ++k) {
    double xyz[3];
    ad->GetPoint(k, xyz);
    EXPECT_NEAR(rho->GetTuple1(k), 1.0 + 0.1 * xyz[0] + 0.05 * xyz[1], 1e-12);
  }
  EXPECT_NE(ad->GetCellData()->GetArray("part"), nullptr);
}

// The extension in any case, as the writers are picked: -o G.VtU and G.PvTu are a .vtu and a .pvtu, with
// the part file named after G, the same bytes as the lower-case names'.
TEST(HarleyPartitionCli, AVtuOrPvtuNameInAnyCaseIsOne) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.VtkCase");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o in.grid --max-cells 400 --smooth-iters 0").exitCode, 0);
  for (const auto& [lower, mixed, base] : {std::array<std::string, 3>{"a.vtu", "b.VtU", "b"},
                                           std::array<std::string, 3>{"c.pvtu", "d.PvTu", "d"}}) {
    const Outcome want = harley(dir, "-ig in.grid -p --partition-dim 2 --partition-type 1 -o " + lower);
    const Outcome got = harley(dir, "-ig in.grid -p --partition-dim 2 --partition-type 1 -o " + mixed);
    ASSERT_EQ(want.exitCode, 0) << want.out;
    ASSERT_EQ(got.exitCode, 0) << got.out;
    EXPECT_NE(got.out.find("Grid write complete\nPartitioning write complete\n"), std::string::npos)
        << got.out;
    EXPECT_TRUE(fs::exists(dir + "/" + base + ".part.4")) << mixed;
    if (mixed.ends_with("VtU")) {
      EXPECT_EQ(test::readFile(dir + "/" + lower), test::readFile(dir + "/" + mixed));
    } else {  // the pieces beside the .pvtu, named after its stem
      for (int p = 0; p < 4; ++p)
        EXPECT_TRUE(fs::exists(dir + "/" + base + "_" + std::to_string(p) + ".vtu")) << p;
    }
  }
}

// writePvtu (VTK's parallel writer, which by itself leaves an empty piece out): a part without cells still
// gets its piece, empty, and its entry in the summary; nothing temporary is left beside the files; a folder
// that does not exist is an OutputError and leaves nothing.
TEST(PvtuWriter, APartWithoutCellsGetsAnEmptyPieceAndNothingIsLeftBehind) {
  const std::string dir = test::scratchDirectory("PvtuWriter.EmptyPart");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o in.grid --max-cells 300 --smooth-iters 0").exitCode, 0);
  const Grid grid = readGridFile(dir + "/in.grid");
  std::vector<std::uint32_t> part(grid.cellCount);
  for (std::uint32_t c = 0; c < grid.cellCount; ++c) part[c] = c % 2 == 0 ? 0 : 2;  // part 1 has no cells
  vtkio::PartitionedGrid pg;
  pg.grid = &grid;
  pg.part = part;
  pg.partCount = 3;
  vtkio::writePvtu(dir + "/e.pvtu", pg);
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  EXPECT_EQ(names,
            (std::set<std::string>{"channel.input", "in.grid", "e.pvtu", "e_0.vtu", "e_1.vtu", "e_2.vtu"}));
  std::ifstream summary(dir + "/e.pvtu");
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<Piece Source=\"e_1.vtu\"/>"), std::string::npos) << text;
  vtkNew<vtkXMLUnstructuredGridReader> empty;
  empty->SetFileName((dir + "/e_1.vtu").c_str());
  empty->Update();
  EXPECT_EQ(empty->GetOutput()->GetNumberOfCells(), 0);
  vtkNew<vtkXMLPUnstructuredGridReader> reader;
  reader->SetFileName((dir + "/e.pvtu").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetNumberOfPieces(), 3);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), vtkIdType(grid.cellCount));

  EXPECT_THROW(vtkio::writePvtu(dir + "/no/such/folder/x.pvtu", pg), OutputError);
  EXPECT_FALSE(fs::exists(dir + "/no"));
}
#else
TEST(HarleyPartitionCli, VtkOutputsAreRefusedWithoutVtk) {
  const std::string dir = test::scratchDirectory("HarleyPartitionCli.NoVtk");
  writeChannelInput(dir + "/channel.input");
  ASSERT_EQ(harley(dir, "-i channel.input -o in.grid --max-cells 200 --smooth-iters 0").exitCode, 0);
  for (const char* out : {"x.vtu", "x.pvtu", "x.VtU", "x.PVTU"}) {
    const Outcome run = harley(dir, std::string("-ig in.grid -p --partition-dim 1 -o ") + out);
    EXPECT_EQ(run.exitCode, 2) << run.out;
    EXPECT_NE(run.out.find("not available in this build"), std::string::npos) << run.out;
  }
}
#endif

}  // namespace
}  // namespace harley
