#pragma once
/// \file MarkerFile.h
/// The marker sidecar (issue 18): the names and kinds of a domain's boundary curves, in a small text file
/// beside the input or the grid it belongs to (`FILE.markers` beside `FILE`), read automatically when it is
/// there. One line per named curve, `K NAME [KIND]` (K the curve number from 1, the input's order; NAME as
/// markerNameProblem allows; KIND wall, farfield, inlet, outlet, symmetry or any other word), `#` starting a
/// comment; a curve the file does not name keeps its default marker. The HARLEY grid keeps curve numbers
/// (b_bc), so a grid whose markers are not all default is written with this file beside it.

#include <cstddef>
#include <string>
#include <vector>

#include "io/Markers.h"

namespace harley {

/// One named curve: curve (0-based), its marker, and the line or flag it came from (for messages).
struct MarkerAssignment {
  std::size_t curve = 0;
  Marker marker;
  std::size_t line = 0;
};

/// The sidecar of `path`: `path + ".markers"`.
std::string markerSidecarPath(const std::string& path);

/// Reads a sidecar. Throws InputError ("FILE:LINE: what") for a line that is not `K NAME [KIND]`, a curve
/// number below 1, a bad name, or a curve named twice.
std::vector<MarkerAssignment> parseMarkerText(const std::string& text, const std::string& name);
std::vector<MarkerAssignment> readMarkerFile(const std::string& path);

/// Parses one `K:NAME[:KIND]` (the `--marker` flag); nullopt-free: throws std::invalid_argument with the
/// reason.
MarkerAssignment parseMarkerFlag(const std::string& value);

/// Applies assignments to `markers` (one per curve). Throws InputError naming `source` and the assignment's
/// line for a curve the domain does not have.
void applyMarkers(std::vector<Marker>& markers, const std::vector<MarkerAssignment>& assignments,
                  const std::string& source);

/// True when every marker is its curve's default (`curve_K`, kind other, no kind text).
bool allDefaultMarkers(const std::vector<Marker>& markers);

/// The sidecar text for `markers` (every curve, one line each), and writing it atomically.
std::string formatMarkers(const std::vector<Marker>& markers);
void writeMarkerFile(const std::string& path, const std::vector<Marker>& markers);

}  // namespace harley
