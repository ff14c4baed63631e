#include "solution/InputSolution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "triangulate/Locate.h"

namespace harley {

namespace {

Conserved combine(double wa, const Conserved& a, double wb, const Conserved& b, double wc,
                  const Conserved& c) {
  return {wa * a.rho + wb * b.rho + wc * c.rho, wa * a.rhoU + wb * b.rhoU + wc * c.rhoU,
          wa * a.rhoV + wb * b.rhoV + wc * c.rhoV, wa * a.E + wb * b.E + wc * c.E};
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The point of segment a-b nearest to p, and its squared distance.
Point2 nearestOnSegment(const Point2& a, const Point2& b, const Point2& p, double& distance2) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double s = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  const Point2 q{a.x + s * dx, a.y + s * dy};
  distance2 = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
  return q;
}

}  // namespace

InputSolution::InputSolution(const Mesh& inputMesh, std::span<const Conserved> values)
    : mesh_(inputMesh), values_(values.begin(), values.end()) {
  if (values_.size() != mesh_.vertexCount())
    throw std::invalid_argument("the solution has " + std::to_string(values_.size()) + " values for " +
                                std::to_string(mesh_.vertexCount()) + " vertices");
  cellOfVertex_.assign(mesh_.vertexCount(), kNoId);
  for (TriangleId t = 0; t < mesh_.triangleSlotCount(); ++t) {
    if (!mesh_.isCell(t)) continue;
    for (VertexId v : mesh_.triangle(t).v)
      if (cellOfVertex_[v] == kNoId) cellOfVertex_[v] = t;
  }
}

TriangleId InputSolution::cellOf(VertexId v) const {
  return v < cellOfVertex_.size() ? cellOfVertex_[v] : kNoId;
}

// The one walk (triangulate/Locate.h) through the input mesh, its sequence seeded by p, so that where p is
// found depends on p and the hint alone. Ends in the triangle holding p (on its boundary, perhaps), or at a
// ghost when p is beyond the hull; kNoId when the input has no cell to start from.
TriangleId InputSolution::locate(const Point2& p, TriangleId start) const {
  if (start == kNoId || start >= mesh_.triangleSlotCount()) {
    // From any cell: the first vertices are often the box round a domain's curves, in no cell, and without a
    // start the nearest-cell search by edge distance could take a neighbour of the cell holding p.
    start = kNoId;
    for (std::size_t v = 0; v < cellOfVertex_.size() && start == kNoId; ++v) start = cellOfVertex_[v];
  }
  if (start == kNoId || mesh_.triangleSlotCount() == 0) return kNoId;
  WalkRandom random = WalkRandom::seededBy(p);
  return harley::locate(mesh_, p, start, random).triangle;
}

// The input cell nearest to p, for a p in no input cell (beyond the input polygon, where a split point on a
// curve's spline bulges): searched among the triangles round the one the walk ended in, then everywhere.
TriangleId InputSolution::nearestCell(const Point2& p, TriangleId from) const {
  const auto distance2 = [&](TriangleId c) {
    const Triangle& C = mesh_.triangle(c);
    const Point2 &a = mesh_.point(C.v[0]), &b = mesh_.point(C.v[1]), &d = mesh_.point(C.v[2]);
    double best = std::numeric_limits<double>::infinity(), dist2 = 0.0;
    const Point2* ends[3][2] = {{&a, &b}, {&b, &d}, {&d, &a}};
    for (const auto& e : ends) {
      nearestOnSegment(*e[0], *e[1], p, dist2);
      best = std::min(best, dist2);
    }
    return best;
  };
  TriangleId best = kNoId;
  double bestDistance = std::numeric_limits<double>::infinity();
  if (from != kNoId) {
    // Breadth first over some dozens of triangles round `from`: a point just beyond the input polygon lies in
    // an outside triangle on the boundary, next to the cells nearest to it.
    std::vector<TriangleId> queue{from};
    for (std::size_t head = 0; head < queue.size() && queue.size() < 64; ++head) {
      const Triangle& T = mesh_.triangle(queue[head]);
      if (mesh_.isCell(queue[head])) {
        const double d = distance2(queue[head]);
        if (d < bestDistance) bestDistance = d, best = queue[head];
      }
      for (TriangleId u : T.n)
        if (u != kNoId && std::find(queue.begin(), queue.end(), u) == queue.end()) queue.push_back(u);
    }
    if (best != kNoId) return best;
  }
  for (TriangleId c = 0; c < mesh_.triangleSlotCount(); ++c) {
    if (!mesh_.isCell(c)) continue;
    const double d = distance2(c);
    if (d < bestDistance) bestDistance = d, best = c;
  }
  return best;
}

Conserved InputSolution::inCell(TriangleId c, const Point2& p) const {
  const Triangle& C = mesh_.triangle(c);
  const Point2 &a = mesh_.point(C.v[0]), &b = mesh_.point(C.v[1]), &d = mesh_.point(C.v[2]);
  Point2 q = p;
  double wa = cross(p, b, d), wb = cross(p, d, a), wc = cross(p, a, b);
  if (wa < 0.0 || wb < 0.0 || wc < 0.0) {
    // Outside the cell (p beyond the input grid, or rounding on its edge): the cell's point nearest to p.
    double best = std::numeric_limits<double>::infinity(), dist2 = 0.0;
    const Point2* ends[3][2] = {{&a, &b}, {&b, &d}, {&d, &a}};
    for (const auto& e : ends) {
      const Point2 r = nearestOnSegment(*e[0], *e[1], p, dist2);
      if (dist2 < best) best = dist2, q = r;
    }
    wa = std::max(0.0, cross(q, b, d));
    wb = std::max(0.0, cross(q, d, a));
    wc = std::max(0.0, cross(q, a, b));
  }
  const double sum = wa + wb + wc;
  if (!(sum > 0.0)) return values_[C.v[0]];
  return combine(wa / sum, values_[C.v[0]], wb / sum, values_[C.v[1]], wc / sum, values_[C.v[2]]);
}

Conserved InputSolution::at(const Point2& p, TriangleId& hint) const {
  TriangleId t = locate(p, hint);
  if (t == kNoId || !mesh_.isCell(t)) t = nearestCell(p, t);
  if (t == kNoId) return values_.empty() ? Conserved{} : values_[0];
  hint = t;
  return inCell(t, p);
}

Conserved InputSolution::alongSegment(VertexId a, VertexId b, const Point2& p) const {
  const Point2 &pa = mesh_.point(a), &pb = mesh_.point(b);
  const double dx = pb.x - pa.x, dy = pb.y - pa.y;
  const double len2 = dx * dx + dy * dy;
  const double s = len2 > 0.0 ? std::clamp(((p.x - pa.x) * dx + (p.y - pa.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return combine(1.0 - s, values_[a], s, values_[b], 0.0, values_[b]);
}

}  // namespace harley
