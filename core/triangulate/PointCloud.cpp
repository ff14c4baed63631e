#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/Predicates.h"
#include "triangulate/Inserter.h"
#include "triangulate/ParallelDelaunay.h"
#include "triangulate/SpatialSort.h"
#include "triangulate/Triangulation.h"
#include "util/Errors.h"
#include "util/Parallel.h"

namespace harley {

namespace {

std::vector<std::uint32_t> insertionOrder(std::span<const Point2> points, InsertionOrder order) {
  if (order == InsertionOrder::Spatial) return brioOrder(points);
  std::vector<std::uint32_t> identity(points.size());
  std::iota(identity.begin(), identity.end(), 0u);
  return identity;
}

// Positions (in `order`) of the first three points that span a triangle: the first point, the first one
// different from it, and the first one off their line. Throws when there is none.
std::array<std::size_t, 3> firstTriangle(std::span<const Point2> points,
                                         const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  const Point2& p0 = points[order[0]];
  std::size_t k1 = 1;
  while (k1 < n && points[order[k1]] == p0) ++k1;
  if (k1 == n)
    throw GeometryError("cannot triangulate: all " + std::to_string(n) + " points are the same point");
  const Point2& p1 = points[order[k1]];
  std::size_t k2 = k1 + 1;
  while (k2 < n && orient2d(p0, p1, points[order[k2]]) == 0) ++k2;
  if (k2 == n)
    throw GeometryError("cannot triangulate: all " + std::to_string(n) + " points lie on one straight line");
  return {0, k1, k2};
}

// The one insertion loop over every point, in the chosen order. `release`, when given, holds the points
// `points` views and is emptied once they are copied in insertion order, before the mesh's arrays are
// reserved, so that those reuse their memory.
PointCloudTriangulation triangulateInOrder(std::span<const Point2> points, std::vector<Point2>* release,
                                           const TriangulationOptions& options) {
  const std::size_t n = points.size();
  const std::vector<std::uint32_t> order = insertionOrder(points, options.order);
  const auto first = firstTriangle(points, order);

  // Gathering the points in insertion order first turns the insertion loop's reads into a sequential scan;
  // the gather's own reads are independent of each other, so the memory system overlaps their misses.
  std::vector<Point2> ordered(n);
  for (std::size_t k = 0; k < n; ++k) ordered[k] = points[order[k]];
  if (release != nullptr) {
    std::vector<Point2>().swap(*release);  // (`*release = {}` would only clear it, keeping its memory)
    points = {};
  }

  PointCloudTriangulation result;
  result.vertexOfInput.assign(n, kNoId);
  Mesh& mesh = result.mesh;
  const std::size_t room = std::max(n, options.reserveVertices);
  mesh.reserve(room, 2 * room + 16);
  for (std::size_t k : first) result.vertexOfInput[order[k]] = mesh.addVertex(ordered[k]);
  TriangleId hint = Inserter::makeFirstTriangle(mesh, 0, 1, 2);

  Inserter inserter(mesh, options.criterion);
  ProgressTicker ticker(options.observer, "Inserting points", n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t index = order[k];
    // The first triangle's corners are already in. Compared by position: reading vertexOfInput here would
    // be a cache miss per point (the input index is in random order), 14% of the whole run.
    if (k == first[0] || k == first[1] || k == first[2]) continue;
    const Inserter::Result r = inserter.insert(ordered[k], hint);
    result.vertexOfInput[index] = r.vertex;
    result.duplicateCount += r.duplicate ? 1 : 0;
    hint = r.triangle;
    ticker.tick(k);
  }
  ticker.finish();
  return result;
}

// Refuses what no triangulation can be made of: too many points for the ids, a coordinate that is not a
// finite number, fewer than three points.
void checkCloud(std::span<const Point2> points) {
  const std::size_t n = points.size();
  if (n >= kInfiniteVertex) throw GeometryError("too many points for 32-bit vertex ids");
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y))
      throw GeometryError("point " + std::to_string(k + 1) + " has a coordinate that is not a finite number");
  }
  if (n < 3) throw GeometryError("cannot triangulate fewer than 3 points (got " + std::to_string(n) + ")");
}

// Both forms: `owned`, when given, holds the points and may be emptied (triangulateInOrder,
// triangulateInHalves say when).
PointCloudTriangulation triangulate(std::span<const Point2> points, std::vector<Point2>* owned,
                                    const TriangulationOptions& options) {
  checkCloud(points);
  const unsigned threads = options.threads != 0 ? options.threads : threadCount();
  if (threads < 2 || options.criterion != SwapCriterion::MaxMin || options.order != InsertionOrder::Spatial ||
      points.size() < options.parallelFromPoints)
    return triangulateInOrder(points, owned, options);
  if (std::optional<PointCloudTriangulation> halves = triangulateInHalves(points, owned, options))
    return std::move(*halves);
  // The halves gave up; an owned input they had freed is whole again in `owned`.
  if (owned != nullptr) points = *owned;
  PointCloudTriangulation inOrder = triangulateInOrder(points, owned, options);
  inOrder.path = TriangulationPath::FellBack;
  return inOrder;
}

}  // namespace

PointCloudTriangulation triangulatePointCloud(std::span<const Point2> points,
                                              const TriangulationOptions& options) {
  return triangulate(points, nullptr, options);
}

PointCloudTriangulation triangulatePointCloud(std::vector<Point2>&& points,
                                              const TriangulationOptions& options) {
  return triangulate(points, &points, options);
}

}  // namespace harley
