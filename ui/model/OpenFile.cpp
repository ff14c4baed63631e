#include "model/OpenFile.h"

#include <fstream>

#include "io/Lexer.h"
#include "io/SolutionFile.h"
#include "io/TriangleFile.h"
#include "model/GridSnapshot.h"
#include "pipeline/SolverMeshInput.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

// Enough of a file for its first record, however wide its numbers are written.
constexpr std::streamsize kSniffBytes = 4096;

std::string beginningOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(static_cast<std::size_t>(kSniffBytes), '\0');
  in.read(head.data(), kSniffBytes);
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

}  // namespace

bool looksLikeGrid(const std::string& path) {
  const std::string head = beginningOf(path);
  if (head.empty()) return false;
  // Only whole lines: a number cut off at the end of the sample is not read.
  const std::size_t lastNewline = head.find_last_of('\n');
  const std::string_view lines(head.data(), lastNewline == std::string::npos ? head.size() : lastNewline + 1);
  try {
    Lexer lexer(lines, path);
    std::size_t numbersOnFirstLine = 0;
    const std::size_t firstLine = lexer.line();
    while (!lexer.atEnd() && lexer.line() == firstLine && numbersOnFirstLine < 5) {
      lexer.readReal("a number");
      ++numbersOnFirstLine;
    }
    return numbersOnFirstLine == 4;
  } catch (const InputError&) {
    return false;
  }
}

bool startsWithRecordMarker(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[4] = {};
  if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
  return (b[0] == 4 && b[1] == 0 && b[2] == 0 && b[3] == 0) ||
         (b[0] == 0 && b[1] == 0 && b[2] == 0 && b[3] == 4);
}

FileKind fileKindOf(const std::string& path) {
  if (looksLikeGrid(path)) return FileKind::Grid;
  if (startsWithRecordMarker(path)) return FileKind::Solution;
  // Text: an ASCII solution is exactly n_points, four reals and 4 n_points reals, which a point file
  // practically never is; let the solution reader decide.
  try {
    (void)readSolutionFile(path);
    return FileKind::Solution;
  } catch (const InputError&) {
    return FileKind::Points;
  }
}

OpenOutcome readDocumentFile(const QString& path, ProgressObserver* observer) {
  const std::string name = path.toStdString();
  OpenOutcome outcome;
  outcome.path = path;
  if (observer) observer->progress("Reading the file", 0, 0);
  const bool mesh = pipeline::isSolverMeshPath(name);
  if (mesh || looksLikeGrid(name)) {
    try {
      outcome.grid = mesh ? readSolverMeshSnapshot(name, observer) : readGridSnapshot(name, observer);
    } catch (const GeometryError& e) {
      throw InputError(name, 0, e.what());
    }
  } else {
    const bool poly = path.endsWith(QLatin1String(".poly"), Qt::CaseInsensitive);
    outcome.input = poly ? readPolyFile(name).input : readPointFile(name);
    outcome.markers = withSidecarMarkers(name, outcome.input.curves.size());
  }
  if (observer && observer->cancelRequested()) throw OperationCancelled();
  return outcome;
}

}  // namespace harley::ui
