#pragma once
/// \file PointPairsParallel.h
/// The coordinate pairs of a point file read in parallel chunks (issue 20 item 5): the text is cut just
/// after line ends, and each chunk is read by a scanner that knows its first line, skips separators and
/// `!` comments itself and has each token cut and read by the Lexer's own rules (Lexer::endsToken,
/// Lexer::coordinateOf), so a number means what it means to the reading in order; the chunks' points are
/// joined in order. Only a plain reading is accepted: whatever the sequential reader would have to explain
/// (a token it refuses, a pair split over a cut, a total other than declared) makes it give up, so that the
/// caller reads the text in order and says exactly what it says today, with the same line.

#include <cstddef>
#include <string_view>
#include <vector>

#include "geometry/Point.h"

namespace harley {

struct ParallelPairsRead {
  std::vector<Point2> points;
  std::vector<std::size_t> lines;  ///< the file line of each point (its x coordinate's)
};

/// Reads `text` (the rest of a file, from a pair's start to the end; its first line is `firstLine`) as
/// coordinate pairs in up to `parts` chunks of at least `minChunkBytes` each. `expected` is the declared
/// count (0: any number, at least one). Returns false when the text is too short to cut, or when the
/// reading is not plain (see the file's comment); `out` is then left empty.
bool readPairsInParallel(std::string_view text, std::size_t firstLine, std::size_t expected,
                         std::size_t parts, std::size_t minChunkBytes, ParallelPairsRead& out);

}  // namespace harley
