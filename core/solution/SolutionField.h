#pragma once
/// \file SolutionField.h
/// The flow solution following a mesh as it is refined: an insertion observer that gives every new vertex
/// its U, interpolated in the input grid (InputSolution), before the mesh is split for it; and keeps the
/// scalar the refinement measure reads per vertex. Vertices on a boundary segment interpolate along the
/// input segment they lie on (so boundary values never mix the two sides of a thin body); all others in the
/// input cell that holds them. U at a vertex depends only on where it is, not on when or how it came.

#include <array>
#include <vector>

#include "solution/FlowState.h"
#include "solution/InputSolution.h"
#include "triangulate/InsertionObserver.h"

namespace harley {

class SolutionField final : public InsertionObserver {
 public:
  /// `values` holds U per vertex of `mesh` (vertex ids below input.vertexCount() are the input's) and grows
  /// with it; `scalar` is the one the measure reads (scalars()).
  SolutionField(const Mesh& mesh, std::vector<Conserved>& values, const InputSolution& input,
                FlowScalar scalar, double gamma);

  const std::vector<double>& scalars() const { return scalars_; }
  /// Makes room for this many vertices in all, so a refinement that knows its limit grows no array.
  void reserve(std::size_t vertices);

  void onInsertInTriangle(VertexId v, TriangleId t, const std::array<VertexId, 3>& corners) override;
  void onInsertOnEdge(VertexId v, TriangleId t, int i, VertexId a, VertexId b, bool constrained) override;

 private:
  void set(VertexId v, const Conserved& u, TriangleId hint);
  TriangleId hintNear(VertexId a, VertexId b, VertexId c) const;

  const Mesh& mesh_;
  std::vector<Conserved>& values_;
  const InputSolution& input_;
  FlowScalar scalar_;
  double gamma_;
  std::vector<double> scalars_;
  std::vector<TriangleId> hint_;                  // per vertex: an input cell at or near it
  std::vector<std::array<VertexId, 2>> segment_;  // per vertex on a boundary: the input segment it is on
};

}  // namespace harley
