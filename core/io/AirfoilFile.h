#pragma once
/// \file AirfoilFile.h
/// Airfoil coordinate files as they are found in the wild (`harley -i FILE.dat`, issue 18), told apart by
/// their content:
///  - Selig: an optional name line, then `x y` from the trailing edge over the upper surface to the leading
///    edge and back along the lower surface;
///  - Lednicer: a name line, a counts line (upper and lower point counts, often written `61. 61.`), then the
///    upper and the lower surface, each from the leading edge to the trailing edge, usually with a blank line
///    between;
///  - the same two surfaces without the counts line (the first point is at the leading edge, not the
///    trailing edge; the surfaces split at the blank line between them, or else where x falls back).
/// The element becomes one closed curve in Selig order: consecutive equal points (a leading edge given in
/// both surfaces) merged, a closing point equal to the first dropped. An open or blunt trailing edge (last
/// point not the first) is closed by the curve's closing segment, its two corners kept.

#include <cstddef>
#include <string>

#include "io/PointFile.h"

namespace harley {

enum class AirfoilLayout { Selig, Lednicer, TwoSurfaces };

/// "Selig", "Lednicer", "two surfaces".
const char* airfoilLayoutName(AirfoilLayout layout);

struct AirfoilElement {
  std::string fileName;  ///< as given to the reader, for messages
  std::string name;      ///< the name line (trimmed), empty when the file has none
  AirfoilLayout layout = AirfoilLayout::Selig;
  /// The element's points, trailing edge - upper surface - leading edge - lower surface, each with its line.
  InputCurve curve;
  /// Points merged into the one before (equal coordinates), the dropped closing point included.
  std::size_t mergedPoints = 0;
  /// True when the file's first and last points differ: the closing segment is a blunt trailing edge.
  bool openTrailingEdge = false;
};

/// Reads an airfoil file. Throws InputError ("FILE:LINE: what") for a line that is not two numbers after
/// the name line, a coordinate that is NaN, infinite or outside the decidable range, a counts line the
/// points do not match, or fewer than three distinct points. (Whether the element is a simple polygon is
/// checked with the other curves, pipeline/AirfoilInput.h.)
AirfoilElement readAirfoilFile(const std::string& path);
/// Whether a file begins as a HARLEY point/curve file does: its first line that is not blank or a `!`
/// comment holds one whole number (ncurves) and nothing else. No airfoil file begins so (a name line has
/// words, a coordinate line two numbers), so `harley -i FILE.dat` tells the two apart by this. Reads only
/// the file's first 4 KB; false for a file that cannot be read (the real reader then says why).
bool startsAsPointFile(const std::string& path);
/// The same from text in memory; `name` is used in messages.
AirfoilElement parseAirfoilText(const std::string& text, const std::string& name);

}  // namespace harley
