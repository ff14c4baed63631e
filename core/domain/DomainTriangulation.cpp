#include "domain/DomainTriangulation.h"

#include <algorithm>
#include <deque>
#include <numeric>
#include <string>

#include "geometry/Predicates.h"
#include "mesh/Connectivity.h"
#include "triangulate/Inserter.h"
#include "triangulate/SpatialSort.h"
#include "util/Errors.h"

namespace harley {

std::vector<std::vector<VertexId>> curveVertices(const std::vector<DomainCurve>& curves) {
  std::vector<std::vector<VertexId>> lists;
  lists.reserve(curves.size());
  for (const DomainCurve& c : curves) lists.push_back(c.vertices);
  return lists;
}

std::vector<DomainCurve> domainCurves(const std::vector<std::vector<VertexId>>& curves) {
  std::vector<DomainCurve> out;
  out.reserve(curves.size());
  for (const std::vector<VertexId>& c : curves) out.push_back({c});
  return out;
}

namespace {

using VertexPair = std::pair<VertexId, VertexId>;

std::string pointName(const Mesh& mesh, VertexId v) {
  return "(" + std::to_string(mesh.point(v).x) + ", " + std::to_string(mesh.point(v).y) + ")";
}

// The edges the open segment a-b crosses, in order from a, as vertex pairs (the triangles change as they
// are swapped, the vertices do not). Throws when a vertex lies on the segment.
std::vector<VertexPair> crossedEdges(const Mesh& mesh, VertexId a, VertexId b) {
  const Point2 &pa = mesh.point(a), &pb = mesh.point(b);
  const auto onSegment = [&](VertexId v) {
    throw GeometryError("the boundary segment from " + pointName(mesh, a) + " to " + pointName(mesh, b) +
                        " passes through the vertex " + pointName(mesh, v));
  };
  // The triangle round a that the segment enters: b strictly between the rays a->v1 and a->v2.
  const TriangleId start = mesh.vertexTriangle(a);
  TriangleId t = start;
  VertexId right = kNoId, left = kNoId;
  TriangleId across = kNoId;
  do {
    const Triangle& T = mesh.triangle(t);
    const int k = T.indexOf(a);
    const VertexId v1 = T.v[next3(k)], v2 = T.v[prev3(k)];
    if (!T.hasInfinite()) {
      const int o1 = orient2d(pa, mesh.point(v1), pb), o2 = orient2d(pa, mesh.point(v2), pb);
      if (o1 == 0 && v1 != b &&
          (mesh.point(v1).x - pa.x) * (pb.x - pa.x) + (mesh.point(v1).y - pa.y) * (pb.y - pa.y) > 0)
        onSegment(v1);  // collinear and on b's side of a: inside the segment, since a-b is not an edge
      if (o1 > 0 && o2 < 0) {
        right = v1;
        left = v2;
        across = T.n[k];
        break;
      }
    }
    t = T.n[next3(k)];
  } while (t != start);
  if (across == kNoId)
    throw GeometryError("the boundary segment from " + pointName(mesh, a) + " to " + pointName(mesh, b) +
                        " leaves the triangulation");
  std::vector<VertexPair> crossed{{right, left}};
  for (;;) {
    const Triangle& T = mesh.triangle(across);
    const VertexId w = T.v[0] != right && T.v[0] != left   ? T.v[0]
                       : T.v[1] != right && T.v[1] != left ? T.v[1]
                                                           : T.v[2];
    if (w == b) break;
    const int o = orient2d(pa, pb, mesh.point(w));
    if (o == 0) onSegment(w);
    // The segment leaves through the edge joining w to the corner on the other side of the line; the next
    // triangle is across that edge, which is opposite the corner on w's own side.
    if (o > 0) {
      const int opposite = T.indexOf(left);
      left = w;
      across = T.n[opposite];
    } else {
      const int opposite = T.indexOf(right);
      right = w;
      across = T.n[opposite];
    }
    crossed.push_back({right, left});
  }
  return crossed;
}

bool crossesLine(const Mesh& mesh, VertexId a, VertexId b, VertexId x, VertexId y) {
  const int ox = orient2d(mesh.point(a), mesh.point(b), mesh.point(x));
  const int oy = orient2d(mesh.point(a), mesh.point(b), mesh.point(y));
  return (ox > 0 && oy < 0) || (ox < 0 && oy > 0);
}

// Makes a-b an edge by swapping the edges it crosses (Sloan's method: swap a crossed edge when its
// quadrilateral is strictly convex, queue it again otherwise; a new edge that still crosses goes back in the
// queue). Returns the new edges that no longer cross, which the criterion must then re-examine.
std::vector<VertexPair> recoverSegment(Mesh& mesh, VertexId a, VertexId b) {
  if (const EdgeRef ab = findEdge(mesh, a, b); ab.found()) {
    mesh.setConstrained(ab.triangle, ab.index, true);
    return {};
  }
  std::deque<VertexPair> queue;
  for (const VertexPair& e : crossedEdges(mesh, a, b)) queue.push_back(e);
  std::vector<VertexPair> settled;
  std::size_t sinceLastSwap = 0;
  while (!queue.empty()) {
    const auto [u, w] = queue.front();
    queue.pop_front();
    const EdgeRef e = findEdge(mesh, u, w);
    if (!e.found()) continue;  // already swapped away
    if (mesh.isConstrained(e.triangle, e.index))
      throw GeometryError("the boundary segment from " + pointName(mesh, a) + " to " + pointName(mesh, b) +
                          " crosses another boundary segment");
    const Triangle& T = mesh.triangle(e.triangle);
    const VertexId x = T.v[e.index];
    const Triangle& U = mesh.triangle(T.n[e.index]);
    const VertexId y = U.v[U.neighbourIndex(e.triangle)];
    const bool convex = orient2d(mesh.point(x), mesh.point(u), mesh.point(y)) > 0 &&
                        orient2d(mesh.point(x), mesh.point(y), mesh.point(w)) > 0;
    if (!convex) {
      queue.push_back({u, w});
      // Sloan's argument guarantees progress; this only turns a broken invariant into an error, not a hang.
      if (++sinceLastSwap > 2 * queue.size() + 16)
        throw GeometryError("cannot recover the boundary segment from " + pointName(mesh, a) + " to " +
                            pointName(mesh, b));
      continue;
    }
    sinceLastSwap = 0;
    mesh.flip(e.triangle, e.index);
    if (crossesLine(mesh, a, b, x, y))
      queue.push_back({x, y});
    else
      settled.push_back({x, y});
  }
  const EdgeRef ab = findEdge(mesh, a, b);
  if (!ab.found())
    throw GeometryError("cannot recover the boundary segment from " + pointName(mesh, a) + " to " +
                        pointName(mesh, b));
  mesh.setConstrained(ab.triangle, ab.index, true);
  return settled;
}

}  // namespace

std::vector<std::pair<VertexId, VertexId>> recoverConstrainedEdge(Mesh& mesh, VertexId a, VertexId b) {
  return recoverSegment(mesh, a, b);
}

std::size_t classifyDomain(Mesh& mesh) {
  // A 0-1 breadth-first search over triangles: crossing a free edge keeps the depth, crossing a constrained
  // edge adds one. Ghosts (the unbounded outside) are depth 0.
  const std::size_t slots = mesh.triangleSlotCount();
  std::vector<std::uint32_t> depth(slots, kNoId);
  std::deque<TriangleId> queue;
  for (TriangleId t = 0; t < slots; ++t)
    if (mesh.isGhost(t)) {
      depth[t] = 0;
      queue.push_back(t);
    }
  while (!queue.empty()) {
    const TriangleId t = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const TriangleId u = mesh.triangle(t).n[i];
      const std::uint32_t d = depth[t] + (mesh.isConstrained(t, i) ? 1 : 0);
      if (d >= depth[u]) continue;
      depth[u] = d;
      if (d == depth[t])
        queue.push_front(u);
      else
        queue.push_back(u);
    }
  }
  std::size_t cells = 0;
  for (TriangleId t = 0; t < slots; ++t) {
    if (mesh.isGhost(t)) continue;
    const bool inside = depth[t] % 2 == 1;
    mesh.setOutside(t, !inside);
    cells += inside ? 1 : 0;
  }
  return cells;
}

