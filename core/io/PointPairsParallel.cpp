#include "io/PointPairsParallel.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>

#include "io/Lexer.h"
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
  std::vector<std::size_t> lines;  // file lines for the first chunk, lines within the chunk from 1 for others
  std::size_t newlines = 0;
  bool plain = true;
};

// The coordinate whose token starts at p: its end, or nullptr for a token the Lexer would refuse (it is
// left to the reading in order, which explains it). The token is cut and read by the Lexer's own rules.
const char* scanCoordinate(const char* p, const char* end, double& value) {
  const char* tokenEnd = p;
  while (tokenEnd < end && !Lexer::endsToken(*tokenEnd)) ++tokenEnd;
  const std::optional<double> read = Lexer::coordinateOf(std::string_view(p, std::size_t(tokenEnd - p)));
  if (!read) return nullptr;
  value = *read;
  return tokenEnd;
}

// Reads one chunk's pairs as the sequential reader would; anything else (a token the Lexer must read or
// explain, a pair cut in two, an odd count) only marks the chunk not plain. `firstLine` is
// the line the chunk's text starts on (1 for a chunk whose place is not yet known), `room` how many pairs
// to reserve.
void readChunk(std::string_view text, std::size_t firstLine, std::size_t room, Chunk& chunk) {
  chunk.points.reserve(room);
  chunk.lines.reserve(room);
  const char* p = text.data();
  const char* const end = p + text.size();
  std::size_t line = firstLine;
  // Skips separators and '!' comments, counting lines; false at the end of the text.
  const auto skip = [&] {
    while (p < end) {
      if (*p == '\n') {
        ++line;
      } else if (*p == '!') {
        p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
        if (!p) p = end;
        continue;
      } else if (!Lexer::endsToken(*p)) {
        return true;
      }
      ++p;
    }
    return false;
  };
  while (skip()) {
    const std::size_t xLine = line;
    double x = 0.0, y = 0.0;
    p = scanCoordinate(p, end, x);
    if (!p || !skip() || !(p = scanCoordinate(p, end, y))) {
      chunk.plain = false;
      return;
    }
    chunk.lines.push_back(xLine);
    chunk.points.push_back({x, y});
  }
  chunk.newlines = line - firstLine;
}

// Pairs a chunk of `bytes` bytes may hold, to reserve: a 17-digit pair takes about 40 bytes.
std::size_t roomFor(std::size_t bytes) { return bytes / 24 + 1; }

}  // namespace

bool readPairsInParallel(std::string_view text, std::size_t firstLine, std::size_t expected,
                         std::size_t parts, std::size_t minChunkBytes, ParallelPairsRead& out) {
  out = {};
  const std::vector<std::size_t> starts = chunkStarts(text, parts, minChunkBytes);
  const std::size_t count = starts.size() - 1;
  if (count < 2) return false;
  // The first chunk reads straight into the result's arrays, reserved for the whole declared count (a
  // count the reader checked against the file's size), so only the later chunks are copied after it.
  std::vector<Chunk> chunks(count);
  runParts(count, [&](std::size_t k) {
    const std::string_view part = text.substr(starts[k], starts[k + 1] - starts[k]);
    if (k == 0) {
      readChunk(part, firstLine, std::max(expected, roomFor(part.size())), chunks[0]);
    } else {
      readChunk(part, 1, roomFor(part.size()), chunks[k]);
    }
  });

  std::size_t total = 0;
  for (const Chunk& c : chunks) {
    if (!c.plain) return false;
    total += c.points.size();
  }
  if (expected == 0 ? total == 0 : total != expected) return false;

  std::vector<std::size_t> offsets(count + 1, 0), lineBase(count, firstLine);
  for (std::size_t k = 0; k < count; ++k) {
    offsets[k + 1] = offsets[k] + chunks[k].points.size();
    if (k + 1 < count) lineBase[k + 1] = lineBase[k] + chunks[k].newlines;
  }
  out.points = std::move(chunks[0].points);
  out.lines = std::move(chunks[0].lines);
  out.points.resize(total);
  out.lines.resize(total);
  // The later chunks' pairs, [offsets[1], total), copied in equal shares, one per thread.
  const std::size_t later = total - offsets[1];
  runParts(count, [&](std::size_t part) {
    std::size_t i = offsets[1] + partBegin(later, count, part);
    const std::size_t end = offsets[1] + partBegin(later, count, part + 1);
    std::size_t k = 1;
    while (i < end) {
      while (offsets[k + 1] <= i) ++k;
      const Chunk& c = chunks[k];
      const std::size_t stop = std::min(end, offsets[k + 1]);
      for (; i < stop; ++i) {
        out.points[i] = c.points[i - offsets[k]];
        out.lines[i] = c.lines[i - offsets[k]] - 1 + lineBase[k];
      }
    }
  });
  return true;
}

}  // namespace harley
