#include "io/GridFile.h"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>

#include "geometry/Predicates.h"
#include "io/AtomicFile.h"
#include "io/GridRecords.h"
#include "io/Lexer.h"
#include "io/ParallelFormat.h"
#include "util/Errors.h"
#include "util/Progress.h"

namespace harley {

namespace {

// Ids are 32-bit and kNoId is taken, so no count may exceed this.
constexpr std::size_t kMaxCount = 0xFFFFFFFEu;

std::string str(std::size_t value) { return std::to_string(value); }
std::string fileId(std::uint32_t id) { return id == kNoId ? "0" : std::to_string(std::size_t{id} + 1); }

/// Where each section starts, counted in tokens: a check made after reading finds its record's line again.
struct GridLayout {
  std::size_t header = 0;
  std::size_t edgeCells = 0;
  std::size_t edgeVertices = 0;
  std::size_t boundaryEdges = 0;
  std::size_t boundaryCurves = 0;
  std::size_t curveStarts = 0;
};

/// Reads formats.md section 2. Reading checks syntax, counts and id ranges at the line being read; the checks
/// of records against one another follow, each reporting the offending record's line or cell.
class GridFileReader {
 public:
  GridFileReader(std::string_view text, const std::string& name, ProgressObserver* observer)
      : lexer_(text, name), observer_(observer) {}
  Grid read();

 private:
  void readHeader();
  void checkHeaderRoom();
  void readPoints();
  void readEdges();
  void readBoundary();
  void readCurves();
  void readCurveStart(std::size_t k);
  template <class Describe>
  std::uint32_t readId(Describe&& describe, std::size_t count, bool zeroMeansNone);

  void checkEdges() const;
  void checkBoundaryList() const;
  void checkCurveNumbers() const;
  void checkCurveChains() const;
  void checkCurveVertices() const;
  void checkDistinctEdges() const;
  void checkCells() const;
  void checkCell(std::uint32_t cell, const std::array<std::uint32_t, 3>& edges) const;

  std::size_t edgeCellsLine(std::size_t e) const { return lexer_.lineOfToken(layout_.edgeCells + 2 * e); }
  std::size_t edgeVerticesLine(std::size_t e) const {
    return lexer_.lineOfToken(layout_.edgeVertices + 2 * e);
  }
  std::size_t boundaryEdgeLine(std::size_t i) const { return lexer_.lineOfToken(layout_.boundaryEdges + i); }
  std::size_t boundaryCurveLine(std::size_t i) const {
    return lexer_.lineOfToken(layout_.boundaryCurves + 3 * i);
  }
  std::string edgeText(std::uint32_t e) const;
  [[noreturn]] void failAt(std::size_t line, const std::string& message) const {
    throw InputError(lexer_.name(), line, message);
  }

