#pragma once
/// \file Solution.h
/// A flow solution as the solution file holds it (shared/guides/formats.md section 3): the freestream
/// header and the conserved variables at every grid vertex, in grid vertex order.

#include <vector>

namespace harley {

/// The four conserved variables at one vertex, U = (rho, rho u, rho v, E): what a solution file holds per
/// point. The physics of them (pressure, Mach number, ...) is solution/FlowState.h's.
struct Conserved {
  double rho = 1.0;   ///< density
  double rhoU = 0.0;  ///< x momentum per unit volume
  double rhoV = 0.0;  ///< y momentum per unit volume
  double E = 1.0;     ///< total energy per unit volume

  friend bool operator==(const Conserved&, const Conserved&) = default;
};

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