Domain triangulateDomain(const std::vector<std::vector<Point2>>& curves,
                         const std::vector<bool>& counterClockwise, std::span<const Point2> interior,
                         const DomainOptions& options) {
  if (curves.empty()) throw GeometryError("a domain needs at least one boundary curve");
  // The curve points, each curve turned so the domain is on its left: the outer (last) curve
  // counter-clockwise, the inner ones clockwise. Reversal keeps the first point first.
  std::vector<Point2> boundary;
  std::vector<std::size_t> curveStart{0};
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const bool outer = k + 1 == curves.size();
    std::vector<Point2> c = curves[k];
    if (counterClockwise[k] != outer) std::reverse(c.begin() + 1, c.end());
    boundary.insert(boundary.end(), c.begin(), c.end());
    curveStart.push_back(boundary.size());
  }

  // Four corners of a box well outside the curves join the triangulation, so that the convex hull is the
  // box's and no boundary segment lies on it: refinement then splits every segment the same way, with a
  // real triangle on both sides. The corners carry no cell and are left out of the grid.
  double minX = boundary[0].x, maxX = minX, minY = boundary[0].y, maxY = minY;
  for (const Point2& p : boundary) {
    minX = std::min(minX, p.x);
    maxX = std::max(maxX, p.x);
    minY = std::min(minY, p.y);
    maxY = std::max(maxY, p.y);
  }
  const double margin = std::max(maxX - minX, maxY - minY);
  const std::size_t curvePointCount = boundary.size();
  boundary.push_back({minX - margin, minY - margin});
  boundary.push_back({maxX + margin, minY - margin});
  boundary.push_back({maxX + margin, maxY + margin});
  boundary.push_back({minX - margin, maxY + margin});

  TriangulationOptions cloud;
  cloud.criterion = options.criterion;
  cloud.observer = options.observer;
  // In order whatever the thread count: the halves' merge numbers vertices and triangles otherwise, and
  // everything built on this mesh (recovery, interior points, refinement) follows its numbering, so a
  // domain's files stay the same with any --threads.
  cloud.threads = 1;
  PointCloudTriangulation base = triangulatePointCloud(boundary, cloud);
  if (base.duplicateCount > 0) throw GeometryError("two boundary curves share a point");

  Domain domain;
  domain.mesh = std::move(base.mesh);
  Mesh& mesh = domain.mesh;
  domain.curves.resize(curves.size());
  domain.markers = markersForCurves({}, curves.size());
  for (std::size_t k = 0; k < curves.size(); ++k)
    for (std::size_t p = curveStart[k]; p < curveStart[k + 1]; ++p)
      domain.curves[k].vertices.push_back(base.vertexOfInput[p]);

  // Recover every segment, then let the criterion re-examine the edges the recovery made.
  ProgressTicker recovery(options.observer, "Recovering boundary segments", curvePointCount, 1024);
  std::vector<VertexPair> settled;
  std::size_t done = 0;
  for (const DomainCurve& c : domain.curves) {
    for (std::size_t p = 0; p < c.vertices.size(); ++p) {
      const std::vector<VertexPair> made =
          recoverSegment(mesh, c.vertices[p], c.vertices[(p + 1) % c.vertices.size()]);
      settled.insert(settled.end(), made.begin(), made.end());
      recovery.tick(++done);
    }
  }
  Inserter inserter(mesh, options.criterion);
  std::vector<std::pair<TriangleId, int>> suspects;
  if (options.criterion == SwapCriterion::MaxMin) {
    for (const VertexPair& e : settled)
      if (const EdgeRef r = findEdge(mesh, e.first, e.second); r.found())
        suspects.push_back({r.triangle, r.index});
  } else {
    // MinMax swaps are not local in the way Delaunay ones are: optimise every free edge.
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
      for (int i = 0; i < 3; ++i) suspects.push_back({t, i});
  }
  inserter.optimiseEdges(std::move(suspects));
  classifyDomain(mesh);

  // The interior points, each kept only if it falls strictly inside the domain.
  std::vector<std::uint32_t> order;
  if (options.order == InsertionOrder::Spatial) {
    order = brioOrder(interior);
  } else {
    order.resize(interior.size());
    std::iota(order.begin(), order.end(), 0u);
  }
  ProgressTicker ticker(options.observer, "Inserting interior points", interior.size());
  TriangleId hint = mesh.vertexTriangle(domain.curves.back().vertices.front());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Point2& p = interior[order[k]];
    const Location where = inserter.locate(p, hint);
    const Triangle& T = mesh.triangle(where.triangle);
    hint = where.triangle;
    switch (where.kind) {
      case Location::Kind::OnVertex:
        ++domain.interiorDuplicates;
        continue;
      case Location::Kind::Outside:
        ++domain.interiorOutside;
        continue;
      case Location::Kind::OnEdge:
        if (mesh.isConstrained(where.triangle, where.index)) {
          ++domain.interiorOnCurve;
          continue;
        }
        [[fallthrough]];
      case Location::Kind::InTriangle:
        if (mesh.isOutside(where.triangle) || T.hasInfinite()) {
          ++domain.interiorOutside;
          continue;
        }
        break;
    }
    hint = inserter.insertAt(p, where).triangle;
    ++domain.interiorInserted;
    ticker.tick(k);
  }
  ticker.finish();
  return domain;
}

}  // namespace harley