  Lexer lexer_;
  ProgressObserver* observer_;
  /// Counts the records read (points, then each edge's cells, then its vertices) for the observer.
  std::optional<ProgressTicker> ticker_;
  std::size_t recordsRead_ = 0;
  GridLayout layout_;
  Grid grid_;
  std::size_t edgeCount_ = 0;
  std::size_t boundaryEdgeCount_ = 0;
  std::size_t pointCount_ = 0;
};

Grid GridFileReader::read() {
  readHeader();
  readPoints();
  readEdges();
  readBoundary();
  readCurves();
  checkEdges();
  checkBoundaryList();
  checkCurveNumbers();
  checkCurveVertices();
  checkCurveChains();
  checkDistinctEdges();
  checkCells();
  return std::move(grid_);
}

void GridFileReader::readHeader() {
  layout_.header = lexer_.tokenCount();
  grid_.cellCount = static_cast<std::uint32_t>(lexer_.readCount("the number of cells (n_cells)", kMaxCount));
  edgeCount_ = lexer_.readCount("the number of edges (n_edges)", kMaxCount);
  boundaryEdgeCount_ = lexer_.readCount("the number of boundary edges (n_b_edges)", kMaxCount);
  pointCount_ = lexer_.readCount("the number of points (n_points)", kMaxCount);
  checkHeaderRoom();
  ticker_.emplace(observer_, "Reading the grid", pointCount_ + 2 * edgeCount_);
}

void GridFileReader::checkHeaderRoom() {
  const std::size_t line = lexer_.lineOfToken(layout_.header);
  // Points take 2 numbers, edges 4 (e_to_c, e_to_v), boundary edges 4 (b_e, b_bc); then ncurves, ncpts(1).
  const std::size_t room = lexer_.maxRecords(1);
  if (2 * pointCount_ > room) {
    failAt(line, "header claims " + str(pointCount_) + " points but the file holds at most " + str(room / 2));
  }
  if (4 * edgeCount_ > room) {
    failAt(line, "header claims " + str(edgeCount_) + " edges but the file holds at most " + str(room / 4));
  }
  if (boundaryEdgeCount_ > edgeCount_) {
    failAt(line, "header claims " + str(boundaryEdgeCount_) + " boundary edges but only " + str(edgeCount_) +
                     " edges");
  }
  const std::size_t needed = 2 * pointCount_ + 4 * edgeCount_ + 4 * boundaryEdgeCount_ + 2;
  if (needed > room) {
    failAt(line, "header claims " + str(pointCount_) + " points, " + str(edgeCount_) + " edges and " +
                     str(boundaryEdgeCount_) + " boundary edges, at least " + str(needed) +
                     " numbers, but the file holds at most " + str(room));
  }
  // Each cell has three edges and each edge at most two cells.
  if (3 * std::size_t{grid_.cellCount} > 2 * edgeCount_) {
    failAt(line, "header claims " + str(grid_.cellCount) + " cells but " + str(edgeCount_) +
                     " edges can bound at most " + str(2 * edgeCount_ / 3));
  }
}

template <class Describe>
std::uint32_t GridFileReader::readId(Describe&& describe, std::size_t count, bool zeroMeansNone) {
  const long long id = lexer_.readInt(describe);
  const long long lowest = zeroMeansNone ? 0 : 1;
  if (id < lowest || id > static_cast<long long>(count)) {
    const std::string range =
        count == 0 && !zeroMeansNone ? "there are none" : str(lowest) + ".." + str(count);
    failAt(lexer_.tokenLine(), describe() + " is " + std::to_string(id) + ", out of range (" + range +
                                   (zeroMeansNone ? ", 0 = no cell)" : ")"));
  }
  return id == 0 ? kNoId : static_cast<std::uint32_t>(id - 1);
}

void GridFileReader::readPoints() {
  grid_.points.resize(pointCount_);
  for (std::size_t i = 0; i < pointCount_; ++i) {
    grid_.points[i].x = lexer_.readCoordinate([&] { return "the x coordinate of point " + str(i + 1); });
    grid_.points[i].y = lexer_.readCoordinate([&] { return "the y coordinate of point " + str(i + 1); });
    ticker_->tick(++recordsRead_);
  }
}

void GridFileReader::readEdges() {
  layout_.edgeCells = lexer_.tokenCount();
  grid_.edgeCells.resize(edgeCount_);
  for (std::size_t e = 0; e < edgeCount_; ++e) {
    const auto describe = [&](const char* side) {
      return "the " + std::string(side) + " of edge " + str(e + 1);
    };
    grid_.edgeCells[e][0] = readId([&] { return describe("left cell (c1)"); }, grid_.cellCount, true);
    grid_.edgeCells[e][1] = readId([&] { return describe("right cell (c2)"); }, grid_.cellCount, true);
    ticker_->tick(++recordsRead_);
  }
  layout_.edgeVertices = lexer_.tokenCount();
  grid_.edgeVertices.resize(edgeCount_);
  for (std::size_t e = 0; e < edgeCount_; ++e) {
    const auto describe = [&](const char* end) {
      return "the " + std::string(end) + " of edge " + str(e + 1);
    };
    grid_.edgeVertices[e][0] = readId([&] { return describe("first vertex (v1)"); }, pointCount_, false);
    grid_.edgeVertices[e][1] = readId([&] { return describe("second vertex (v2)"); }, pointCount_, false);
    ticker_->tick(++recordsRead_);
  }
}

void GridFileReader::readBoundary() {
  layout_.boundaryEdges = lexer_.tokenCount();
  grid_.boundaryEdges.resize(boundaryEdgeCount_);
  for (std::size_t i = 0; i < boundaryEdgeCount_; ++i) {
    grid_.boundaryEdges[i] =
        readId([&] { return "boundary edge " + str(i + 1) + " (b_e)"; }, edgeCount_, false);
  }
  layout_.boundaryCurves = lexer_.tokenCount();
  grid_.boundaryCurve.resize(boundaryEdgeCount_);
  for (std::size_t i = 0; i < boundaryEdgeCount_; ++i) {
    // The curve count comes later in the file: only the lower bound can be checked here.
    const auto describe = [&] { return "the curve number (b_bc) of boundary edge " + str(i + 1); };
    grid_.boundaryCurve[i] = readId(describe, kMaxCount, false) + 1;
    lexer_.readInt([&] { return "the first unused field (idum1) of boundary edge " + str(i + 1); });
    lexer_.readInt([&] { return "the second unused field (idum2) of boundary edge " + str(i + 1); });
  }
}

void GridFileReader::readCurves() {
  const std::size_t curveCount = lexer_.readCount("the number of curves (ncurves)", kMaxCount - 1);
  if (curveCount + 1 > lexer_.maxRecords(1)) {
    failAt(lexer_.tokenLine(), "ncurves = " + str(curveCount) + " needs " + str(curveCount + 1) +
                                   " ncpts entries but the file holds at most " + str(lexer_.maxRecords(1)));
  }
  layout_.curveStarts = lexer_.tokenCount();
  grid_.curveStart.resize(curveCount + 1);
  for (std::size_t k = 0; k <= curveCount; ++k) readCurveStart(k);
  if (!lexer_.atEnd()) {
    const std::string_view token = lexer_.readToken();
    failAt(lexer_.tokenLine(), "unexpected data after ncpts(" + str(curveCount + 1) +
                                   "), the last record: " + Lexer::quote(token));
  }
}

void GridFileReader::readCurveStart(std::size_t k) {
  const std::string name = "ncpts(" + str(k + 1) + ")";
  const long long start = lexer_.readInt([&] { return name; });
  const std::size_t line = lexer_.tokenLine();
  if (k == 0 && start != 1) {
    failAt(line, name + " is " + std::to_string(start) + ", not 1: curve 1 starts at vertex 1");
  }
  if (k > 0 && start <= static_cast<long long>(grid_.curveStart[k - 1]) + 1) {
    failAt(line, name + " = " + std::to_string(start) + " is not greater than ncpts(" + str(k) +
                     ") = " + str(grid_.curveStart[k - 1] + 1) + ": every curve needs vertices");
  }
  if (start - 1 > static_cast<long long>(pointCount_)) {
    failAt(line, name + " = " + std::to_string(start) + " makes " + std::to_string(start - 1) +
                     " boundary vertices, more than the " + str(pointCount_) + " points");
  }
  grid_.curveStart[k] = static_cast<std::uint32_t>(start - 1);
}

std::string GridFileReader::edgeText(std::uint32_t e) const {
  const auto& v = grid_.edgeVertices[e];
  return "edge " + fileId(e) + " (" + fileId(v[0]) + " -> " + fileId(v[1]) + ")";
}

void GridFileReader::checkEdges() const {
  for (std::size_t e = 0; e < edgeCount_; ++e) {
    const auto [left, right] = grid_.edgeCells[e];
    const auto [v1, v2] = grid_.edgeVertices[e];
    if (left != kNoId && left != right && v1 != v2) continue;
    const std::string edge = "edge " + str(e + 1);
    if (left == kNoId && right == kNoId) failAt(edgeCellsLine(e), edge + " has no cell on either side");
    if (left == right) failAt(edgeCellsLine(e), edge + " has cell " + fileId(left) + " on both sides");
    if (left == kNoId) {
      failAt(edgeCellsLine(e),
             edge + " has no cell on its left (c1 = 0, c2 = " + fileId(right) +
                 "): a boundary edge must have the domain on its left (c1 = its cell, c2 = 0)");
    }
    failAt(edgeVerticesLine(e), edge + " runs from vertex " + fileId(v1) + " to itself");
  }
}

void GridFileReader::checkBoundaryList() const {
  std::vector<std::uint32_t> listedAt(edgeCount_, kNoId);
  for (std::size_t i = 0; i < boundaryEdgeCount_; ++i) {
    const std::uint32_t e = grid_.boundaryEdges[i];
    const auto [left, right] = grid_.edgeCells[e];
    if (right != kNoId) {
      failAt(boundaryEdgeLine(i), "boundary edge " + str(i + 1) + " (b_e) is edge " + fileId(e) +
                                      ", which has cells on both sides (c1 = " + fileId(left) +
                                      ", c2 = " + fileId(right) + ")");
    }
    if (listedAt[e] != kNoId) {
      failAt(boundaryEdgeLine(i), "edge " + fileId(e) + " is listed twice in b_e (boundary edges " +
                                      fileId(listedAt[e]) + " and " + str(i + 1) + ")");
    }
    listedAt[e] = static_cast<std::uint32_t>(i);
  }
  for (std::size_t e = 0; e < edgeCount_; ++e) {
    if (grid_.edgeCells[e][1] == kNoId && listedAt[e] == kNoId) {
      failAt(edgeCellsLine(e),
             "edge " + str(e + 1) + " has no cell on its right (c2 = 0) but is not listed in b_e");
    }
  }
}

void GridFileReader::checkCurveNumbers() const {
  const std::size_t curveCount = grid_.curveCount();
  for (std::size_t i = 0; i < boundaryEdgeCount_; ++i) {
    const std::uint32_t curve = grid_.boundaryCurve[i];
    if (curve > curveCount) {
      failAt(boundaryCurveLine(i), "the curve number (b_bc) of boundary edge " + str(i + 1) + " is " +
                                       str(curve) + ", out of range (1.." + str(curveCount) + ")");
    }
    if (i > 0 && curve < grid_.boundaryCurve[i - 1]) {
      failAt(boundaryCurveLine(i), "boundary edge " + str(i + 1) + " is on curve " + str(curve) +
                                       " but follows one on curve " + str(grid_.boundaryCurve[i - 1]) +
                                       ": b_e must list the boundary edges curve by curve");
    }
  }
}

void GridFileReader::checkCurveVertices() const {
  // Each boundary vertex starts exactly one boundary edge, of its own curve; with as many edges per curve as
  // vertices, the boundary edges then visit every boundary vertex once.
  const std::size_t boundaryVertexCount = grid_.curveStart.back();
  std::vector<std::uint32_t> startedBy(boundaryVertexCount, kNoId);
  std::vector<std::size_t> edgesOfCurve(grid_.curveCount(), 0);
  for (std::size_t i = 0; i < boundaryEdgeCount_; ++i) {
    const std::uint32_t e = grid_.boundaryEdges[i];
    const std::size_t curve = grid_.boundaryCurve[i];
    const std::uint32_t first = grid_.curveStart[curve - 1];
    const std::uint32_t end = grid_.curveStart[curve];
    for (const std::uint32_t v : grid_.edgeVertices[e]) {
      if (v < first || v >= end) {
        failAt(boundaryEdgeLine(i), "boundary edge " + str(i + 1) + " is " + edgeText(e) + " on curve " +
                                        str(curve) + ", whose vertices are " + fileId(first) + ".." +
                                        str(end) + " (ncpts)");
      }
    }
    const std::uint32_t v1 = grid_.edgeVertices[e][0];
    if (startedBy[v1] != kNoId) {
      failAt(boundaryEdgeLine(i), "vertex " + fileId(v1) + " starts two boundary edges, " +
                                      edgeText(grid_.boundaryEdges[startedBy[v1]]) + " and " + edgeText(e));
    }
    startedBy[v1] = static_cast<std::uint32_t>(i);
    ++edgesOfCurve[curve - 1];
  }
  for (std::size_t k = 0; k < grid_.curveCount(); ++k) {
    const std::size_t vertices = grid_.curveStart[k + 1] - grid_.curveStart[k];
    if (edgesOfCurve[k] != vertices) {
      failAt(lexer_.lineOfToken(layout_.curveStarts + k),
             "curve " + str(k + 1) + " has " + str(vertices) + " vertices (ncpts) but " +
                 str(edgesOfCurve[k]) + " boundary edges (b_bc)");
    }
  }
}

void GridFileReader::checkCurveChains() const {
  std::size_t curveFirst = 0;
  for (std::size_t i = 0; i < boundaryEdgeCount_; ++i) {
    const std::uint32_t edge = grid_.boundaryEdges[i];
    const std::uint32_t end = grid_.edgeVertices[edge][1];
    const bool lastOfCurve =
        i + 1 == boundaryEdgeCount_ || grid_.boundaryCurve[i + 1] != grid_.boundaryCurve[i];
    if (lastOfCurve) {
      const std::uint32_t first = grid_.boundaryEdges[curveFirst];
      if (end != grid_.edgeVertices[first][0]) {
        failAt(boundaryEdgeLine(i),
               "curve " + str(grid_.boundaryCurve[i]) + " does not close: its last boundary edge, " +
                   edgeText(edge) + ", ends at vertex " + fileId(end) + " but its first, " + edgeText(first) +
                   ", starts at vertex " + fileId(grid_.edgeVertices[first][0]));
      }
      curveFirst = i + 1;
      continue;
    }
    const std::uint32_t next = grid_.boundaryEdges[i + 1];
    if (end != grid_.edgeVertices[next][0]) {
      failAt(boundaryEdgeLine(i + 1), "boundary edge " + str(i + 2) + " is " + edgeText(next) +
                                          ", which does not start where the boundary edge before it, " +
                                          edgeText(edge) +
                                          ", ends: each curve's edges must be listed in boundary order");
    }
  }
}

void GridFileReader::checkDistinctEdges() const {
  // Edges bucketed by their lower vertex (a counting sort): linear time, where sorting 3e6 pairs is not.
  std::vector<std::uint32_t> bucketStart(pointCount_ + 1, 0);
  for (const auto& v : grid_.edgeVertices) ++bucketStart[std::min(v[0], v[1]) + 1];
  for (std::size_t i = 0; i < pointCount_; ++i) bucketStart[i + 1] += bucketStart[i];
  std::vector<std::uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
  std::vector<std::uint32_t> bucketed(edgeCount_);
  for (std::size_t e = 0; e < edgeCount_; ++e) {
    const auto& v = grid_.edgeVertices[e];
    bucketed[fill[std::min(v[0], v[1])]++] = static_cast<std::uint32_t>(e);
  }
  std::vector<std::uint32_t> seenAt(pointCount_, kNoId);
  for (std::size_t low = 0; low < pointCount_; ++low) {
    for (std::uint32_t i = bucketStart[low]; i < bucketStart[low + 1]; ++i) {
      const std::uint32_t e = bucketed[i];
      const std::uint32_t high = std::max(grid_.edgeVertices[e][0], grid_.edgeVertices[e][1]);
      const std::uint32_t other = seenAt[high];
      if (other != kNoId && other >= bucketStart[low]) {
        const std::uint32_t first = std::min(e, bucketed[other]);
        const std::uint32_t second = std::max(e, bucketed[other]);
        failAt(edgeVerticesLine(second), "edge " + fileId(second) + " joins vertices " + fileId(low) +
                                             " and " + fileId(high) + ", as edge " + fileId(first) +
                                             " (line " + str(edgeVerticesLine(first)) +
                                             ") does: an edge is listed twice");
      }
      seenAt[high] = i;
    }
  }
}

void GridFileReader::checkCells() const {
  std::vector<std::array<std::uint32_t, 3>> cellEdges(grid_.cellCount);
  std::vector<std::uint32_t> edgesOfCell(grid_.cellCount, 0);
  for (std::size_t e = 0; e < edgeCount_; ++e) {
    for (const std::uint32_t cell : grid_.edgeCells[e]) {
      if (cell == kNoId) continue;
      if (edgesOfCell[cell] < 3) cellEdges[cell][edgesOfCell[cell]] = static_cast<std::uint32_t>(e);
      ++edgesOfCell[cell];
    }
  }
  for (std::uint32_t cell = 0; cell < grid_.cellCount; ++cell) {
    if (edgesOfCell[cell] != 3) {
      const std::uint32_t n = edgesOfCell[cell];
      failAt(0, "cell " + fileId(cell) + " has " + str(n) + (n == 1 ? " edge" : " edges") +
                    " (every cell must have exactly 3)");
    }
    checkCell(cell, cellEdges[cell]);
  }
}

void GridFileReader::checkCell(std::uint32_t cell, const std::array<std::uint32_t, 3>& edges) const {
  std::array<std::uint32_t, 6> ends{};
  for (int i = 0; i < 3; ++i) {
    ends[2 * i] = grid_.edgeVertices[edges[i]][0];
    ends[2 * i + 1] = grid_.edgeVertices[edges[i]][1];
  }
  std::sort(ends.begin(), ends.end());
  // Three distinct vertices, each on two of the edges (no edge joins a vertex to itself): a closed triangle.
  if (ends[0] != ends[1] || ends[2] != ends[3] || ends[4] != ends[5] || ends[1] == ends[2] ||
      ends[3] == ends[4]) {
    failAt(0, "cell " + fileId(cell) + ": its edges " + fileId(edges[0]) + ", " + fileId(edges[1]) + " and " +
                  fileId(edges[2]) + " do not form a closed triangle");
  }
  for (const std::uint32_t e : edges) {
    const auto [v1, v2] = grid_.edgeVertices[e];
    const std::uint32_t third = ends[0] != v1 && ends[0] != v2   ? ends[0]
                                : ends[2] != v1 && ends[2] != v2 ? ends[2]
                                                                 : ends[4];
    const bool onLeft = grid_.edgeCells[e][0] == cell;
    const int orientation = orient2d(grid_.points[v1], grid_.points[v2], grid_.points[third]);
    if (onLeft ? orientation <= 0 : orientation >= 0) {
      failAt(0, "cell " + fileId(cell) + " is inverted or has zero area: " + edgeText(e) + " (line " +
                    str(edgeCellsLine(e)) + ") has it on its " + (onLeft ? "left (c1)" : "right (c2)") +
                    " but its vertex " + fileId(third) + " is not strictly " + (onLeft ? "left" : "right") +
                    " of " + fileId(v1) + " -> " + fileId(v2));
    }
  }
}

void checkWritable(const Grid& grid) {
  if (grid.edgeCells.size() != grid.edgeVertices.size() ||
      grid.boundaryCurve.size() != grid.boundaryEdges.size()) {
    throw std::invalid_argument(
        "grid writer: edgeCells/edgeVertices or boundaryEdges/boundaryCurve differ in size");
  }
}

void emitGrid(TextWriter& out, const Grid& grid) {
  checkWritable(grid);
  writeGridHeader(out,
                  {grid.cellCount, grid.edgeVertices.size(), grid.boundaryEdges.size(), grid.points.size()});
  // The long sections are formatted on every thread, written in order (io/ParallelFormat.h).
  emitRecordsInParallel(out, grid.points.size(),
                        [&](TextWriter& text, std::size_t i) { writeGridPoint(text, grid.points[i]); });
  emitRecordsInParallel(out, grid.edgeCells.size(), [&](TextWriter& text, std::size_t i) {
    writeGridIdPair(text, grid.edgeCells[i][0], grid.edgeCells[i][1]);
  });
  emitRecordsInParallel(out, grid.edgeVertices.size(), [&](TextWriter& text, std::size_t i) {
    writeGridIdPair(text, grid.edgeVertices[i][0], grid.edgeVertices[i][1]);
  });
  writeGridBoundary(out, grid.boundaryEdges, grid.boundaryCurve, grid.curveStart);
}

}  // namespace

void writeGridHeader(TextWriter& out, const GridCounts& counts) {
  out.writeInt(static_cast<long long>(counts.cells));
  out.write(' ');
  out.writeInt(static_cast<long long>(counts.edges));
  out.write(' ');
  out.writeInt(static_cast<long long>(counts.boundaryEdges));
  out.write(' ');
  out.writeInt(static_cast<long long>(counts.points));
  out.write('\n');
}

void writeGridBoundary(TextWriter& out, std::span<const std::uint32_t> boundaryEdges,
                       std::span<const std::uint32_t> boundaryCurve,
                       std::span<const std::uint32_t> curveStart) {
  for (const std::uint32_t e : boundaryEdges) {
    out.writeInt(std::size_t{e} + 1);
    out.write('\n');
  }
  for (const std::uint32_t curve : boundaryCurve) {
    out.writeInt(curve);
    out.write(" 0 0\n");
  }
  out.writeInt(static_cast<long long>(curveStart.empty() ? 0 : curveStart.size() - 1));
  out.write('\n');
  // A grid without curves still needs ncpts(1) = number of boundary vertices + 1.
  if (curveStart.empty()) out.write("1\n");
  for (const std::uint32_t start : curveStart) {
    out.writeInt(std::size_t{start} + 1);
    out.write('\n');
  }
}

Grid parseGridText(const std::string& text, const std::string& name, ProgressObserver* observer) {
  return GridFileReader(text, name, observer).read();
}

Grid readGridFile(const std::string& path, ProgressObserver* observer) {
  const InputText input(path);
  return GridFileReader(input.text(), path, observer).read();
}

std::string formatGrid(const Grid& grid) {
  // About what a lattice-like grid takes: 17-digit coordinates, six- or seven-digit ids.
  StringWriter out(grid.points.size() * 40 + grid.edgeVertices.size() * 30 + grid.boundaryEdges.size() * 20 +
                   64);
  emitGrid(out, grid);
  return out.take();
}

void writeGridFile(const std::string& path, const Grid& grid) {
  checkWritable(grid);
  AtomicFileWriter out(path);
  emitGrid(out, grid);
  out.commit();
}

}  // namespace harley
