#include "io/PointFile.h"

#include <limits>

#include "io/AtomicFile.h"
#include "io/Lexer.h"
#include "io/PointPairsParallel.h"
#include "util/Errors.h"
#include "util/Parallel.h"

namespace harley {

namespace {

constexpr std::size_t kNoLimit = std::numeric_limits<std::size_t>::max();
// Below this many bytes a chunk is not worth a thread (a 10^6-point file is about 40 MB).
constexpr std::size_t kParallelChunkBytes = 1u << 20;

/// Reads formats.md section 1: the curves, then the optional interior block (for a point cloud, the cloud).
class PointFileReader {
 public:
  PointFileReader(std::string_view text, const std::string& name) : lexer_(text, name) {
    input_.fileName = name;
  }
  PointInput read();

 private:
  void readCurve(std::size_t curveNumber);
  void readInteriorBlock();
  void readPointCloud();
  /// Reads a point count and refuses one the rest of the file cannot hold; `claimant` names who claims it.
  template <class Describe>
  std::size_t readPointCount(Describe&& describe, const std::string& claimant);
  /// `count` pairs; `where(i)` describes point i (0-based) for messages, e.g. "point 3 of curve 2".
  template <class Where>
  void readPairs(std::size_t count, std::vector<Point2>& points, std::vector<std::size_t>& lines,
                 Where&& where);
  void readPairsToEnd(std::vector<Point2>& points, std::vector<std::size_t>& lines, const std::string& noun);
  void expectEndAfter(const std::string& what);
  /// Reads the pairs that run to the end of the file in parallel chunks into empty `points` and `lines`
  /// (io/PointPairsParallel.h); false when it cannot, the lexer untouched, for the reading in order.
  bool readPairsToEndInParallel(std::size_t expected, std::vector<Point2>& points,
                                std::vector<std::size_t>& lines);

