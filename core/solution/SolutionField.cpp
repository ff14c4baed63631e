#include "solution/SolutionField.h"

namespace harley {

SolutionField::SolutionField(const Mesh& mesh, std::vector<Conserved>& values, const InputSolution& input,
                             FlowScalar scalar, double gamma)
    : mesh_(mesh), values_(values), input_(input), scalar_(scalar), gamma_(gamma) {
  const std::size_t n = mesh.vertexCount();
  values_.resize(n);
  scalars_.resize(n);
  hint_.assign(n, kNoId);
  segment_.assign(n, {kNoId, kNoId});
  for (VertexId v = 0; v < n; ++v) {
    scalars_[v] = flowScalar(scalar_, values_[v], gamma_);
    hint_[v] = input_.cellOf(v);
  }
}

void SolutionField::reserve(std::size_t vertices) {
  values_.reserve(vertices);
  scalars_.reserve(vertices);
  hint_.reserve(vertices);
  segment_.reserve(vertices);
}

void SolutionField::set(VertexId v, const Conserved& u, TriangleId hint) {
  if (values_.size() <= v) {
    values_.resize(std::size_t(v) + 1);
    scalars_.resize(std::size_t(v) + 1);
    hint_.resize(std::size_t(v) + 1, kNoId);
    segment_.resize(std::size_t(v) + 1, {kNoId, kNoId});
  }
  values_[v] = u;
  scalars_[v] = flowScalar(scalar_, u, gamma_);
  hint_[v] = hint;
}

TriangleId SolutionField::hintNear(VertexId a, VertexId b, VertexId c) const {
  for (VertexId x : {a, b, c})
    if (x < hint_.size() && hint_[x] != kNoId) return hint_[x];
  return kNoId;
}

void SolutionField::onInsertInTriangle(VertexId v, TriangleId, const std::array<VertexId, 3>& corners) {
  TriangleId hint = hintNear(corners[0], corners[1], corners[2]);
  const Conserved u = input_.at(mesh_.point(v), hint);
  set(v, u, hint);
}

void SolutionField::onInsertOnEdge(VertexId v, TriangleId, int, VertexId a, VertexId b, bool constrained) {
  const std::size_t inputVertices = input_.vertexCount();
  if (constrained) {
    // The input segment under a-b: a-b itself when both are input vertices, else the one a new end is on.
    std::array<VertexId, 2> segment{a, b};
    if (a >= inputVertices && a < segment_.size())
      segment = segment_[a];
    else if (b >= inputVertices && b < segment_.size())
      segment = segment_[b];
    if (segment[0] < inputVertices && segment[1] < inputVertices) {
      const Conserved u = input_.alongSegment(segment[0], segment[1], mesh_.point(v));
      set(v, u, hintNear(a, b, kNoId));
      segment_[v] = segment;
      return;
    }
  }
  TriangleId hint = hintNear(a, b, kNoId);
  const Conserved u = input_.at(mesh_.point(v), hint);
  set(v, u, hint);
}

}  // namespace harley
