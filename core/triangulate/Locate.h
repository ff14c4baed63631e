#pragma once
/// \file Locate.h
/// Point location in a Mesh: where a point lies relative to the triangulation (in a triangle, on an edge, on
/// a vertex, beyond the hull), decided by exact orientation tests.

#include "mesh/Mesh.h"

namespace harley {

/// Where a point lies relative to the triangulation.
struct Location {
  enum class Kind {
    InTriangle,  ///< strictly inside real triangle `triangle`
    OnEdge,      ///< in the relative interior of the edge opposite corner `index` of real triangle `triangle`
    OnVertex,    ///< equal to corner `index` of `triangle`
    Outside,     ///< strictly outside the hull, beyond the real edge of ghost triangle `triangle`
  };
  Kind kind = Kind::InTriangle;
  TriangleId triangle = kNoId;
  int index = -1;
};

/// Where a point lies relative to real triangle t, given the exact orientations o[k] of the point against
/// t's three edges (o[k] for the edge opposite corner k), all known to be >= 0: inside (no zero), on the edge
/// whose orientation is zero (one zero), or on the corner the two zero edges share (two zeros). The one
/// classification of every walk (the insertion walk, refinement's straight walk).
inline Location classify(TriangleId t, const int o[3]) {
  const int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
  if (zeros == 0) return {Location::Kind::InTriangle, t, -1};
  if (zeros == 1) return {Location::Kind::OnEdge, t, o[0] == 0 ? 0 : o[1] == 0 ? 1 : 2};
  // On two edge lines: p is the corner those two edges share.
  return {Location::Kind::OnVertex, t, o[0] != 0 ? 0 : o[1] != 0 ? 1 : 2};
}

}  // namespace harley
