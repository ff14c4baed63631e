#pragma once
/// \file InputSolution.h
/// The solver's solution as it was handed in: piecewise linear on the input grid's cells. A point is found
/// in the input grid (the one walk of triangulate/Locate.h from a hint through a copy of the input mesh)
/// and U interpolated barycentrically in the cell that contains it; a point on a boundary curve interpolates
/// along the input segment it replaces. Points outside every input cell (a split point on a curve's spline
/// bulging beyond the input polygon, a circumcentre there) take the value at the nearest point of the nearest
/// input cell among those round the outside triangle they lie in.

#include <span>
#include <vector>

#include "mesh/Mesh.h"
#include "solution/FlowState.h"

namespace harley {

class InputSolution {
 public:
  /// Copies the input mesh (a full triangulation with outside triangles, as domainFromGrid makes) and U per
  /// its vertex ids.
  InputSolution(const Mesh& inputMesh, std::span<const Conserved> values);

  /// U at p. `hint` is an input triangle to start the walk from (kNoId: anywhere); it is set to the cell
  /// found, a good start for a nearby point.
  Conserved at(const Point2& p, TriangleId& hint) const;
  /// U at p interpolated along the input segment from input vertex a to input vertex b (p projected on it).
  Conserved alongSegment(VertexId a, VertexId b, const Point2& p) const;
  /// Any input cell with corner v (for hints), or kNoId.
  TriangleId cellOf(VertexId v) const;
  const Mesh& mesh() const { return mesh_; }
  std::size_t vertexCount() const { return values_.size(); }

 private:
  TriangleId locate(const Point2& p, TriangleId start) const;
  TriangleId nearestCell(const Point2& p, TriangleId from) const;
  Conserved inCell(TriangleId c, const Point2& p) const;

  Mesh mesh_;
  std::vector<Conserved> values_;
  std::vector<TriangleId> cellOfVertex_;
};

}  // namespace harley
