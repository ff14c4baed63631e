#pragma once
/// \file PointFile.h
/// The point / curve input file (`-i`), shared/guides/formats.md section 1.

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/Point.h"

namespace harley {

/// One boundary curve as read: its points in file order (closed implicitly; a repeated first point at the end
/// has been dropped), and for each point the file line it came from, for messages.
struct InputCurve {
  std::vector<Point2> points;
  std::vector<std::size_t> lines;
};

struct PointInput {
  std::string fileName;  ///< as given to the reader, for messages
  /// The boundary curves in file order; the LAST one is the outer boundary. Empty for a bare point cloud.
  std::vector<InputCurve> curves;
  /// Interior points (for a point cloud, the cloud itself) and the line of each.
  std::vector<Point2> interior;
  std::vector<std::size_t> interiorLines;
  /// How many curves had their closing repeated point dropped.
  std::size_t droppedClosingPoints = 0;
};

/// Reads a point/curve file. Throws InputError ("FILE:LINE: what") on any malformed content: a missing or
/// negative count, a count the file is too short to hold, a non-number, an odd number of coordinates, a NaN
/// or infinite coordinate, data after the declared points. Never allocates from an unchecked count.
PointInput readPointFile(const std::string& path);
/// The same from text already in memory; `name` is used in messages.
PointInput parsePointText(const std::string& text, const std::string& name);

/// Writes `input` in the format the reader accepts (17 significant digits, so the round trip is exact),
/// atomically (temporary file, then rename). Throws OutputError.
void writePointFile(const std::string& path, const PointInput& input);

}  // namespace harley