  Lexer lexer_;
  PointInput input_;
};

PointInput PointFileReader::read() {
  const std::size_t curveCount = lexer_.readCount("the number of curves", kNoLimit);
  // Every curve needs at least its count and one pair.
  if (curveCount > lexer_.maxRecords(3)) {
    lexer_.failAt(lexer_.tokenLine(), "header claims " + std::to_string(curveCount) +
                                          " curves but the file holds at most " +
                                          std::to_string(lexer_.maxRecords(3)));
  }
  if (curveCount == 0) {
    readPointCloud();
    return std::move(input_);
  }
  input_.curves.reserve(curveCount);
  for (std::size_t k = 1; k <= curveCount; ++k) readCurve(k);
  readInteriorBlock();
  return std::move(input_);
}

template <class Describe>
std::size_t PointFileReader::readPointCount(Describe&& describe, const std::string& claimant) {
  const std::size_t count = lexer_.readCount(describe, kNoLimit);
  const std::size_t room = lexer_.maxRecords(2);
  if (count > room) {
    lexer_.failAt(lexer_.tokenLine(), claimant + " claims " + std::to_string(count) +
                                          " points but the file holds at most " + std::to_string(room));
  }
  return count;
}

void PointFileReader::readCurve(std::size_t curveNumber) {
  const std::string curve = "curve " + std::to_string(curveNumber);
  const std::size_t count = readPointCount([&] { return "the number of points of " + curve; }, curve);
  if (count == 0) lexer_.failAt(lexer_.tokenLine(), curve + " has 0 points");
  InputCurve& target = input_.curves.emplace_back();
  readPairs(count, target.points, target.lines, [&](std::size_t i) {
    return "point " + std::to_string(i + 1) + " (of " + std::to_string(count) + ") of " + curve;
  });
  // Every repeat of the first point at the end is a closing point (so that a file written back holds the
  // same curve: the writer never closes curves, and a second repeat read back would be dropped then).
  while (target.points.size() > 1 && target.points.back() == target.points.front()) {
    target.points.pop_back();
    target.lines.pop_back();
    ++input_.droppedClosingPoints;
  }
}

void PointFileReader::readInteriorBlock() {
  if (lexer_.atEnd()) return;
  const std::size_t count =
      readPointCount([] { return std::string("the number of interior points (NUMINT)"); }, "NUMINT");
  if (readPairsToEndInParallel(count, input_.interior, input_.interiorLines)) return;
  if (count == 0) {
    readPairsToEnd(input_.interior, input_.interiorLines, "interior point");
    return;
  }
  readPairs(count, input_.interior, input_.interiorLines, [&](std::size_t i) {
    return "interior point " + std::to_string(i + 1) + " (of " + std::to_string(count) + ")";
  });
  expectEndAfter("the " + std::to_string(count) + " interior points");
}

void PointFileReader::readPointCloud() {
  if (lexer_.atEnd()) {
    lexer_.fail("no points: the file declares 0 curves (a point cloud) but gives no point count");
  }
  const std::size_t count =
      readPointCount([] { return std::string("the number of points of the point cloud"); }, "header");
  if (readPairsToEndInParallel(count, input_.interior, input_.interiorLines)) return;
  if (count == 0) {
    readPairsToEnd(input_.interior, input_.interiorLines, "point");
    if (input_.interior.empty()) lexer_.fail("no points: the point cloud is empty");
    return;
  }
  readPairs(count, input_.interior, input_.interiorLines, [&](std::size_t i) {
    return "point " + std::to_string(i + 1) + " (of " + std::to_string(count) + ")";
  });
  expectEndAfter("the " + std::to_string(count) + " points of the point cloud");
}

template <class Where>
void PointFileReader::readPairs(std::size_t count, std::vector<Point2>& points,
                                std::vector<std::size_t>& lines, Where&& where) {
  points.reserve(points.size() + count);
  lines.reserve(lines.size() + count);
  for (std::size_t i = 0; i < count; ++i) {
    lines.push_back(lexer_.line());
    const double x = lexer_.readCoordinate([&] { return "the x coordinate of " + where(i); });
    const double y = lexer_.readCoordinate([&] { return "the y coordinate of " + where(i); });
    points.push_back({x, y});
  }
}

void PointFileReader::readPairsToEnd(std::vector<Point2>& points, std::vector<std::size_t>& lines,
                                     const std::string& noun) {
  while (!lexer_.atEnd()) {
    const auto where = [&] { return noun + " " + std::to_string(points.size() + 1); };
    lines.push_back(lexer_.line());
    const double x = lexer_.readCoordinate([&] { return "the x coordinate of " + where(); });
    if (lexer_.atEnd()) {
      lexer_.fail("expected the y coordinate of " + where() +
                  ", found end of file (the file holds an odd number of coordinates)");
    }
    const double y = lexer_.readCoordinate([&] { return "the y coordinate of " + where(); });
    points.push_back({x, y});
  }
}

bool PointFileReader::readPairsToEndInParallel(std::size_t expected, std::vector<Point2>& points,
                                               std::vector<std::size_t>& lines) {
  const unsigned threads = threadCount();
  if (threads < 2 || !points.empty() || lexer_.remainingBytes() < 2 * kParallelChunkBytes) return false;
  ParallelPairsRead read;
  if (!readPairsInParallel(lexer_.rest(), lexer_.restLine(), expected, threads, kParallelChunkBytes, read))
    return false;
  points = std::move(read.points);
  lines = std::move(read.lines);
  return true;
}

void PointFileReader::expectEndAfter(const std::string& what) {
  if (lexer_.atEnd()) return;
  const std::string_view token = lexer_.readToken();
  lexer_.failAt(lexer_.tokenLine(), "unexpected data after " + what + ": " + Lexer::quote(token));
}

void writePairs(TextWriter& out, const std::vector<Point2>& points) {
  for (const Point2& p : points) {
    out.writeReal(p.x);
    out.write(' ');
    out.writeReal(p.y);
    out.write('\n');
  }
}

}  // namespace

PointInput parsePointText(const std::string& text, const std::string& name) {
  return PointFileReader(text, name).read();
}

PointInput readPointFile(const std::string& path) {
  const InputText input(path);
  return PointFileReader(input.text(), path).read();
}

void writePointFile(const std::string& path, const PointInput& input) {
  AtomicFileWriter out(path);
  out.writeInt(static_cast<long long>(input.curves.size()));
  out.write('\n');
  for (const InputCurve& curve : input.curves) {
    out.writeInt(static_cast<long long>(curve.points.size()));
    out.write('\n');
    writePairs(out, curve.points);
  }
  // Without interior points NUMINT is left out; a point cloud always gets its count.
  if (input.curves.empty() || !input.interior.empty()) {
    out.writeInt(static_cast<long long>(input.interior.size()));
    out.write('\n');
    writePairs(out, input.interior);
  }
  out.commit();
}

}  // namespace harley
