#include "refine/Smoothing.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/Predicates.h"
#include "mesh/Connectivity.h"
#include "util/Errors.h"

namespace harley {

namespace {

// Vertices that never move: hull vertices (keep the convex hull and so the ghost layout and the total
// area), end vertices of constrained edges (keep the boundary curves), corners of outside triangles (an
// outside triangle is not a cell, so nothing may reshape the hole or the concavity it fills). A vertex that
// is in no triangle has no neighbours and stays too.
std::vector<char> fixedVertices(const Mesh& mesh) {
  std::vector<char> fixed(mesh.vertexCount(), 0);
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
    const Triangle& T = mesh.triangle(t);
    const bool ghost = T.hasInfinite();
    const bool outside = !ghost && mesh.isOutside(t);
    for (int k = 0; k < 3; ++k) {
      const VertexId x = T.v[k];
      if (x == kInfiniteVertex) continue;
      // Corner k is an end of the edges opposite k+1 and k+2.
      if (ghost || outside || mesh.isConstrained(t, next3(k)) || mesh.isConstrained(t, prev3(k)))
        fixed[x] = 1;
    }
  }
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.vertexTriangle(v) == kNoId) fixed[v] = 1;
  return fixed;
}

// The neighbours of an interior vertex v, counter-clockwise: in T = (v, a, b) (v at corner k) the next
// triangle counter-clockwise round v is the one across v-b, n[k+1]. Each triangle contributes its a, so the
// incident triangles are exactly (v, ring[i], ring[i+1]) cyclically.
void collectRing(const Mesh& mesh, VertexId v, std::vector<VertexId>& ring) {
  ring.clear();
  forEachTriangleAround(mesh, v, [&](TriangleId t, int k) {
    assert(!mesh.triangle(t).hasInfinite());
    ring.push_back(mesh.triangle(t).v[next3(k)]);
  });
}

// Cancellation is polled this often within a sweep, so that a sweep over millions of vertices still answers
// Cancel promptly (the same stride as ProgressTicker's default).
constexpr std::size_t kCancelStride = 1u << 14;

}  // namespace

bool isSmoothable(const Mesh& mesh, VertexId v) {
  if (mesh.vertexTriangle(v) == kNoId) return false;
  bool free = true;
  forEachTriangleAround(mesh, v, [&](TriangleId t, int k) {
    // Corner k is an end of the edges opposite k+1 and k+2.
    free = free && !mesh.triangle(t).hasInfinite() && !mesh.isOutside(t) &&
           !mesh.isConstrained(t, next3(k)) && !mesh.isConstrained(t, prev3(k));
  });
  return free;
}

std::vector<VertexId> smoothableVertices(const Mesh& mesh, const std::function<bool(VertexId)>& filter) {
  std::vector<VertexId> movable;
  if (!filter) {
    // Every vertex: one pass over the triangles is cheaper than a walk round each vertex.
    const std::vector<char> fixed = fixedVertices(mesh);
    for (VertexId v = 0; v < mesh.vertexCount(); ++v)
      if (!fixed[v]) movable.push_back(v);
    return movable;
  }
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (filter(v) && isSmoothable(mesh, v)) movable.push_back(v);
  return movable;
}

void SmoothingOptions::validate() const {
  if (!(coefficient >= 0.0 && coefficient <= 1.0))  // also refuses NaN
    throw ImpossibleRequest("smoothing coefficient must be in [0, 1], got " + std::to_string(coefficient));
  if (iterations < 0)
    throw ImpossibleRequest("smoothing iterations must not be negative, got " + std::to_string(iterations));
}

SmoothingReport smoothMesh(Mesh& mesh, const SmoothingOptions& options) {
  options.validate();
  if (options.iterations == 0) return {};
  return smoothVertices(mesh, smoothableVertices(mesh), options);
}

SmoothingReport smoothVertices(Mesh& mesh, std::span<const VertexId> movable, const SmoothingOptions& options,
                               std::string_view stage, const SmoothingMoveHook& onMove,
                               const SmoothingRule& rule) {
  const double c = options.coefficient;
  SmoothingReport report;
  // Gauss-Seidel: each vertex moves in place, in vertex order, so later vertices of the same sweep average
  // positions already moved. This is also what makes the orientation check exact: it is made against the
  // mesh as it is at that moment, so every single accepted move leaves a valid mesh (with Jacobi the checks
  // would be against old neighbour positions, and simultaneous moves of two neighbours could still fold a
  // cell). Vertices are numbered in insertion (Hilbert) order, which keeps the sweep cache-friendly.
  ProgressTicker ticker(options.observer, stage, static_cast<std::size_t>(std::max(options.iterations, 0)),
                        1);
  std::vector<VertexId> ring;
  for (int it = 0; it < options.iterations; ++it) {
    for (std::size_t i = 0; i < movable.size(); ++i) {
      if (options.observer && i > 0 && i % kCancelStride == 0 && options.observer->cancelRequested())
        throw OperationCancelled();
      const VertexId v = movable[i];
      collectRing(mesh, v, ring);
      Point2 avg;
      if (rule.target) {
        avg = rule.target(v, ring);
      } else {
        double sx = 0.0, sy = 0.0;
        for (VertexId w : ring) {
          sx += mesh.point(w).x;
          sy += mesh.point(w).y;
        }
        const double m = static_cast<double>(ring.size());
        avg = {sx / m, sy / m};
      }
      const Point2 p = mesh.point(v);
      const Point2 q = c == 1.0 ? avg : Point2{p.x + c * (avg.x - p.x), p.y + c * (avg.y - p.y)};
      if (q == p) continue;  // nothing to do (always so for c = 0): not a move, and the bits stay as they are
      bool positive = true;
      for (std::size_t k = 0; k < ring.size() && positive; ++k)
        positive = orient2d(q, mesh.point(ring[k]), mesh.point(ring[k + 1 == ring.size() ? 0 : k + 1])) > 0;
      if (!positive || (rule.accept && !rule.accept(v, q, ring))) {
        ++report.refused;
        continue;
      }
      if (onMove) onMove(v, q, ring);
      mesh.setPoint(v, q);
      ++report.moved;
    }
    report.iterations = it + 1;
    ticker.tick(static_cast<std::size_t>(it + 1));
  }
  return report;
}

}  // namespace harley
