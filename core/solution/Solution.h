#pragma once
/// \file Solution.h
/// A flow solution as the solution file holds it (shared/guides/formats.md section 3): the freestream
/// header and the conserved variables at every grid vertex, in grid vertex order.

#include <vector>

#include "solution/FlowState.h"

namespace harley {

/// How a solution file is (or is to be) encoded.
struct SolutionEncoding {
  enum class Kind {
    Binary,  ///< Fortran unformatted sequential records, each framed by 4-byte length markers
    Ascii,   ///< the same records as whitespace-separated text, no markers
  };
  Kind kind = Kind::Binary;
  int realBytes = 8;       ///< 8 (REAL*8) or 4 (REAL*4); binary only
  bool bigEndian = false;  ///< byte order of markers, integers and reals; binary only

  friend bool operator==(const SolutionEncoding&, const SolutionEncoding&) = default;
};

struct Solution {
  double fsmach = 0.0;  ///< freestream Mach number
  double alpha = 0.0;   ///< angle of attack
  double re = 0.0;      ///< Reynolds number
  double time = 0.0;
  /// U at each grid vertex, in grid order (values.size() is the file's n_points).
  std::vector<Conserved> values;
  /// The encoding the file was read in: writers keep it unless asked otherwise.
  SolutionEncoding encoding;
};

}  // namespace harley
