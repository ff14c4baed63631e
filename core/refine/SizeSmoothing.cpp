#include "refine/SizeSmoothing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "mesh/Connectivity.h"
#include "refine/Smoothing.h"
#include "triangulate/Inserter.h"

namespace harley {

namespace {

// A move of less than this, in the field's metric (a fraction of h), leaves a vertex settled.
constexpr double kSettledMove = 0.01;

// sin^2 of the smallest angle of triangle (a, b, c): the angle opposite the shortest side, whose sine is
// twice the area over the product of the two longer sides. No trigonometry: this is asked twice per move.
double smallestAngleSine2(const Point2& a, const Point2& b, const Point2& c) {
  const double abx = b.x - a.x, aby = b.y - a.y, acx = c.x - a.x, acy = c.y - a.y;
  const double bcx = c.x - b.x, bcy = c.y - b.y;
  const double ab = abx * abx + aby * aby, ac = acx * acx + acy * acy, bc = bcx * bcx + bcy * bcy;
  const double cross = abx * acy - aby * acx;
  const double shortest = std::min({ab, ac, bc});
  const double longerProduct = shortest == ab ? ac * bc : shortest == ac ? ab * bc : ab * ac;
  return longerProduct > 0.0 ? cross * cross / longerProduct : 0.0;
}

// The smallest of it over the cells (p, ring[k], ring[k+1]) round a vertex put at p.
double fanSmallestAngleSine2(const Mesh& mesh, const Point2& p, std::span<const VertexId> ring) {
  double smallest = 1.0;
  for (std::size_t k = 0; k < ring.size(); ++k)
    smallest = std::min(smallest, smallestAngleSine2(p, mesh.point(ring[k]),
                                                     mesh.point(ring[k + 1 == ring.size() ? 0 : k + 1])));
  return smallest;
}

// The springs' target for v: the average over its neighbours w of the point at kSpringRestLength from w
// toward v, the length taken in the field's metric at the edge's midpoint; over-relaxed, the step from v
// to that average taken kSizeSmoothingOverRelaxation times.
Point2 springTarget(const Mesh& mesh, const SizeField& field, VertexId v, std::span<const VertexId> ring) {
  const Point2 p = mesh.point(v);
  double sx = 0.0, sy = 0.0;
  for (VertexId w : ring) {
    const Point2 q = mesh.point(w);
    const double dx = p.x - q.x, dy = p.y - q.y;
    const double inMetric = field.metricAt({0.5 * (p.x + q.x), 0.5 * (p.y + q.y)}).length(dx, dy);
    const double s = inMetric > 0.0 ? kSpringRestLength / inMetric : 1.0;
    sx += q.x + s * dx;
    sy += q.y + s * dy;
  }
  const double n = static_cast<double>(ring.size());
  const double w = kSizeSmoothingOverRelaxation;
  return {p.x + w * (sx / n - p.x), p.y + w * (sy / n - p.y)};
}

// Each edge once of the cells with a moved corner, but constrained ones: what the moves may have left short
// of the criterion. One pass over the cells: cheaper than turning round every moved vertex, and no edge is
// examined twice.
std::vector<std::pair<TriangleId, int>> edgesOfMovedCells(const Mesh& mesh, const std::vector<char>& moved) {
  std::vector<std::pair<TriangleId, int>> edges;
  const auto touched = [&](TriangleId t) {
    const Triangle& T = mesh.triangle(t);
    return moved[T.v[0]] || moved[T.v[1]] || moved[T.v[2]];
  };
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    if (!mesh.isCell(t) || !touched(t)) continue;
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = mesh.triangle(t).n[i];
      if (mesh.isConstrained(t, i) || !mesh.isCell(u)) continue;
      if (u < t && touched(u)) continue;  // the edge is u's
      edges.push_back({t, i});
    }
  }
  return edges;
}

}  // namespace

SizeSmoothingReport smoothToSize(Mesh& mesh, const SizeField& field, const SizeSmoothingOptions& options) {
  SizeSmoothingReport report;
  if (options.sweeps <= 0) return report;
  // Decided once: swaps never make a fixed vertex free or a free one fixed (constrained edges never swap).
  const std::vector<VertexId> movable = smoothableVertices(mesh);
  const double keep = std::sin(options.keepAngle * std::numbers::pi / 180.0);
  const double keepSine2 = keep * keep;
  SmoothingRule rule;
  rule.target = [&](VertexId v, std::span<const VertexId> ring) {
    return springTarget(mesh, field, v, ring);
  };
  rule.accept = [&](VertexId v, const Point2& to, std::span<const VertexId> ring) {
    const double after = fanSmallestAngleSine2(mesh, to, ring);
    return after >= keepSine2 || after >= fanSmallestAngleSine2(mesh, mesh.point(v), ring);
  };
  SmoothingOptions sweep;
  sweep.coefficient = 1.0;
  sweep.iterations = 1;
  sweep.observer = options.observer;
  // A vertex is swept again only while it or a neighbour still moves by more than kSettledMove of its size:
  // the later sweeps move few vertices, and the far more that have settled cost nothing.
  std::vector<char> moved(mesh.vertexCount(), 0), active(mesh.vertexCount(), 1);
  std::vector<VertexId> sweepSet = movable;
  const SmoothingMoveHook noteMove = [&](VertexId v, const Point2& to, std::span<const VertexId> ring) {
    moved[v] = 1;
    const Point2 p = mesh.point(v);
    const double step = field.metricAt(p).length(to.x - p.x, to.y - p.y);
    if (step > kSettledMove) {
      active[v] = 1;
      for (VertexId w : ring) active[w] = 1;
    }
  };
  Inserter inserter(mesh, options.criterion);
  for (int k = 0; k < options.sweeps && !sweepSet.empty(); ++k) {
    std::fill(moved.begin(), moved.end(), 0);
    std::fill(active.begin(), active.end(), 0);
    const SmoothingReport r =
        smoothVertices(mesh, sweepSet, sweep, "Smoothing to the size field", noteMove, rule);
    report.moved += r.moved;
    report.refused += r.refused;
    inserter.optimiseEdges(edgesOfMovedCells(mesh, moved));
    report.sweeps = k + 1;
    sweepSet.clear();
    for (VertexId v : movable)
      if (active[v]) sweepSet.push_back(v);
  }
  return report;
}

}  // namespace harley
