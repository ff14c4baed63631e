#include "io/PointPairsParallel.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "io/Lexer.h"
#include "util/Errors.h"
#include "util/Parallel.h"

namespace harley {

namespace {

// Chunk starts: 0, then just after the first line end at or past each even share of the text.
std::vector<std::size_t> chunkStarts(std::string_view text, std::size_t parts, std::size_t minChunkBytes) {
  parts = std::max<std::size_t>(1, std::min(parts, text.size() / std::max<std::size_t>(1, minChunkBytes)));
  std::vector<std::size_t> starts{0};
  for (std::size_t k = 1; k < parts; ++k) {
    const std::size_t newline = text.find('\n', std::max(starts.back(), partBegin(text.size(), parts, k)));
    if (newline == std::string_view::npos || newline + 1 >= text.size()) break;
    starts.push_back(newline + 1);
  }
  starts.push_back(text.size());
  return starts;
}

struct Chunk {
  std::vector<Point2> points;
  std::vector<std::size_t> lines;  // lines within the chunk, from 1
  std::size_t newlines = 0;
  bool plain = true;
};

// Reads one chunk's pairs as the sequential reader does; any trouble only marks the chunk not plain.
void readChunk(std::string_view text, Chunk& chunk) {
  chunk.newlines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  chunk.points.reserve(text.size() / 24 + 1);
  chunk.lines.reserve(text.size() / 24 + 1);
  Lexer lexer(text, std::string(), 1);
  const auto none = [] { return std::string(); };
  try {
    while (!lexer.atEnd()) {
      chunk.lines.push_back(lexer.line());
      const double x = lexer.readCoordinate(none);
      if (lexer.atEnd()) {  // an odd count here: a pair cut in two, or a file with an odd count
        chunk.plain = false;
        return;
      }
      const double y = lexer.readCoordinate(none);
      chunk.points.push_back({x, y});
    }
  } catch (const InputError&) {
    chunk.plain = false;
  }
}

}  // namespace

bool readPairsInParallel(std::string_view text, std::size_t firstLine, std::size_t expected,
                         std::size_t parts, std::size_t minChunkBytes, ParallelPairsRead& out) {
  out = {};
  const std::vector<std::size_t> starts = chunkStarts(text, parts, minChunkBytes);
  const std::size_t count = starts.size() - 1;
  if (count < 2) return false;
  std::vector<Chunk> chunks(count);
  runParts(count,
           [&](std::size_t k) { readChunk(text.substr(starts[k], starts[k + 1] - starts[k]), chunks[k]); });

  std::size_t total = 0;
  for (const Chunk& c : chunks) {
    if (!c.plain) return false;
    total += c.points.size();
  }
  if (expected == 0 ? total == 0 : total != expected) return false;

  out.points.resize(total);
  out.lines.resize(total);
  std::vector<std::size_t> offsets(count + 1, 0), lineBase(count, firstLine);
  for (std::size_t k = 0; k < count; ++k) {
    offsets[k + 1] = offsets[k] + chunks[k].points.size();
    if (k + 1 < count) lineBase[k + 1] = lineBase[k] + chunks[k].newlines;
  }
  runParts(count, [&](std::size_t k) {
    const Chunk& c = chunks[k];
    std::copy(c.points.begin(), c.points.end(), out.points.begin() + static_cast<std::ptrdiff_t>(offsets[k]));
    for (std::size_t i = 0; i < c.lines.size(); ++i) out.lines[offsets[k] + i] = c.lines[i] - 1 + lineBase[k];
  });
  return true;
}

}  // namespace harley
